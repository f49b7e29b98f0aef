// Agglomeration of many descriptors (paper Algorithm 1): all keypoints of all pairs and orientations,
// relative to their reference points, binned on a uniform grid of cell size e. In every non-empty
// cell, per key (the affordance, as the authors' code does, or the affordance and orientation), the
// keypoint closest to the cell centre is kept; the cell's centroid is the mean of its kept keypoints.
// The descriptor types are in pipeline/core/descriptor.h, their files in pipeline/io/descriptor_io.h.
#pragma once

#include <vector>

#include "pipeline/core/descriptor.h"

namespace aff {

enum class AgglomerationKey { Affordance, AffordanceOrientation };

/// The agglomerated descriptor of `descriptors` (in that pair order) from their grid: the pair
/// records with per-orientation normalisers over the kept keypoints.
AgglomeratedDescriptor makeAgglomeratedDescriptor(const std::vector<Descriptor>& descriptors, Agglomerated grid,
                                                  AgglomerationKey key);

/// Algorithm 1 over `descriptors` with cell size `cell` (> 0). Ties in the distance to the cell centre
/// go to the lower (pair, orientation, index), so the result does not depend on input order within
/// a pair. Throws aff::Error for a non-positive cell size or descriptors without keypoints.
Agglomerated agglomerate(const std::vector<Descriptor>& descriptors, double cell, AgglomerationKey key);

}  // namespace aff
