// Finding and checking a pair's training pose: the query object rotated, moved over its target on
// the scene object and dropped to contact (the pair YAML's recipe), then both objects' distance
// fields checked for interpenetration and clearance. The algorithm behind assets.pairs.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "pipeline/core/types.h"
#include "stages/assets/contact.h"
#include "stages/assets/pair_spec.h"

namespace aff {

struct TrainingPose {
  Mat4d pose = Mat4d::Identity();  // query object frame -> scene object frame
  Mesh posedQuery;                 // the query's mesh at the pose, without normals
  double clearance = 0;            // the objects' smallest distance (negative: interpenetrating)
  double penetration = 0;          // max(0, -clearance)
  // Where the query touches the scene object (its vertices within the contact band: the pair's
  // tolerance plus a voxel of the scene's field), as fractions of its height at the pose.
  double contactLow = 0, contactHigh = 0;
};

/// Whether a pose shows the relation its category names, from where the query touches (fractions
/// of its height, TrainingPose::contactLow/High): Place and Fill rest on their base (a contact in
/// the lowest tenth); Sit and Ride are seated (a contact above the lowest quarter, and for Sit none
/// in the lowest tenth: the feet are not on the seat); Hang hangs (every contact in the upper half).
/// `allowed` (the pair's contact_heights) replaces the category's rule. Returns the problem, or "".
std::string relationProblem(const std::string& category, double contactLow, double contactHigh,
                            const std::optional<std::pair<double, double>>& allowed = std::nullopt);

/// How far a distance field of resolution `voxel` must see for a pair's checks: beyond its
/// tolerance, gap and allowed penetration (plus interpolation margin), so no check reads a saturated
/// value.
double contactReach(const PairSpec& spec, double voxel);

/// Poses `query` (object frame) against `scene`, whose distance field `sceneSdf` reaches at least
/// contactReach(spec, voxel); `voxel` bounds the resolution of the query's own field. Throws
/// aff::Error naming spec.file when the query falls past the scene object, when the objects
/// interpenetrate by more than spec.maxPenetration, stay further apart than spec.tolerance, or touch
/// where the category's relation says they cannot (relationProblem).
TrainingPose findTrainingPose(const PairSpec& spec, const Mesh& query, const Mesh& scene,
                              const SignedDistanceField& sceneSdf, double voxel);

}  // namespace aff
