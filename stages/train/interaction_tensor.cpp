#include "stages/train/interaction_tensor.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "pipeline/core/error.h"
#include "pipeline/core/hash.h"
#include "pipeline/spatial/nn_index.h"
#include "pipeline/spatial/surface_sampling.h"
#include "stages/train/ibs.h"

namespace aff {
namespace {

double unit(std::mt19937_64& rng) { return double(rng() >> 11) * (1.0 / 9007199254740992.0); }

// The scene faces that can hold samples within `radius` of `center`: only they matter for the IBS.
Mesh sceneNear(const Mesh& scene, const Vec3d& center, double radius) {
  Mesh near;
  near.positions = scene.positions;
  for (const auto& f : scene.faces) {
    Aabb box;
    for (auto v : f) box.extend(scene.positions[v].cast<double>());
    const Vec3d closest = center.cwiseMax(box.min).cwiseMin(box.max);
    if ((closest - center).norm() <= radius) near.faces.push_back(f);
  }
  return near;
}

// N distinct indices, with probability proportional to weight (Efraimidis-Spirakis keys u^(1/w)),
// or uniformly; ties in the keys are broken by index, so the choice depends on the seed only.
std::vector<std::uint32_t> chooseKeypoints(const std::vector<float>& weights, std::size_t n, bool weighted,
                                           std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::pair<double, std::uint32_t>> keys(weights.size());
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const double u = unit(rng);
    const double w = weighted ? double(weights[i]) : 1.0;
    // log(u) / w orders like u^(1/w); weight 0 points come last.
    keys[i] = {w > 0 ? std::log(std::max(u, 1e-300)) / w : -std::numeric_limits<double>::infinity(), std::uint32_t(i)};
  }
  n = std::min(n, keys.size());
  std::partial_sort(keys.begin(), keys.begin() + std::ptrdiff_t(n), keys.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  std::vector<std::uint32_t> chosen;
  for (std::size_t i = 0; i < n; ++i) chosen.push_back(keys[i].second);
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

}  // namespace

void TrainOptions::declare(OptionTable& o) {
  o.bind("query_samples", &querySamples, "Surface samples on the query object (the authors use 100k).")
      .atLeast(100)
      .atMost(2000000);
  o.bind("scene_samples", &sceneSamples,
         "Surface samples on the scene object within 1.5 RAD of the query (the authors use 300k).")
      .atLeast(100)
      .atMost(5000000);
  o.bind("keypoints", &keypoints, "Keypoints N kept per orientation.").atLeast(1).atMost(100000);
  o.bind("orientations", &orientations, "Orientations about +Z through the reference point.").atLeast(1).atMost(360);
  o.bindChoice("sampling", &weightedSampling, {{"weighted", true}, {"uniform", false}},
               "Keypoint sampling: weighted (probability proportional to weight, favouring short provenance "
               "vectors, as the authors' code) or uniform.");
  o.bind("radius_scale", &radiusScale,
         "RAD, the clip radius around the query's centroid, as a multiple of its bounding-box diagonal.")
      .greaterThan(0)
      .atMost(4);
}

void TrainOptions::check() const { checkBoundOptions(*this, "train options"); }

InteractionTensor computeInteractionTensor(const Mesh& query, const Mesh& scene, const TrainOptions& o,
                                           const Vec3f* reference) {
  o.check();
  if (query.faces.empty()) throw Error("the query object's mesh has no faces");
  if (scene.faces.empty()) throw Error("the scene object's mesh has no faces");
  InteractionTensor it;
  const Aabb qbox = boundsOf(query);
  it.queryDiagonal = qbox.size().norm();
  const SurfaceSamples qs = sampleSurface(query, o.querySamples, deriveSeed(o.seed, "query"));
  Vec3d centroid = Vec3d::Zero();
  for (const auto& p : qs.positions) centroid += p.cast<double>();
  centroid /= double(qs.positions.size());
  it.queryCentroid = centroid.cast<float>();
  it.radius = o.radiusScale * it.queryDiagonal;
  if (!(it.radius > 0)) throw Error("the query object is flat or empty (bounding-box diagonal 0)");
  const Mesh near = sceneNear(scene, centroid, it.radius * 1.5);
  if (near.faces.empty())
    throw Error("no part of the scene object lies within " + std::to_string(it.radius * 1.5) +
                " m of the query object; the objects are too far apart");
  const SurfaceSamples ss = sampleSurface(near, o.sceneSamples, deriveSeed(o.seed, "scene"));

  IbsOptions ibsOptions;
  ibsOptions.center = centroid;
  ibsOptions.radius = it.radius;
  it.ibs = interactionBisectorSurface(qs.positions, ss.positions, ibsOptions);

  // Provenance vectors: from each IBS point to its nearest scene sample.
  const NearestNeighbourIndex sceneIndex(ss.positions);
  it.provenance.resize(it.ibs.size());
  std::vector<float> lengths(it.ibs.size());
  for (std::size_t i = 0; i < it.ibs.size(); ++i) {
    const auto hit = sceneIndex.nearest(it.ibs[i]);
    it.provenance[i] = ss.positions[hit.index] - it.ibs[i];
    lengths[i] = hit.distance;
  }
  it.minProvenance = *std::min_element(lengths.begin(), lengths.end());
  it.maxProvenance = *std::max_element(lengths.begin(), lengths.end());
  if (!(it.maxProvenance > 0)) throw Error("every IBS point lies on the scene object (coincident samples?)");
  it.weights.resize(lengths.size());
  for (std::size_t i = 0; i < lengths.size(); ++i) it.weights[i] = 1.0f - lengths[i] / it.maxProvenance;

  // Reference point: the scene sample closest to the query object, unless the pair sets one.
  if (reference) {
    it.reference = *reference;
  } else {
    const NearestNeighbourIndex queryIndex(qs.positions);
    float best = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < ss.positions.size(); ++i) {
      const auto hit = queryIndex.nearest(ss.positions[i], best);
      if (hit.found && hit.distance < best) {
        best = hit.distance;
        it.reference = ss.positions[i];
      }
    }
  }

  it.selected = chooseKeypoints(it.weights, o.keypoints, o.weightedSampling, deriveSeed(o.seed, "keypoints"));
  it.orientations = o.orientations;
  it.keypoints.reserve(std::size_t(o.orientations) * it.selected.size());
  for (int k = 0; k < o.orientations; ++k) {
    const Eigen::Matrix3f r =
        Eigen::AngleAxisf(float(2.0 * M_PI * k / o.orientations), Vec3f::UnitZ()).toRotationMatrix();
    for (const auto i : it.selected)
      it.keypoints.push_back({r * (it.ibs[i] - it.reference), r * it.provenance[i], it.weights[i]});
  }
  return it;
}

Descriptor descriptorOf(const InteractionTensor& it, const std::string& pair, const std::string& category,
                        const std::string& query, const Mat4d& trainingPose) {
  Descriptor d;
  d.pair = pair;
  d.category = category;
  d.query = query;
  d.trainingPose = trainingPose;
  d.queryDiagonal = it.queryDiagonal;
  d.reference = it.reference;
  d.orientations = it.orientations;
  d.perOrientation = std::uint32_t(it.selected.size());
  d.keypoints = it.keypoints;
  return d;
}

}  // namespace aff
