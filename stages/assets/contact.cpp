#include "stages/assets/contact.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/MeshToVolume.h>

#include <algorithm>
#include <cmath>

#include "pipeline/core/error.h"
#include "pipeline/io/vdb_store.h"
#include "pipeline/spatial/vdb_mesh.h"

namespace aff {

struct SceneSdf::Grid {
  openvdb::FloatGrid::Ptr grid;
};

SceneSdf::SceneSdf(const Mesh& mesh, double voxel, double reach)
    : grid_(std::make_unique<Grid>()), voxel_(voxel), bounds_(boundsOf(mesh)) {
  const double halfWidth = std::max(4.0, std::ceil(reach / voxel) + 1.0);
  band_ = voxel * halfWidth;
  initializeVdb();
  const VdbMesh input = toVdbMesh(mesh);
  const auto xform = openvdb::math::Transform::createLinearTransform(voxel);
  grid_->grid =
      openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*xform, input.points, input.triangles, float(halfWidth));
}

SceneSdf::~SceneSdf() = default;

double SceneSdf::distance(const Vec3d& p) const {
  const openvdb::tools::GridSampler<openvdb::FloatTree, openvdb::tools::BoxSampler> sampler(grid_->grid->tree(),
                                                                                            grid_->grid->transform());
  return sampler.wsSample(openvdb::Vec3d(p.x(), p.y(), p.z()));
}

double SceneSdf::minDistance(const std::vector<Vec3f>& points, const Vec3d& offset) const {
  // A cached accessor per call: fast for coherent queries, and each thread has its own.
  const auto accessor = grid_->grid->getConstAccessor();
  const openvdb::tools::GridSampler<openvdb::FloatGrid::ConstAccessor, openvdb::tools::BoxSampler> sampler(
      accessor, grid_->grid->transform());
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : points) {
    const Vec3d q = p.cast<double>() + offset;
    best = std::min(best, double(sampler.wsSample(openvdb::Vec3d(q.x(), q.y(), q.z()))));
  }
  return best;
}

std::optional<Vec3d> dropToContact(const SceneSdf& scene, const std::vector<Vec3f>& points, const Vec3d& start,
                                   double gap) {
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
