#include "pipeline/spatial/signed_distance.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/MeshToVolume.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "pipeline/io/vdb_store.h"
#include "pipeline/spatial/vdb_mesh.h"

namespace aff {

struct SignedDistanceField::Grid {
  openvdb::FloatGrid::Ptr grid;
};

SignedDistanceField::SignedDistanceField(const Mesh& mesh, double voxel, double reach)
    : grid_(std::make_unique<Grid>()), voxel_(voxel), bounds_(boundsOf(mesh)) {
  const double halfWidth = std::max(4.0, std::ceil(reach / voxel) + 1.0);
  band_ = voxel * halfWidth;
  initializeVdb();
  const VdbMesh input = toVdbMesh(mesh);
  const auto xform = openvdb::math::Transform::createLinearTransform(voxel);
  grid_->grid =
      openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*xform, input.points, input.triangles, float(halfWidth));
}

SignedDistanceField::~SignedDistanceField() = default;

double SignedDistanceField::distance(const Vec3d& p) const {
  const openvdb::tools::GridSampler<openvdb::FloatTree, openvdb::tools::BoxSampler> sampler(grid_->grid->tree(),
                                                                                            grid_->grid->transform());
  return sampler.wsSample(openvdb::Vec3d(p.x(), p.y(), p.z()));
}

double SignedDistanceField::minDistance(const std::vector<Vec3f>& points, const Vec3d& offset) const {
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

std::size_t SignedDistanceField::countBelow(const std::vector<Vec3d>& points, double level,
                                            std::size_t stopAfter) const {
  const auto accessor = grid_->grid->getConstAccessor();
  const openvdb::tools::GridSampler<openvdb::FloatGrid::ConstAccessor, openvdb::tools::BoxSampler> sampler(
      accessor, grid_->grid->transform());
  std::size_t below = 0;
  for (const auto& q : points) {
    if (double(sampler.wsSample(openvdb::Vec3d(q.x(), q.y(), q.z()))) < level) ++below;
    if (below > stopAfter) break;
  }
  return below;
}

}  // namespace aff
