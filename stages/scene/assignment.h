// Which of a scene's predictions can all happen at once (the selection the paper's Fig. 6 shows and
// leaves as an open problem): highest score first, a prediction is kept when its posed query object
// holds no more than a few scene points deeper than a tolerance (the evaluation oracle's penetration
// test), does not interpenetrate an object kept before it, and its pair and category are still under
// their caps. Greedy and deterministic: ties in score go to the lower test point, pair, orientation.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "pipeline/core/prediction.h"
#include "pipeline/engine/options.h"
#include "pipeline/spatial/collision.h"

namespace aff {

/// The assignment's settings. The initialisers are scene.assign's defaults.
struct AssignOptions {
  double minScore = 0;                // rows below this are not considered (0: every row the table holds)
  std::size_t perPair = 2;            // at most this many kept per pair
  std::size_t perCategory = 20;       // at most this many kept per category
  double penetrationDepth = 0.01;     // metres a scene point may lie inside a posed object (the oracle's)
  std::size_t penetrationPoints = 5;  // how many such points are still allowed (the oracle's)
  double overlapDepth = 0.002;        // metres two kept objects' surfaces may reach into each other
  double voxel = 0.004;               // resolution of the objects' distance fields, metres
  std::size_t surfaceSamples = 2000;  // points on each object's surface for the object-object test

  /// Binds the options above to `table` under their scene.assign names.
  void declare(OptionTable& table);
  /// Throws aff::Error "assign options: <option>: ..." for a field out of range.
  void check() const;
};

/// A query object as the assignment needs it: its distance field and points on its surface (object
/// frame).
struct AssignObject {
  const CollisionObject* collision = nullptr;
  const std::vector<Vec3d>* surface = nullptr;
};

/// What happened to one scene's rows.
struct AssignResult {
  std::vector<std::size_t> kept;   // indices into the rows, in the order kept (score descending)
  std::size_t considered = 0;      // rows at or above minScore
  std::size_t rejectedScene = 0;   // collided with the scene
  std::size_t rejectedObject = 0;  // interpenetrated a kept object
  std::size_t rejectedCap = 0;     // their pair or category was full
  std::map<std::string, std::size_t> keptPerCategory;
};

/// Chooses among `rows` (any order). `objectOf` gives each row's query object (it must outlive the
/// call); `scene` and `points` are the scene's points and their index.
AssignResult assignPredictions(const std::vector<Prediction>& rows,
                               const std::function<AssignObject(const Prediction&)>& objectOf,
                               const PointBoxIndex& scene, const std::vector<Vec3f>& points,
                               const AssignOptions& options);

/// Whether `a` at `poseA` and `b` at `poseB` interpenetrate: a point of either's surface lies deeper
/// than `depth` inside the other.
bool objectsOverlap(const AssignObject& a, const Mat4d& poseA, const AssignObject& b, const Mat4d& poseB, double depth);

}  // namespace aff
