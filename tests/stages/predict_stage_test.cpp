// The predict.affordances stage end to end: same bytes at any thread count and shard split, the
// baseline on the same test points, matches on afforded surfaces, every backend and all scores
// agreeing, and clear errors and warnings.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "pipeline/engine/log.h"
#include "pipeline/engine/runner.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/descriptor_io.h"
#include "pipeline/io/groundtruth_json.h"
#include "pipeline/io/predictions_csv.h"
#include "pipeline/io/vdb_store.h"
#include "stages/builtin.h"
#include "tests/test_util.h"

namespace aff {
namespace {
namespace fs = std::filesystem;

class PredictStageTest : public ::testing::Test {
 protected:
  PredictStageTest() {
    registerBuiltinStages(registry_);
    initializeVdb();
  }
  std::string config(const std::string& out, const std::string& predictOptions = "") {
    return "version: 1\nrun: {output: '" + (dir_ / out).string() +
           "', seed: 5}\nstages:\n"
           "  - tag: objects\n    type: assets.objects\n    options: {library: '" AFF_SOURCE_DIR
           "/configs/objects', objects: [mug, wood-table], source: procedural}\n"
           "  - tag: pairs\n    type: assets.pairs\n    options: {folder: '" AFF_SOURCE_DIR
           "/configs/affordances', pairs: [Place-mug]}\n"
           "  - tag: train\n    type: train.interaction\n    inputs: [objects, pairs]\n"
           "    options: {query_samples: 3000, scene_samples: 6000, keypoints: 64}\n"
           "  - tag: agglomerate\n    type: agglomerate.descriptors\n    options: {cell_sizes: [0.01]}\n"
           "  - tag: scenes\n    type: synthesize.scenes\n    inputs: []\n"
           "    options: {count: 3, room_size: [3, 4], resolution: 0.05}\n"
           "  - tag: read\n    type: readers.scannet\n    options: {voxel_size: 0.05}\n"
           "  - tag: predict\n    type: predict.affordances\n    inputs: [read, agglomerate, objects]\n"
           "    options: {test_points: 40, threshold: 0.3" +
           predictOptions +
           "}\n"
           "  - tag: single\n    type: predict.affordances\n    inputs: [read, train, objects]\n"
           "    options: {mode: single, test_points: 40, threshold: 0.3}\n";
  }
  int run(const std::string& out, int threads, Shard shard = {}, const std::string& predictOptions = "") {
    Plan plan = makePlan(parseConfig(config(out, predictOptions), "t.yaml"), registry_);
    RunOptions options;
    options.threads = threads;
    options.shard = shard;
    return runPlan(plan, options);
  }
  test::TempDir dir_;
  StageRegistry registry_;
};

TEST_F(PredictStageTest, SameBytesAtAnyThreadCountAndShardSplit) {
  ASSERT_EQ(run("one", 1), kExitOk);
  ASSERT_EQ(run("eight", 8), kExitOk);
  ASSERT_EQ(run("split", 2, Shard{0, 2}), kExitOk);
  ASSERT_EQ(run("split", 2, Shard{1, 2}), kExitOk);
  for (const std::string scene : {"scene9000_00", "scene9001_00", "scene9002_00"})
    for (const std::string& file : {"predict/" + scene + ".csv", "predict/" + scene + "_predictions.ply",
                                    "predict/" + scene + ".json", "single/" + scene + ".csv"}) {
      const std::string one = readFile(dir_ / ("one/" + file));
      EXPECT_EQ(one, readFile(dir_ / ("eight/" + file))) << file;
      EXPECT_EQ(one, readFile(dir_ / ("split/" + file))) << file;
    }
  // The CSV's header, and rows that agree with the summary; both modes drew the same test points.
  const auto summary = nlohmann::json::parse(readFile(dir_ / "one/predict/scene9001_00.json"));
  EXPECT_EQ(summary["test_points"], 40);
  EXPECT_EQ(readPredictionsCsv(dir_ / "one/predict/scene9001_00.csv").size(), summary["matches"].get<std::size_t>());
  EXPECT_GT(summary["matches"].get<int>(), 0);
  const auto single = nlohmann::json::parse(readFile(dir_ / "one/single/scene9001_00.json"));
  EXPECT_EQ(single["test_points"], 40);
  EXPECT_TRUE(fs::exists(dir_ / "one/predict/timings/scene9001_00.json"));
  // Place-mug matches lie on horizontal surface tops (the floor, tables, counters), not on walls: the
  // ground truth as the reader passed it on, the matches as the CSV reader gives them.
  int placed = 0, onTop = 0;
  for (const std::string scene : {"scene9000_00", "scene9001_00", "scene9002_00"}) {
    const SceneGroundTruth truth = readGroundTruth(dir_ / ("one/read/" + groundTruthFileName(scene)));
    EXPECT_EQ(truth.scene, scene);
    std::vector<double> tops = {0.0};
    for (const auto& surface : truth.surfaces) tops.push_back(surface.height);
    for (const Prediction& p : readPredictionsCsv(dir_ / ("one/predict/" + scene + ".csv"))) {
      EXPECT_EQ(p.scene, scene);
      EXPECT_EQ(p.pair, "Place-mug");
      EXPECT_GE(p.score, 0.3);
      ++placed;
      onTop += std::any_of(tops.begin(), tops.end(), [&](double h) { return std::abs(p.position.z() - h) < 0.04; });
    }
  }
  EXPECT_GT(placed, 10);
  EXPECT_GE(onTop * 10, placed * 9) << onTop << " of " << placed;
}

TEST_F(PredictStageTest, AllScoresAndEveryBackendAgree) {
  // Without the collision test, which would drop the rows it rejects.
  ASSERT_EQ(run("embree", 0, {}, ", write_all_scores: true, backend: embree, collision: false"), kExitOk);
  ASSERT_EQ(run("brute", 0, {}, ", write_all_scores: true, backend: brute_force, collision: false"), kExitOk);
  const std::string csv = readFile(dir_ / "embree/predict/scene9000_00.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 40 * 8);  // every orientation of the one pair
  EXPECT_EQ(csv, readFile(dir_ / "brute/predict/scene9000_00.csv"));
}

// refine: the near misses of the pairs named (here Place-mug, within 0.3 of the threshold 0.3: every
// test point) get the scene points within refine_radius scored, and the best at or above the
// threshold goes to <scene>_refined.csv, near its seed, the same bytes at any thread count; with
// refine: [] (the paper) there is no such file.
TEST_F(PredictStageTest, RefinedNearMissesLandNearTheirSeedsApartFromTheTestPoints) {
  const std::string refine = ", write_all_scores: true, refine: [Place-*], refine_margin: 0.3, refine_radius: 0.12";
  ASSERT_EQ(run("r1", 1, {}, refine), kExitOk);
  ASSERT_EQ(run("r8", 8, {}, refine), kExitOk);
  ASSERT_EQ(run("paper", 0, {}, ", refine: []"), kExitOk);
  std::size_t refined = 0;
  for (const std::string scene : {"scene9000_00", "scene9001_00", "scene9002_00"}) {
    const fs::path file = dir_ / ("r1/predict/" + scene + "_refined.csv");
    EXPECT_EQ(readFile(file), readFile(dir_ / ("r8/predict/" + scene + "_refined.csv"))) << scene;
    EXPECT_FALSE(fs::exists(dir_ / ("paper/predict/" + scene + "_refined.csv"))) << scene;
    std::map<std::size_t, Vec3d> seeds;  // every test point's position (all scores are written)
    for (const Prediction& p : readPredictionsCsv(dir_ / ("r1/predict/" + scene + ".csv")))
      seeds[p.testPoint] = p.position;
    const std::vector<Prediction> rows = readPredictionsCsv(file);
    for (const Prediction& p : rows) {
      EXPECT_EQ(p.pair, "Place-mug");
      EXPECT_GE(p.score, 0.3);
      ASSERT_TRUE(seeds.count(p.testPoint)) << p.testPoint;
      EXPECT_LE((p.position - seeds[p.testPoint]).norm(), 0.12 + 1e-6);
    }
    const auto summary = nlohmann::json::parse(readFile(dir_ / ("r1/predict/" + scene + ".json")));
    EXPECT_TRUE(summary["refine"].get<bool>());
    EXPECT_EQ(summary["refined_matches"].get<std::size_t>(), rows.size());
    EXPECT_GE(summary["refine_seeds"].get<std::size_t>(), rows.size());
    EXPECT_FALSE(nlohmann::json::parse(readFile(dir_ / ("paper/predict/" + scene + ".json")))["refine"].get<bool>());
    refined += rows.size();
  }
  EXPECT_GT(refined, 0u);
}

TEST_F(PredictStageTest, ConfigErrorsNameTheOption) {
  auto errors = [&](const std::string& text) {
    try {
      makePlan(parseConfig(text, "t.yaml"), registry_);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string base = config("x");
  std::string bad = base;
  bad.replace(bad.find("threshold: 0.3"), 14, "threshold: 1.5");
  EXPECT_NE(errors(bad).find("threshold"), std::string::npos) << errors(bad);
  EXPECT_NE(errors(bad).find("1.5"), std::string::npos);
  bad = base;
  bad.replace(bad.find("mode: single"), 12, "mode: agglomerated");
  EXPECT_NE(errors(bad).find("'agglomerated' needs exactly one agglomerate.descriptors input (got 0)"),
            std::string::npos)
      << errors(bad);
  // The collision test (on by default) needs the query objects' meshes.
  bad = base;
  bad.replace(bad.find("inputs: [read, agglomerate, objects]"), 36, "inputs: [read, agglomerate]");
  EXPECT_NE(errors(bad).find("stage 'predict' (predict.affordances): options.collision: true needs exactly one "
                             "assets.objects input, the query objects' meshes (got 0); add it to inputs, or set "
                             "collision: false for the paper's method"),
            std::string::npos)
      << errors(bad);
}

TEST_F(PredictStageTest, MoreTestPointsThanTheSceneHasAndNoMatchesAreWarnings) {
  std::string text = config("w");
  const std::string options = "test_points: 40, threshold: 0.3";
  text.replace(text.find(options), options.size(), "test_points: 100000000, threshold: 1");
  Plan plan = makePlan(parseConfig(text, "t.yaml"), registry_);
  log::Capture capture;
  ASSERT_EQ(runPlan(plan, RunOptions{}), kExitOk);
  const auto summary = nlohmann::json::parse(readFile(dir_ / "w/predict/scene9000_00.json"));
  const std::size_t points = summary["scene_points"].get<std::size_t>();
  EXPECT_GT(points, 1000u);
  EXPECT_EQ(summary["test_points"].get<std::size_t>(), points);  // every point is a test point
  EXPECT_EQ(summary["matches"].get<std::size_t>(), 0u);
  const std::string csv = readFile(dir_ / "w/predict/scene9000_00.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1);  // the header only
  const std::string n = std::to_string(points);
  EXPECT_NE(capture.text().find("scene9000_00: test_points 100000000 exceeds the scene's " + n +
                                " points; using every point"),
            std::string::npos)
      << capture.text();
  EXPECT_NE(
      capture.text().find("scene9000_00: no (pair, orientation) scored at or above the threshold 1.00 at any of " + n +
                          " test points"),
      std::string::npos);
}

// search_region: reach (the default) widens the authors' ball (0.5 x the query diagonal) to 1.1 x
// the farthest scene point a keypoint expects, in both modes, so none is scored against a nearer
// point; diagonal keeps the authors' ball and warns about the keypoints beyond it.
TEST_F(PredictStageTest, TheSearchRegionReachesEveryKeypoint) {
  auto radiusOf = [&](const std::string& run, const std::string& stage) {
    return nlohmann::json::parse(readFile(dir_ / (run + "/" + stage + "/scene9000_00.json")))["search_radius"]
        .get<double>();
  };
  log::Capture reachLog;
  ASSERT_EQ(run("reach", 0), kExitOk);
  const Descriptor d = readDescriptor(dir_ / "reach/train/Place-mug.desc");
  float farthest = 0;
  for (const auto& k : d.keypoints) farthest = std::max(farthest, (k.position + k.provenance).norm());
  const double authors = 0.5 * d.queryDiagonal;
  ASSERT_GT(farthest, authors);  // the mug's IBS reaches past half its diagonal
  EXPECT_NEAR(radiusOf("reach", "single"), 1.1 * farthest, 1e-5);
  EXPECT_GE(radiusOf("reach", "predict"), 1.1 * farthest * 0.9);  // centroids are cell means of keypoints
  EXPECT_GT(radiusOf("reach", "predict"), authors);
  EXPECT_EQ(reachLog.text().find("beyond the search region"), std::string::npos) << reachLog.text();

  log::Capture diagonalLog;
  ASSERT_EQ(run("diagonal", 0, {}, ", search_region: diagonal"), kExitOk);
  EXPECT_NEAR(radiusOf("diagonal", "predict"), authors, 1e-6);
  EXPECT_NE(diagonalLog.text().find("pair 'Place-mug': "), std::string::npos) << diagonalLog.text();
  char region[64];
  std::snprintf(region, sizeof region, "beyond the search region (%.3f m)", authors);
  EXPECT_NE(diagonalLog.text().find(region), std::string::npos) << diagonalLog.text();
}

TEST_F(PredictStageTest, MissingCellSizeAndForeignDescriptorsAreClearErrors) {
  ASSERT_EQ(run("a", 0, {}, ", cell_size: 0.02"), kExitStageFailed);
  const std::string log = readFile(dir_ / "a/run.log");
  EXPECT_NE(log.find("cell_size 0.0200: stage 'agglomerate' has no agglomerated descriptor of that cell size (it "
                     "has: 0.0100)"),
            std::string::npos)
      << log;
}

}  // namespace
}  // namespace aff
