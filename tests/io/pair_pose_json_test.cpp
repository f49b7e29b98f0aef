// The small JSON records between stages: a pair's training pose and a scene's prediction summary
// round-trip with every field, and a missing or mistyped key names the file and the key.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "pipeline/core/error.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/pair_pose_json.h"
#include "pipeline/io/prediction_summary_json.h"
#include "tests/test_util.h"

namespace aff {
namespace {

TEST(PairPoseJson, EveryFieldRoundTripsAndBadFilesNameTheKey) {
  test::TempDir dir;
  PairPose p;
  p.pair = "Hang-cap";
  p.category = "Hang";
  p.query = "cap";
  p.scene = "hanging-rack";
  for (int k = 0; k < 16; ++k) p.pose(k / 4, k % 4) = 0.1 * k - 0.35;
  p.clearance = 0.00093;
  p.penetration = 0;
  p.tolerance = 0.005;
  p.contactLow = 0.375;
  p.contactHigh = 0.5;
  p.sourceFile = "configs/affordances/Hang-cap.yaml";
  p.reference = Vec3d(0.1, -0.2, 1.5);
  p.focus = PairFocus{Vec3d(0, 0.03, 1.135), 0.03, 0.3, Vec3d(0, 0.03, 1.05), 0.006};
  p.focus->probeTop = Vec3d(0, 0.002, 1.184);
  p.focus->probeLength = 0.1;
  p.focus->probeRadius = 0.01;
  p.focus->probeShare = 0.2;
  p.floor = true;
  writePairPose(dir / "p.json", p);
  const PairPose back = readPairPose(dir / "p.json");
  EXPECT_EQ(back.pair, p.pair);
  EXPECT_EQ(back.category, p.category);
  EXPECT_EQ(back.query, p.query);
  EXPECT_EQ(back.scene, p.scene);
  EXPECT_EQ(back.pose, p.pose);
  EXPECT_EQ(back.clearance, p.clearance);
  EXPECT_EQ(back.tolerance, p.tolerance);
  EXPECT_EQ(back.contactLow, p.contactLow);
  EXPECT_EQ(back.contactHigh, p.contactHigh);
  EXPECT_EQ(back.sourceFile, p.sourceFile);
  ASSERT_TRUE(back.reference.has_value());
  EXPECT_EQ(*back.reference, *p.reference);
  ASSERT_TRUE(back.focus.has_value());
  EXPECT_EQ(back.focus->center, p.focus->center);
  EXPECT_EQ(back.focus->radius, p.focus->radius);
  EXPECT_EQ(back.focus->share, p.focus->share);
  EXPECT_EQ(back.focus->streamTop, p.focus->streamTop);
  EXPECT_EQ(back.focus->streamRadius, p.focus->streamRadius);
  EXPECT_EQ(back.focus->probeTop, p.focus->probeTop);
  EXPECT_EQ(back.focus->probeLength, p.focus->probeLength);
  EXPECT_EQ(back.focus->probeRadius, p.focus->probeRadius);
  EXPECT_EQ(back.focus->probeShare, p.focus->probeShare);
  EXPECT_TRUE(back.floor);
  EXPECT_EQ(formatPairPose(back), readFile(dir / "p.json"));
  std::string text = readFile(dir / "p.json");
  text.replace(text.find("\"scene\""), 7, "\"scen\"");
  test::writeText(dir / "bad.json", text);
  EXPECT_EQ(test::errorOf(readPairPose, dir / "bad.json"), ": scene: missing");
  text = readFile(dir / "p.json");
  text.replace(text.find("0.375"), 5, "0.875");
  test::writeText(dir / "contact.json", text);
  EXPECT_EQ(test::errorOf(readPairPose, dir / "contact.json"),
            ": contact_heights: expected 0 <= lowest <= highest <= 1, got 0.875000, 0.500000");
  text = readFile(dir / "p.json");
  text.replace(text.find("\"share\": 0.3"), 12, "\"share\": 1.5");
  test::writeText(dir / "share.json", text);
  EXPECT_EQ(test::errorOf(readPairPose, dir / "share.json"), ": focus.share: expected 0 < share < 1, got 1.500000");
  text = readFile(dir / "p.json");
  text.replace(text.find("\"length\": 0.1"), 13, "\"length\": -1");
  test::writeText(dir / "probe.json", text);
  EXPECT_EQ(test::errorOf(readPairPose, dir / "probe.json"),
            ": focus.probe.length: expected a length > 0, got -1.000000");
  text = readFile(dir / "p.json");
  text.replace(text.find("\"floor\": true"), 13, "\"floor\": 1");
  test::writeText(dir / "floor.json", text);
  EXPECT_EQ(test::errorOf(readPairPose, dir / "floor.json"), ": floor: expected true or false, got a number");
  p.floor = false;  // written only when set: older files read as before
  EXPECT_EQ(formatPairPose(p).find("floor"), std::string::npos);
  test::writeText(dir / "pose.json", "{\"pose\": [1, 2]}");
  EXPECT_EQ(test::errorOf(readPairPose, dir / "pose.json"), ": pair: missing");
}

TEST(PredictionSummaryJson, EveryFieldRoundTripsAndBadFilesNameTheKey) {
  test::TempDir dir;
  PredictionSummary s;
  s.scene = "scene9000_00";
  s.mode = "agglomerated";
  s.cellSize = 0.0075;
  s.backend = "delaunay";
  s.kernel = "authors";
  s.normaliser = "trained";
  s.threshold = 0.7;
  s.scoresFrom = 0.3;
  s.scenePoints = 123456;
  s.testPoints = 1234;
  s.searchRadius = 0.433;
  s.pairs = 5;
  s.centroids = 9000;
  s.keypoints = 12000;
  s.matches = 77;
  s.testPointsWithAMatch = 40;
  s.matchesPerCategory = {{"Place", 70}, {"Sit", 7}};
  s.matchesPerPair = {{"Place-mug", 70}, {"Sit-human-sitting", 7}};
  s.collisionTest = true;
  s.rejectedByCollision = 3;
  s.rejectedPerCategory = {{"Place", 3}};
  s.refine = true;
  s.refineSeeds = 12;
  s.refinedMatches = 4;
  s.refinedPerCategory = {{"Fill", 4}};
  s.refineRejectedByCollision = 2;
  writePredictionSummary(dir / "s.json", s);
  const PredictionSummary back = readPredictionSummary(dir / "s.json");
  EXPECT_EQ(back.scene, s.scene);
  EXPECT_EQ(back.mode, s.mode);
  EXPECT_EQ(back.cellSize, s.cellSize);
  EXPECT_EQ(back.backend, s.backend);
  EXPECT_EQ(back.kernel, s.kernel);
  EXPECT_EQ(back.normaliser, s.normaliser);
  EXPECT_EQ(back.threshold, s.threshold);
  EXPECT_EQ(back.scoresFrom, s.scoresFrom);
  EXPECT_EQ(back.scenePoints, s.scenePoints);
  EXPECT_EQ(back.testPoints, s.testPoints);
  EXPECT_EQ(back.searchRadius, s.searchRadius);
  EXPECT_EQ(back.pairs, s.pairs);
  EXPECT_EQ(back.centroids, s.centroids);
  EXPECT_EQ(back.keypoints, s.keypoints);
  EXPECT_EQ(back.matches, s.matches);
  EXPECT_EQ(back.testPointsWithAMatch, s.testPointsWithAMatch);
  EXPECT_EQ(back.matchesPerCategory, s.matchesPerCategory);
  EXPECT_EQ(back.matchesPerPair, s.matchesPerPair);
  EXPECT_EQ(back.collisionTest, s.collisionTest);
  EXPECT_EQ(back.rejectedByCollision, s.rejectedByCollision);
  EXPECT_EQ(back.rejectedPerCategory, s.rejectedPerCategory);
  EXPECT_EQ(back.refine, s.refine);
  EXPECT_EQ(back.refineSeeds, s.refineSeeds);
  EXPECT_EQ(back.refinedMatches, s.refinedMatches);
  EXPECT_EQ(back.refinedPerCategory, s.refinedPerCategory);
  EXPECT_EQ(back.refineRejectedByCollision, s.refineRejectedByCollision);
  EXPECT_EQ(formatPredictionSummary(back), readFile(dir / "s.json"));
  s.mode = "single";
  s.cellSize.reset();
  writePredictionSummary(dir / "single.json", s);
  EXPECT_FALSE(readPredictionSummary(dir / "single.json").cellSize.has_value());
  std::string text = readFile(dir / "s.json");
  text.replace(text.find("\"matches\": 77"), 13, "\"matches\": -1");
  test::writeText(dir / "bad.json", text);
  EXPECT_EQ(test::errorOf(readPredictionSummary, dir / "bad.json"),
            ": matches: expected a count, got a negative or fractional number");
  text = readFile(dir / "s.json");
  text.replace(text.find("\"scores_from\": 0.3"), 18, "\"scores_from\": 0.9");
  test::writeText(dir / "above.json", text);
  EXPECT_EQ(test::errorOf(readPredictionSummary, dir / "above.json"),
            ": scores_from: 0.900000 is not in [0, threshold 0.700000]");
  // A summary written before refinement existed reads as one without it; a partial one is an error.
  nlohmann::json old = nlohmann::json::parse(readFile(dir / "s.json"));
  for (const char* key :
       {"refine", "refine_seeds", "refined_matches", "refined_per_category", "refine_rejected_by_collision"})
    old.erase(key);
  test::writeText(dir / "old.json", old.dump(2));
  const PredictionSummary before = readPredictionSummary(dir / "old.json");
  EXPECT_FALSE(before.refine);
  EXPECT_EQ(before.refinedMatches, 0u);
  old["refine"] = true;
  test::writeText(dir / "partial.json", old.dump(2));
  EXPECT_EQ(test::errorOf(readPredictionSummary, dir / "partial.json"), ": refine_seeds: missing");
}

}  // namespace
}  // namespace aff
