#include "pipeline/spatial/point_box_index.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/PointIndexGrid.h>

#include "pipeline/core/error.h"
#include "pipeline/io/vdb_store.h"

namespace aff {
namespace {

// The point list concept PointIndexGrid takes: size() and getPos().
struct PointList {
  using PosType = openvdb::Vec3R;
  const std::vector<Vec3f>& points;
  std::size_t size() const { return points.size(); }
  void getPos(std::size_t n, PosType& xyz) const { xyz = PosType(points[n].x(), points[n].y(), points[n].z()); }
};

}  // namespace

struct PointBoxIndex::Grid {
  openvdb::math::Transform::Ptr transform;
  openvdb::tools::PointIndexGrid::Ptr grid;
};

PointBoxIndex::PointBoxIndex(const std::vector<Vec3f>& points, double cell)
    : points_(points), grid_(std::make_unique<Grid>()) {
  if (!(cell > 0)) throw Error("point box index: the cell size must be > 0");
  initializeVdb();
  grid_->transform = openvdb::math::Transform::createLinearTransform(cell);
  grid_->grid =
      openvdb::tools::createPointIndexGrid<openvdb::tools::PointIndexGrid>(PointList{points_}, *grid_->transform);
}

PointBoxIndex::~PointBoxIndex() = default;

void PointBoxIndex::forEachInBox(const Aabb& box, const std::function<void(std::uint32_t)>& visit) const {
  if (box.empty() || points_.empty()) return;
  const openvdb::BBoxd world(openvdb::Vec3d(box.min.x(), box.min.y(), box.min.z()),
                             openvdb::Vec3d(box.max.x(), box.max.y(), box.max.z()));
  openvdb::tools::PointIndexIterator<openvdb::tools::PointIndexTree> it;
  auto accessor = grid_->grid->getConstAccessor();  // a cache per call: thread-safe
  const PointList list{points_};
  it.worldSpaceSearchAndUpdate(world, accessor, list, *grid_->transform);
  for (; it; ++it) visit(std::uint32_t(*it));
}

}  // namespace aff
