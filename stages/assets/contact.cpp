#include "stages/assets/contact.h"

#include <algorithm>
#include <cmath>

#include "pipeline/core/error.h"

namespace aff {

std::optional<Vec3d> dropToContact(const SignedDistanceField& scene, const std::vector<Vec3f>& points,
                                   const Vec3d& start, double gap) {
  if (points.empty()) throw Error("nothing to drop: the query object has no points");
  const double startDistance = scene.minDistance(points, start);
  if (startDistance <= gap)
    throw Error("the start position already touches the scene object (distance " + std::to_string(startDistance) +
                " m, gap " + std::to_string(gap) + " m)");
  if (gap >= scene.band()) throw Error("the gap is wider than the distance field's band");
  const double step = scene.voxel() * 0.5;
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& p : points) lowest = std::min(lowest, double(p.z()));
  const double floorZ = scene.bounds().min.z() - scene.band();
  // Sphere tracing: the field never overstates the distance by more than its interpolation error, so
  // moving by most of the current distance cannot pass through a surface; half a voxel at least.
  Vec3d free = start, offset = start;
  double distance = startDistance;
  while (true) {
    offset.z() -= std::max(step, 0.8 * (distance - gap));
    if (lowest + offset.z() < floorZ - scene.band()) return std::nullopt;  // fell past the bottom untouched
    distance = scene.minDistance(points, offset);
    if (distance <= gap) break;
    free = offset;
  }
  Vec3d touching = offset;
  for (int i = 0; i < 40 && free.z() - touching.z() > 1e-6; ++i) {
    Vec3d mid = free;
    mid.z() = 0.5 * (free.z() + touching.z());
    (scene.minDistance(points, mid) <= gap ? touching : free) = mid;
  }
  return free;
}

}  // namespace aff
