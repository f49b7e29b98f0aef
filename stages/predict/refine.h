// Refinement of near misses, beyond the paper: where a pair's afforded region is narrower than the
// spacing of the random test points (a glass's opening under a tap: a few centimetres of a basin
// floor, against test points 10 cm apart at 1 % of a room's points), a test point near it scores
// high but under the threshold, and no test point lands on it. For the pairs chosen, every test
// point whose best orientation scores within a margin under the threshold seeds a search: the scene
// points within
// a radius of it are scored for that pair alone, and the best of them at or above the threshold
// that does not collide is a refined match, written apart from the test points' table.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/core/types.h"
#include "pipeline/engine/options.h"
#include "stages/predict/predictor.h"

namespace aff {

class CollisionFilter;
class PointBoxIndex;

/// The refinement's settings. The initialisers are predict.affordances' defaults.
struct RefineOptions {
  // Pairs (names or shell globs) whose near misses are refined; empty: none, the paper's method.
  // Fill: the opening must stand under the outlet; Ride: the rider on the seat with the feet on the
  // pegs: a few centimetres that test points at 1 % of the scene's points miss.
  std::vector<std::string> pairs{"Fill-*", "Ride-*"};
  // A test point where the pair's best orientation scores under the threshold by at most this is a
  // seed. A Fill pair's score falls by about 0.1 per 4 cm from its peak under the outlet (the 20
  // benchmark rooms): 0.2 reaches test points up to about 10 cm from it, and on those rooms 33 of
  // 59,678 test points score 0.5 or more for some Fill pair (164 score 0.45).
  double margin = 0.2;
  double radius = 0.15;  // metres: the scene points this near a seed are scored for its pairs
  // Per pair and scene, at most this many seeds, its highest near misses: a bound on the cost where
  // a low threshold makes near misses of most test points (at 0.7 the 20 benchmark rooms have at
  // most 10 in a room, of all the Fill and Ride pairs together).
  std::size_t seeds = 32;

  /// The lowest score of a near miss at `threshold` (0: every score).
  float from(double threshold) const { return float(std::max(0.0, threshold - margin)); }
  /// Binds refine, refine_margin, refine_radius and refine_seeds to `table`.
  void declare(OptionTable& table);
  /// Throws aff::Error "refine options: <option>: ..." for a field outside what declare() allows.
  void check() const;
};

/// Where a pair's slots are scored: in models[model], from its slot `first`.
struct PairSlots {
  std::size_t model = 0;
  std::uint32_t first = 0;
  int orientations = 0;
};

/// What refinement reads: the stage's compiled models and one scene's scored test points.
struct RefineInput {
  const std::vector<PredictorModel>& models;
  const std::vector<PairSlots>& where;           // per pair, in slot order
  const std::vector<bool>& refined;              // per pair: whether its near misses are refined
  const std::vector<std::uint32_t>& slotOffset;  // per pair: its first slot in the scores table
  std::uint32_t slots;                           // the scores table's row width
  const TestVectorSearch& search;
  const std::vector<Vec3f>& points;  // the scene's
  const PointBoxIndex& index;        // over `points`
  const std::vector<std::uint32_t>& tests;
  const std::vector<float>& scores;  // tests x slots, as scored (the refined pairs' near misses kept)
  float threshold;
  const CollisionFilter* collision;  // null: no collision test
};

/// One refined match: the best (scene point, orientation) of a seed's pair near it.
struct RefinedMatch {
  std::uint32_t seed = 0;   // the test point (position in `tests`) whose near miss seeded it
  std::uint32_t point = 0;  // the scene point it stands at
  std::uint32_t pair = 0;   // in slot order
  int orientation = 0;
  float score = 0;
};

struct RefineResult {
  std::vector<RefinedMatch> matches;  // by seed (test point, then pair); one per (pair, point, orientation)
  std::size_t seeds = 0;              // (test point, pair) near misses searched around
  std::size_t scored = 0;             // scene points scored for them
  std::size_t rejected = 0;           // candidates at or above the threshold the collision test rejected
};

/// Refines the near misses of `in` (see the file comment). Parallel over seeds' points; the result
/// does not depend on the thread count.
RefineResult refineNearMisses(const RefineInput& in, const RefineOptions& options);

}  // namespace aff
