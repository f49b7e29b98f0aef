#include "pipeline/spatial/collision.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "pipeline/core/error.h"

namespace aff {

CollisionObject::CollisionObject(const Mesh& mesh, double voxel, double reach) : box_(boundsOf(mesh)) {
  if (mesh.faces.empty()) throw Error("collision object: the mesh has no faces");
  sdf_ = std::make_unique<SignedDistanceField>(mesh, std::min(voxel, box_.size().minCoeff() / 4), reach);
}

Aabb transformedBox(const Aabb& box, const Eigen::Affine3d& t) {
  Aabb out;
  for (int c = 0; c < 8; ++c)
    out.extend(t * Vec3d(c & 1 ? box.max.x() : box.min.x(), c & 2 ? box.max.y() : box.min.y(),
                         c & 4 ? box.max.z() : box.min.z()));
  return out;
}

std::size_t pointsInside(const PointBoxIndex& index, const std::vector<Vec3f>& points, const CollisionObject& object,
                         const Mat4d& pose, double depth, std::size_t stopAfter) {
  Aabb inner = object.box();
  inner.min.array() += depth;
  inner.max.array() -= depth;
  if ((inner.max.array() < inner.min.array()).any()) return 0;  // too thin to hold anything that deep
  const Eigen::Affine3d toScene(pose);
  const Eigen::Affine3d toObject = toScene.inverse();
  // The candidates first (in the inner box, in the object frame), then one pass over the field.
  thread_local std::vector<Vec3d> candidates;
  candidates.clear();
  index.forEachInBox(transformedBox(inner, toScene), [&](std::uint32_t i) {
    const Vec3d q = toObject * points[i].cast<double>();
    if ((q.array() >= inner.min.array()).all() && (q.array() <= inner.max.array()).all()) candidates.push_back(q);
  });
  return object.sdf().countBelow(candidates, -depth, stopAfter);
}

}  // namespace aff
