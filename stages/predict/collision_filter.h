// Prediction's collision test, beyond the paper (which checks collisions only offline, for its
// figures): a match whose posed query object holds scene points deeper than a tolerance is not an
// affordance there, and is rejected before it is written. Each pair's query object gets its OpenVDB
// distance field once per stage run; each scene an index of its points in boxes; only the rows that
// would be written are tested, so the cost follows the matches, not the scoring.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/core/descriptor.h"
#include "pipeline/core/types.h"
#include "pipeline/engine/options.h"
#include "pipeline/spatial/collision.h"

namespace aff {

class PointBoxIndex;

/// The score a rejected row gets in the scores table (below every real score and the abandoned -1).
constexpr float kCollides = -2.f;

/// The collision test's settings. The initialisers are predict.affordances' defaults.
struct CollisionOptions {
  bool enabled = true;     // off: the paper's method, no test
  double depth = 0.01;     // metres a scene point may lie inside the posed object (scan noise, the gap)
  std::size_t points = 5;  // how many deeper points are still allowed (stray noise)
  double voxel = 0.004;    // resolution of the query objects' distance fields, metres

  /// Binds collision, collision_depth, collision_points and collision_voxel to `table`.
  void declare(OptionTable& table);
  /// Throws aff::Error "collision options: <option>: ..." for a field outside what declare() allows.
  void check() const;
};

/// What was rejected in one scene.
struct CollisionCounts {
  std::size_t tested = 0;                          // rows tested
  std::size_t rejected = 0;                        // matches (at or above the threshold) rejected
  std::map<std::string, std::size_t> perCategory;  // the rejected matches by category
};

class CollisionFilter {
 public:
  /// `pairs` in slot order; `queries`: each pair's query object mesh (object frame), by pair index.
  CollisionFilter(const std::vector<AgglomeratedPair>& pairs, const std::vector<const Mesh*>& queries,
                  const CollisionOptions& options);
  ~CollisionFilter();
  CollisionFilter(const CollisionFilter&) = delete;
  CollisionFilter& operator=(const CollisionFilter&) = delete;

  /// Tests every row of `scores` (test point-major, `slots` wide, pairs from `slotOffset`) scored at
  /// or above `from` at its pose, and sets those that collide with the scene's `points` (in
  /// `index`) to kCollides; the counts' `rejected` are those of them scored at or above `threshold`, the matches.
  /// Parallel over test points; the result does not depend on the thread count.
  CollisionCounts apply(const PointBoxIndex& index, const std::vector<Vec3f>& points,
                        const std::vector<std::uint32_t>& tests, const std::vector<std::uint32_t>& slotOffset,
                        std::uint32_t slots, float from, float threshold, std::vector<float>& scores) const;
  /// Whether pair `pair` (slot order) in `orientation` at test point t collides with the scene's
  /// `points` (indexed by `index`). Thread-safe.
  bool collides(const PointBoxIndex& index, const std::vector<Vec3f>& points, std::size_t pair, int orientation,
                const Vec3f& t) const;

 private:
  std::vector<AgglomeratedPair> pairs_;                          // a copy: the filter outlives no one it refers to
  std::vector<std::shared_ptr<const CollisionObject>> objects_;  // by pair; pairs of one query share one
  CollisionOptions options_;
};

}  // namespace aff
