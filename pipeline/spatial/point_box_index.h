// The points of a set that lie in an axis-aligned box, found through an OpenVDB point index grid
// (tools::PointIndexGrid), for tests that look at the scene points around a posed object.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

class PointBoxIndex {
 public:
  /// Indexes `points` (kept by reference: they must outlive the index) in cells of `cell` metres.
  PointBoxIndex(const std::vector<Vec3f>& points, double cell);
  ~PointBoxIndex();
  PointBoxIndex(const PointBoxIndex&) = delete;
  PointBoxIndex& operator=(const PointBoxIndex&) = delete;

  /// Calls `visit(i)` for every point i inside `box` (bounds included), in no fixed order.
  /// Thread-safe.
  void forEachInBox(const Aabb& box, const std::function<void(std::uint32_t)>& visit) const;

 private:
  struct Grid;
  const std::vector<Vec3f>& points_;
  std::unique_ptr<Grid> grid_;
};

}  // namespace aff
