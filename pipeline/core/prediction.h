// One prediction of predict.affordances: at a test point of a scene, a (pair, orientation) whose
// score reached the threshold (or any score, with write_all_scores), and the query object's pose
// there. The rows of `<scene>.csv`; pipeline/io/predictions_csv.h reads and writes them, and the
// scene's summary (`<scene>.json`, pipeline/io/prediction_summary_json.h).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

struct Prediction {
  std::string scene;
  std::uint64_t testPoint = 0;     // the test point's number in the scene's draw (0, 1, ...)
  std::uint32_t pointIndex = 0;    // the test point's index in the scene's stored points
  Vec3d position = Vec3d::Zero();  // the test point t (aligned scene frame, metres)
  std::string pair, category;
  int orientation = 0;             // 0 .. orientations-1
  double angle = 0;                // degrees about +Z: 360 orientation / orientations
  double score = 0;                // in [0, 1]
  Mat4d pose = Mat4d::Identity();  // query object frame -> scene frame
};

/// What predict.affordances says of one scene's run (`<scene>.json`): how it scored and what it found.
struct PredictionSummary {
  std::string scene;
  std::string mode;                // agglomerated or single
  std::optional<double> cellSize;  // the agglomerated descriptor's cell size; none in single mode
  std::string backend, kernel;
  std::string normaliser;  // kept or trained (ScoreNormaliser)
  double threshold = 0;
  double scoresFrom = 0;  // the lowest score the table may hold: threshold, write_scores_from, or 0 (all)
  std::size_t scenePoints = 0, testPoints = 0;
  double searchRadius = 0;
  std::size_t pairs = 0, centroids = 0, keypoints = 0;
  std::size_t matches = 0, testPointsWithAMatch = 0;
  std::map<std::string, std::size_t> matchesPerCategory, matchesPerPair;
  bool collisionTest = false;           // whether matches were tested for collision with the scene
  std::size_t rejectedByCollision = 0;  // matches rejected by it (not in the table, not in `matches`)
  std::map<std::string, std::size_t> rejectedPerCategory;
  bool refine = false;             // whether near misses were refined (<scene>_refined.csv)
  std::size_t refineSeeds = 0;     // the (test point, pair) near misses searched around
  std::size_t refinedMatches = 0;  // the refined matches (not in `matches`)
  std::map<std::string, std::size_t> refinedPerCategory;
  std::size_t refineRejectedByCollision = 0;  // refinement's candidates the collision test rejected
};

/// The query object of a pair: pair names are <category>-<query object> (assets.pairs checks it).
std::string queryObjectOf(const std::string& pair, const std::string& category);

/// The affordance categories, as the pairs, the ground truth and the furniture name them: Fill,
/// Hang, Place, Ride, Sit.
const std::vector<std::string>& affordanceCategories();
/// Whether `name` is one of them (case matters: `hang` is not).
bool isAffordanceCategory(const std::string& name);

/// The colour every output shows a category in: Place green (the paper's Fig. 6), Hang orange, Fill
/// blue, Sit red, Ride purple; yellow for any other.
Rgba8 categoryColour(const std::string& category);

}  // namespace aff
