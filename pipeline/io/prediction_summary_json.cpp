#include "pipeline/io/prediction_summary_json.h"

#include <nlohmann/json.hpp>

#include "pipeline/core/error.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/json_fields.h"

namespace aff {

std::string formatPredictionSummary(const PredictionSummary& s) {
  const nlohmann::json j = {{"scene", s.scene},
                            {"mode", s.mode},
                            {"cell_size", s.cellSize ? nlohmann::json(*s.cellSize) : nlohmann::json()},
                            {"backend", s.backend},
                            {"kernel", s.kernel},
                            {"normaliser", s.normaliser},
                            {"threshold", s.threshold},
                            {"scores_from", s.scoresFrom},
                            {"scene_points", s.scenePoints},
                            {"test_points", s.testPoints},
                            {"search_radius", s.searchRadius},
                            {"pairs", s.pairs},
                            {"centroids", s.centroids},
                            {"keypoints", s.keypoints},
                            {"matches", s.matches},
                            {"test_points_with_a_match", s.testPointsWithAMatch},
                            {"matches_per_category", s.matchesPerCategory},
                            {"matches_per_pair", s.matchesPerPair},
                            {"collision_test", s.collisionTest},
                            {"rejected_by_collision", s.rejectedByCollision},
                            {"rejected_per_category", s.rejectedPerCategory},
                            {"refine", s.refine},
                            {"refine_seeds", s.refineSeeds},
                            {"refined_matches", s.refinedMatches},
                            {"refined_per_category", s.refinedPerCategory},
                            {"refine_rejected_by_collision", s.refineRejectedByCollision}};
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void writePredictionSummary(const std::filesystem::path& path, const PredictionSummary& s) {
  writeFileAtomic(path, formatPredictionSummary(s));
}

PredictionSummary readPredictionSummary(const std::filesystem::path& path) {
  const std::string name = path.string();
  const nlohmann::json doc = parseJson(readFile(path), name);
  const JsonField top{doc, "", name};
  PredictionSummary s;
  s.scene = top.at("scene").text();
  s.mode = top.at("mode").text();
  if (s.mode != "agglomerated" && s.mode != "single")
    top.at("mode").fail("'" + s.mode + "' is not one of agglomerated, single");
  if (!top.at("cell_size").value.is_null()) s.cellSize = top.at("cell_size").number();
  s.backend = top.at("backend").text();
  s.kernel = top.at("kernel").text();
  s.normaliser = top.at("normaliser").text();
  if (s.normaliser != "kept" && s.normaliser != "trained")
    top.at("normaliser").fail("'" + s.normaliser + "' is not one of kept, trained");
  s.threshold = top.at("threshold").number();
  s.scoresFrom = top.at("scores_from").number();
  if (!(s.scoresFrom >= 0 && s.scoresFrom <= s.threshold))
    top.at("scores_from")
        .fail(std::to_string(s.scoresFrom) + " is not in [0, threshold " + std::to_string(s.threshold) + "]");
  s.scenePoints = top.at("scene_points").count();
  s.testPoints = top.at("test_points").count();
  s.searchRadius = top.at("search_radius").number();
  s.pairs = top.at("pairs").count();
  s.centroids = top.at("centroids").count();
  s.keypoints = top.at("keypoints").count();
  s.matches = top.at("matches").count();
  s.testPointsWithAMatch = top.at("test_points_with_a_match").count();
  s.matchesPerCategory = top.at("matches_per_category").counts();
  s.matchesPerPair = top.at("matches_per_pair").counts();
  s.collisionTest = top.at("collision_test").boolean();
  s.rejectedByCollision = top.at("rejected_by_collision").count();
  s.rejectedPerCategory = top.at("rejected_per_category").counts();
  // Summaries written before refinement (December 2026) lack these: no refinement.
  if (doc.contains("refine")) {
    s.refine = top.at("refine").boolean();
    s.refineSeeds = top.at("refine_seeds").count();
    s.refinedMatches = top.at("refined_matches").count();
    s.refinedPerCategory = top.at("refined_per_category").counts();
    s.refineRejectedByCollision = top.at("refine_rejected_by_collision").count();
  }
  return s;
}

}  // namespace aff
