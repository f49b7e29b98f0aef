// predict.affordances: paper III-C over every scene of a readers.scannet stage. Per scene: seeded
// random test points, the descriptor (agglomerated, or each pair's own in the `single` baseline)
// scored at every test point in every orientation, and the matches at or above the threshold with
// the query object's pose. Writes `<scene>.csv` (one row per match, or per score with
// write_all_scores), `<scene>_predictions.ply` (test points coloured by their best category),
// `<scene>.json` (counts), `<scene>_refined.csv` (the refined near misses, refine.h) and
// `timings/<scene>.json` (seconds, kept apart so the rest is byte-identical run to run).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/engine/stage.h"
#include "stages/predict/collision_filter.h"
#include "stages/predict/predictor.h"
#include "stages/predict/refine.h"

namespace aff {

class PredictStage : public Stage {
 public:
  static StageInfo registration();
  struct Model;  // what every scene is scored with (predict_stage.cpp)

 private:
  void declareOptions(OptionTable& options) override;
  void checkOptions(StageCheck& check) override;
  void process(StageContext& ctx) override;
  struct SceneCounts {
    std::size_t matches = 0, pointsWithMatch = 0;
    CollisionCounts collisions;
    RefineResult refined;  // its matches: not in `matches`
  };
  /// The descriptor(s) of the inputs, compiled for scoring.
  Model loadModel(StageContext& ctx) const;
  /// The hashes of everything loadModel reads (the descriptor files, the query meshes of the
  /// collision test: every object of the assets.objects input), from the input stages' records
  /// alone, so that scenes whose outputs are intact are skipped without loading the model.
  std::string modelKey(const StageContext& ctx) const;
  /// Scores one scene and writes its outputs.
  void predictScene(StageContext& ctx, const Model& model, const std::string& scene, const std::string& points,
                    const std::string& key);
  /// Every test point's score of every slot into `scores` (test point-major; the refined pairs' down
  /// to refine_margin under the threshold); returns the seconds each compiled model took.
  std::vector<double> scoreScene(const Model& model, const TestVectorSearch& search, const std::vector<Vec3f>& points,
                                 const std::vector<std::uint32_t>& tests, std::vector<float>& scores,
                                 const std::string& scene) const;
  /// `<scene>.csv`, `<scene>_predictions.ply`, `<scene>.json` and (refining) `<scene>_refined.csv`;
  /// `files` gets their roles.
  SceneCounts writeSceneOutputs(StageContext& ctx, const Model& model, const std::string& scene,
                                const std::vector<Vec3f>& points, const std::vector<std::uint32_t>& tests,
                                const std::vector<float>& scores, SceneCounts counts,
                                std::vector<std::pair<std::string, std::filesystem::path>>& files) const;

  std::string mode_;                // agglomerated | single
  double cellSize_ = 0.01;          // which agglomerated descriptor
  std::vector<std::string> pairs_;  // single mode: which pairs
  double testFraction_ = 0.01;      // of the scene points
  std::int64_t testPoints_ = 0;     // > 0: this many instead
  double threshold_ = 0.7;
  ScoreOptions score_;        // kernel, normaliser, paper_min_sigma, search_radius_scale
  std::string searchRegion_;  // reach | diagonal
  CollisionOptions collision_;
  RefineOptions refine_;
  std::string backend_;  // delaunay | embree | brute_force | kdtree
  bool writeAllScores_ = false;
  double writeFrom_ = 1.0;           // also write scores at or above this below the threshold
  std::vector<std::string> scenes_;  // names or globs
};

}  // namespace aff
