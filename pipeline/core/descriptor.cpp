#include "pipeline/core/descriptor.h"

#include <algorithm>

namespace aff {

AgglomeratedPair pairInfoOf(const Descriptor& desc) {
  AgglomeratedPair p;
  p.name = desc.pair;
  p.category = desc.category;
  p.query = desc.query;
  p.orientations = desc.orientations;
  p.reference = desc.reference;
  p.trainingPose = desc.trainingPose;
  p.queryDiagonal = desc.queryDiagonal;
  p.normalisers.assign(std::size_t(std::max(desc.orientations, 1)), 0.0);
  for (std::size_t k = 0; k < desc.keypoints.size(); ++k)
    p.normalisers[std::min<std::size_t>(k / std::max<std::uint32_t>(desc.perOrientation, 1),
                                        p.normalisers.size() - 1)] += desc.keypoints[k].weight;
  const std::size_t first = std::min<std::size_t>(desc.perOrientation, desc.keypoints.size());
  p.weights.reserve(first);
  for (std::size_t k = 0; k < first; ++k) p.weights.push_back(desc.keypoints[k].weight);
  return p;
}

}  // namespace aff
