// Contact between a query object and a scene object: "drop to contact", which lowers a point set
// along -Z until it comes within a gap of the scene object's signed distance field
// (pipeline/spatial/signed_distance.h). Used to compute the training poses of the pairs.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "pipeline/core/types.h"
#include "pipeline/spatial/signed_distance.h"

namespace aff {

/// Lowers `points` (shifted by `start`) along -Z until their smallest distance to the scene reaches
/// `gap`, to within a micrometre. Returns the final offset, or nothing if they pass below the scene's
/// bottom without touching it. Throws aff::Error if the start position is already closer than `gap`.
std::optional<Vec3d> dropToContact(const SignedDistanceField& scene, const std::vector<Vec3f>& points,
                                   const Vec3d& start, double gap);

}  // namespace aff
