// Whether a closed object placed at a pose collides with a scene's points: the scene points that
// lie inside it deeper than a tolerance, found through the object's OpenVDB signed distance field
// (built once) and an index of the scene's points in boxes (PointBoxIndex). Prediction's collision
// test uses pointsInside; the evaluation's oracle builds its objects as CollisionObjects too, and
// counts penetration in its own pass over the box, with its other measures.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <vector>

#include "pipeline/core/types.h"
#include "pipeline/spatial/point_box_index.h"
#include "pipeline/spatial/signed_distance.h"

namespace aff {

/// A closed mesh (object frame) with its distance field, for collision tests at any pose.
class CollisionObject {
 public:
  /// `voxel`: the field's resolution (at most a quarter of the object's thinnest side is used);
  /// `reach`: how far inside and outside the field must see (the deepest tolerance asked of it).
  /// Throws aff::Error for a mesh with no faces.
  CollisionObject(const Mesh& mesh, double voxel, double reach);
  const Aabb& box() const { return box_; }  // in the object frame
  const SignedDistanceField& sdf() const { return *sdf_; }

 private:
  Aabb box_;
  std::unique_ptr<SignedDistanceField> sdf_;
};

/// The axis-aligned box of `box` transformed by `t`.
Aabb transformedBox(const Aabb& box, const Eigen::Affine3d& t);

/// How many of the scene's `points` (indexed by `index`) lie inside `object` at `pose` (object frame
/// -> scene frame) deeper than `depth`, counting no further than `stopAfter` + 1: a caller that
/// allows `stopAfter` points learns whether there are more without visiting the rest. Only the
/// points in the object's box shrunk by `depth` can be that deep, so only those are looked up.
/// Thread-safe.
std::size_t pointsInside(const PointBoxIndex& index, const std::vector<Vec3f>& points, const CollisionObject& object,
                         const Mat4d& pose, double depth, std::size_t stopAfter);

}  // namespace aff
