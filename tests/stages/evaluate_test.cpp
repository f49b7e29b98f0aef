// The evaluation on hand-built cases with known answers: the oracle's verdicts for an object standing
// on a table, floating above it, sunk into it, under a shelf board, a container under a tap or not
// (or under a board, which is no tap),
// a ring hung on a bar or not, a cap on a peg or on a wall's top, a rider with a seat and both feet on pegs or not; the
// baseline comparison on hand-made prediction tables with known precision and recall; the ROC of scores that sort the
// verdicts perfectly; and the stage end to end.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "pipeline/engine/log.h"
#include "pipeline/engine/runner.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/predictions_csv.h"
#include "pipeline/io/vdb_store.h"
#include "stages/assets/csg.h"
#include "stages/builtin.h"
#include "stages/evaluate/metrics.h"
#include "stages/evaluate/oracle.h"
#include "tests/csg_util.h"
#include "tests/test_util.h"

namespace aff {
namespace {

// A table top 1 x 1 m at z = 0.75 (1 cm grid), and whatever `extra` adds.
std::vector<Vec3f> tableTop(const std::vector<Vec3f>& extra = {}) {
  std::vector<Vec3f> points;
  for (int i = 0; i <= 100; ++i)
    for (int j = 0; j <= 100; ++j) points.emplace_back(0.01f * i, 0.01f * j, 0.75f);
  points.insert(points.end(), extra.begin(), extra.end());
  return points;
}

// A horizontal board of points at height z over [x0, x1] x [y0, y1].
std::vector<Vec3f> board(float x0, float x1, float y0, float y1, float z) {
  std::vector<Vec3f> points;
  for (float x = x0; x <= x1; x += 0.01f)
    for (float y = y0; y <= y1; y += 0.01f) points.emplace_back(x, y, z);
  return points;
}

// A 10 cm cube in the object frame (bottom at z = 0, centred on x = y = 0).
const OracleObject& cube() {
  static const OracleObject object(
      meshCsg(test::csgFromYaml("{box: {size: [0.1, 0.1, 0.1], center: [0, 0, 0.05]}}"), 0.004), OracleOptions{});
  return object;
}

Mat4d at(double x, double y, double z) {
  Mat4d m = Mat4d::Identity();
  m(0, 3) = x, m(1, 3) = y, m(2, 3) = z;
  return m;
}

TEST(Oracle, PlaceOnATableAboveItSunkAndUnderAShelf) {
  const std::vector<Vec3f> table = tableTop();
  const SceneOracle oracle(table, OracleOptions{});
  const Verdict standing = oracle.judge(cube(), at(0.5, 0.5, 0.751), "Place");
  EXPECT_TRUE(standing.valid()) << standing.reason;
  EXPECT_GE(cube().base().size(), 40u);
  EXPECT_EQ(standing.support, cube().base().size());  // the whole base on the table
  for (const auto& b : cube().base()) EXPECT_LE(b.z(), 0.005);
  EXPECT_EQ(standing.inside, 0u);
  // Over the table's edge (x = 1): a quarter of the base off it stands; three quarters off, it falls.
  const Verdict quarterOff = oracle.judge(cube(), at(0.975, 0.5, 0.751), "Place");
  EXPECT_TRUE(quarterOff.valid()) << quarterOff.reason;
  const Verdict mostlyOff = oracle.judge(cube(), at(1.025, 0.5, 0.751), "Place");
  EXPECT_STREQ(mostlyOff.reason, reason::kNoSupport);
  EXPECT_LE(mostlyOff.support, cube().base().size() / 2);  // 40 % of the footprint is over the table
  const Verdict floating = oracle.judge(cube(), at(0.5, 0.5, 0.85), "Place");
  EXPECT_STREQ(floating.reason, reason::kNoSupport);
  EXPECT_EQ(floating.support, 0u);
  const Verdict sunk = oracle.judge(cube(), at(0.5, 0.5, 0.72), "Place");
  EXPECT_STREQ(sunk.reason, reason::kPenetration);
  EXPECT_GT(sunk.inside, 50u);
  EXPECT_NEAR(sunk.deepest, 0.03, 0.005);
  // A shelf board 2 cm above the cube's top: no room to put it there.
  const std::vector<Vec3f> shelf = tableTop(board(0.3f, 0.7f, 0.3f, 0.7f, 0.871f));
  const SceneOracle underShelf(shelf, OracleOptions{});
  const Verdict enclosed = underShelf.judge(cube(), at(0.5, 0.5, 0.751), "Place");
  EXPECT_STREQ(enclosed.reason, reason::kEnclosed);
  EXPECT_GE(enclosed.above, 64u);  // the footprint less a centimetre each side, on a 1 cm grid
  // The same board 40 cm up leaves the cube's own height free.
  const std::vector<Vec3f> high = tableTop(board(0.3f, 0.7f, 0.3f, 0.7f, 1.25f));
  EXPECT_TRUE(SceneOracle(high, OracleOptions{}).judge(cube(), at(0.5, 0.5, 0.751), "Place").valid());
  // A turned pose is judged in the object's own frame: turned 45 degrees about Z it still stands.
  Mat4d turned = at(0.5, 0.5, 0.751);
  turned.topLeftCorner<3, 3>() = Eigen::AngleAxisd(M_PI / 4, Vec3d::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(oracle.judge(cube(), turned, "Place").valid());
}

TEST(Oracle, FillNeedsATapAboveTheOpening) {
  // A tap: a short column of points 25 cm above the table, over the container's middle.
  std::vector<Vec3f> tap;
  for (int k = 0; k < 5; ++k) tap.emplace_back(0.5f, 0.5f, 1.0f + 0.01f * k);
  const std::vector<Vec3f> withTap = tableTop(tap), without = tableTop();
  EXPECT_TRUE(SceneOracle(withTap, OracleOptions{}).judge(cube(), at(0.5, 0.5, 0.751), "Fill").valid());
  const Verdict dry = SceneOracle(without, OracleOptions{}).judge(cube(), at(0.5, 0.5, 0.751), "Fill");
  EXPECT_STREQ(dry.reason, reason::kNoTap);
  // The tap must be over the opening, not beside the container.
  std::vector<Vec3f> beside;
  for (int k = 0; k < 5; ++k) beside.emplace_back(0.8f, 0.5f, 1.0f + 0.01f * k);
  const std::vector<Vec3f> besideTap = tableTop(beside);
  EXPECT_STREQ(SceneOracle(besideTap, OracleOptions{}).judge(cube(), at(0.5, 0.5, 0.751), "Fill").reason,
               reason::kNoTap);
  // A tap with its arm running off in one direction at the outlet's height is a tap; a board over
  // the container (a stool's seat, a table top) is not, though something is above the opening.
  std::vector<Vec3f> arm = tap;
  for (int k = 1; k <= 30; ++k) arm.emplace_back(0.5f - 0.01f * k, 0.5f, 1.01f);
  const Verdict filled = SceneOracle(tableTop(arm), OracleOptions{}).judge(cube(), at(0.5, 0.5, 0.751), "Fill");
  EXPECT_TRUE(filled.valid()) << filled.reason;
  EXPECT_EQ(filled.outletSectors, 1);
  const Verdict seat = SceneOracle(tableTop(board(0.3f, 0.7f, 0.3f, 0.7f, 1.2f)), OracleOptions{})
                           .judge(cube(), at(0.5, 0.5, 0.751), "Fill");
  EXPECT_STREQ(seat.reason, reason::kNoTap);
  EXPECT_GT(seat.above, 0u);
  EXPECT_EQ(seat.outletSectors, 8);
}

TEST(Oracle, HangNeedsABarThroughTheHook) {
  // A ring standing upright (its hole along Y): the tube 1.5 cm thick around a 5 cm circle, spanning
  // z 1.37 .. 1.50 when posed; the hole's top at 1.47. A bar along Y rests 5 mm under it.
  static const OracleObject ring(
      meshCsg(test::csgFromYaml("{torus: {major: 0.05, minor: 0.015, center: [0, 0, 0.065], rotate: [90, 0, 0]}}"),
              0.002),
      OracleOptions{});
  const Mat4d pose = at(0.5, 0.5, 1.37);
  auto bar = [](float z) {
    std::vector<Vec3f> points;
    for (int k = -40; k <= 40; ++k) points.emplace_back(0.5f, 0.5f + 0.001f * k, z);
    return points;
  };
  const std::vector<Vec3f> resting = bar(1.465f);
  const Verdict hung = SceneOracle(resting, OracleOptions{}).judge(ring, pose, "Hang");
  EXPECT_TRUE(hung.valid()) << hung.reason << " inside " << hung.inside;
  EXPECT_GT(hung.bar, 0u);
  const std::vector<Vec3f> nothing = {Vec3f(3, 3, 0)};
  EXPECT_STREQ(SceneOracle(nothing, OracleOptions{}).judge(ring, pose, "Hang").reason, reason::kNoBar);
  // A bar through the ring's material (the tube's centre line at the top) is a penetration.
  const std::vector<Vec3f> through = bar(1.485f);
  EXPECT_STREQ(SceneOracle(through, OracleOptions{}).judge(ring, pose, "Hang").reason, reason::kPenetration);
}

TEST(Oracle, HangIsHeldFromAboveWithFreeSpaceUnder) {
  // A cap: a dome 1 cm thick, 10 cm high, open at the bottom; posed with its rim at z = 1.
  static const OracleObject cap(
      meshCsg(test::csgFromYaml("{difference: [{sphere: {radius: 0.1}}, {sphere: {radius: 0.09}}, "
                                "{box: {size: [0.3, 0.3, 0.2], center: [0, 0, -0.1]}}]}"),
              0.002),
      OracleOptions{});
  const Mat4d pose = at(0.5, 0.5, 1.0);
  // A peg under the crown, inside it (its wall out of the picture): held from above, nothing under it.
  std::vector<Vec3f> peg;
  for (int k = -30; k <= 30; ++k) peg.emplace_back(0.5f, 0.5f + 0.001f * k, 1.08f);
  const Verdict onPeg = SceneOracle(peg, OracleOptions{}).judge(cap, pose, "Hang");
  EXPECT_TRUE(onPeg.valid()) << onPeg.reason;
  EXPECT_GE(onPeg.bar, 61u);  // the peg's points under the crown
  EXPECT_EQ(onPeg.under, 0u);
  // A rail 2.5 cm thick across the opening, its top 1 mm under the rim: it rests on the rail.
  std::vector<Vec3f> rail;
  for (float y = 0.3f; y <= 0.7f; y += 0.005f)
    for (float a = 0; a < 6.28f; a += 0.3f)
      rail.emplace_back(0.5f + 0.0125f * std::cos(a), y, 0.9865f + 0.0125f * std::sin(a));
  const Verdict onRail = SceneOracle(rail, OracleOptions{}).judge(cap, pose, "Hang");
  EXPECT_TRUE(onRail.valid()) << onRail.reason;
  EXPECT_GT(onRail.bar, 0u);
  // A wall's top edge under the crown holds it from above too, but the wall goes on down: propped.
  std::vector<Vec3f> wall;
  for (float y = 0.3f; y <= 0.7f; y += 0.01f)
    for (float z = 0.5f; z <= 1.075f; z += 0.01f) wall.emplace_back(0.5f, y, z);
  const Verdict onWall = SceneOracle(wall, OracleOptions{}).judge(cap, pose, "Hang");
  EXPECT_STREQ(onWall.reason, reason::kPropped);
  EXPECT_GT(onWall.bar, 0u);
  EXPECT_GE(onWall.under, 80u);  // 17 cm of the wall across the footprint, 5 to 10 cm under the rim, on a 1 cm grid
  // Beside a wall, with nothing under the crown: nothing to hang from.
  std::vector<Vec3f> beside;
  for (float y = 0.3f; y <= 0.7f; y += 0.01f)
    for (float z = 0.5f; z <= 1.2f; z += 0.01f) beside.emplace_back(0.61f, y, z);
  EXPECT_STREQ(SceneOracle(beside, OracleOptions{}).judge(cap, pose, "Hang").reason, reason::kNoBar);
}

TEST(Oracle, RideNeedsASeatAndBothFeetOnSomething) {
  // A rider: two feet (soles 25 cm long at z = 0, x = +-0.25) under a body whose underside, 30 cm up,
  // sits on the seat.
  static const OracleObject rider(meshCsg(test::csgFromYaml(test::riderCsg()), 0.004), OracleOptions{});
  const Mat4d pose = at(1, 1, 0.4);
  const std::vector<Vec3f> seat = board(0.9f, 1.1f, 0.9f, 1.1f, 0.695f);
  auto with = [&](std::vector<std::vector<Vec3f>> parts) {
    std::vector<Vec3f> points = seat;
    for (const auto& p : parts) points.insert(points.end(), p.begin(), p.end());
    return points;
  };
  // Pegs: 3 cm wide strips across the middle of each sole, 5 mm under it.
  const std::vector<Vec3f> left = board(0.7f, 0.8f, 0.99f, 1.01f, 0.395f),
                           right = board(1.2f, 1.3f, 0.99f, 1.01f, 0.395f);
  const std::vector<Vec3f> pegs = with({left, right});
  const Verdict riding = SceneOracle(pegs, OracleOptions{}).judge(rider, pose, "Ride");
  EXPECT_TRUE(riding.valid()) << riding.reason;
  EXPECT_GT(riding.seat, 0u);
  // The same pegs fall far short of a Place object's support (most of the base).
  EXPECT_LT(double(riding.support), 0.6 * double(rider.base().size()));
  // One foot on a peg, the other in the air; no pegs at all; the feet on pegs with no seat.
  EXPECT_STREQ(SceneOracle(with({left}), OracleOptions{}).judge(rider, pose, "Ride").reason, reason::kNoSupport);
  EXPECT_STREQ(SceneOracle(seat, OracleOptions{}).judge(rider, pose, "Ride").reason, reason::kNoSupport);
  std::vector<Vec3f> pegsOnly = left;
  pegsOnly.insert(pegsOnly.end(), right.begin(), right.end());
  EXPECT_STREQ(SceneOracle(pegsOnly, OracleOptions{}).judge(rider, pose, "Ride").reason, reason::kNoSeat);
  // Both feet on the ground under the seat rides too.
  const std::vector<Vec3f> ground = with({board(0.6f, 1.4f, 0.8f, 1.2f, 0.398f)});
  EXPECT_TRUE(SceneOracle(ground, OracleOptions{}).judge(rider, pose, "Ride").valid());
}

TEST(Oracle, TheNearFieldComparesTheSceneWithTheTrainingRelation) {
  // Trained standing on a slab: the near field is the cube's bottom.
  const Mesh slab = meshCsg(test::csgFromYaml("{box: {size: [0.6, 0.6, 0.04], center: [0, 0, -0.02]}}"), 0.004);
  const NearField field =
      nearFieldOf(cube().mesh(), at(0, 0, 0.001), *contactField(slab, OracleOptions{}), OracleOptions{});
  ASSERT_EQ(field.points.size(), OracleOptions{}.nearFieldPoints);  // of the hundreds that came near
  for (const auto& p : field.points) EXPECT_LT(p.z(), 0.025f);      // only the bottom comes that near
  const std::vector<Vec3f> table = tableTop();
  const Verdict standing = SceneOracle(table, OracleOptions{}).judge(cube(), at(0.5, 0.5, 0.751), "Place", &field);
  EXPECT_TRUE(standing.valid()) << standing.reason;
  EXPECT_GT(standing.nearField, 0.95);
  // Against a wall with nothing under it: what touches is its side, not its bottom.
  std::vector<Vec3f> wall;
  for (float y = 0.3f; y <= 0.7f; y += 0.01f)
    for (float z = 0.5f; z <= 1.2f; z += 0.01f) wall.emplace_back(0.551f, y, z);
  const Verdict beside = SceneOracle(wall, OracleOptions{}).judge(cube(), at(0.5, 0.5, 0.751), "Place", &field);
  EXPECT_STREQ(beside.reason, reason::kNoContact);
  EXPECT_LT(beside.nearField, 0.5);
}

TEST(Oracle, OptionsOutsideTheirRangesAreRefusedByName) {
  OracleOptions bar;
  bar.barThickness = 0.2;
  try {
    bar.check();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "oracle options: bar_thickness (0.2) must be less than hang_clearance (0.1)");
  }
  OracleOptions o;
  o.supportGap = -1;
  try {
    o.check();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "oracle options: support_gap: -1 is out of range (allowed: a number > 0 and <= 0.2)");
  }
}

Prediction row(const std::string& scene, std::uint64_t t, const std::string& pair, int o, double score) {
  Prediction p;
  p.scene = scene;
  p.testPoint = t;
  p.pair = pair;
  p.category = pair.substr(0, pair.find('-'));
  p.orientation = o;
  p.score = score;
  return p;
}

TEST(Metrics, AgainstTheBaselineOnHandMadeTables) {
  // Baseline: Place-mug at test points 1, 2, 3 (orientation 0), Hang-cap at 5.
  const std::vector<Prediction> single = {row("s", 1, "Place-mug", 0, 0.9), row("s", 2, "Place-mug", 0, 0.8),
                                          row("s", 3, "Place-mug", 0, 0.75), row("s", 5, "Hang-cap", 2, 0.9),
                                          row("s", 9, "Place-mug", 0, 0.5)};  // below the threshold
  // Agglomerated: Place-mug at 1 (same orientation), 2 (another orientation), 4 (not in the baseline);
  // nothing for Hang-cap; and a score below the threshold that does not count.
  const std::vector<Prediction> agglomerated = {row("s", 1, "Place-mug", 0, 0.95), row("s", 2, "Place-mug", 3, 0.8),
                                                row("s", 4, "Place-mug", 1, 0.71), row("s", 3, "Place-mug", 0, 0.69)};
  const std::vector<PairComparison> c = compareWithBaseline(agglomerated, single, 0.7);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].pair, "Hang-cap");
  EXPECT_EQ(c[0].byPair.tp, 0u);
  EXPECT_EQ(c[0].byPair.fn, 1u);
  EXPECT_FALSE(c[0].byPair.precision().has_value());  // no predictions
  EXPECT_EQ(*c[0].byPair.recall(), 0.0);
  EXPECT_EQ(c[1].pair, "Place-mug");
  EXPECT_EQ(c[1].byPair.tp, 2u);  // test points 1 and 2
  EXPECT_EQ(c[1].byPair.fp, 1u);  // 4
  EXPECT_EQ(c[1].byPair.fn, 1u);  // 3
  EXPECT_DOUBLE_EQ(*c[1].byPair.precision(), 2.0 / 3);
  EXPECT_DOUBLE_EQ(*c[1].byPair.recall(), 2.0 / 3);
  EXPECT_EQ(c[1].byOrientation.tp, 1u);  // only test point 1 has the same orientation
  EXPECT_EQ(c[1].byOrientation.fp, 2u);
  EXPECT_EQ(c[1].byOrientation.fn, 2u);
  const CategoryTable t = categoryTable(c, false);
  EXPECT_EQ(t.overall.pooled.tp, 2u);
  EXPECT_EQ(t.overall.pooled.fn, 2u);
  EXPECT_DOUBLE_EQ(*t.overall.pooled.recall(), 0.5);
  // The paper's average: the mean of the categories' measures (Hang's recall 0, Place's 2/3).
  EXPECT_DOUBLE_EQ(*t.categoryMeanRecall, 1.0 / 3);
  EXPECT_DOUBLE_EQ(*t.categoryMeanPrecision, 2.0 / 3);  // Hang has no precision
}

TEST(Metrics, TheCalibrationCurveCountsAgreementAsTheThresholdMoves) {
  // The tables of the test above: at the threshold 0.7 the curve is compareWithBaseline's pair level.
  const std::vector<Prediction> single = {row("s", 1, "Place-mug", 0, 0.9), row("s", 2, "Place-mug", 0, 0.8),
                                          row("s", 3, "Place-mug", 0, 0.75), row("s", 5, "Hang-cap", 2, 0.9),
                                          row("s", 9, "Place-mug", 0, 0.5)};
  const std::vector<Prediction> agglomerated = {row("s", 1, "Place-mug", 0, 0.95), row("s", 2, "Place-mug", 3, 0.8),
                                                row("s", 2, "Place-mug", 5, 0.85), row("s", 4, "Place-mug", 1, 0.71),
                                                row("s", 3, "Place-mug", 0, 0.69)};
  BaselineCalibration calibration;
  calibration.add(agglomerated, single, 0.7);
  EXPECT_EQ(calibration.categories(), (std::vector<std::string>{"Hang", "Place", "all"}));
  const auto curve = calibration.curve("all", 0.3);
  ASSERT_EQ(curve.size(), 71u);  // 0.30, 0.31, ..., 1.00
  EXPECT_DOUBLE_EQ(curve.front().threshold, 0.3);
  auto at = [&](double threshold) {
    for (const auto& p : curve)
      if (std::abs(p.threshold - threshold) < 1e-9) return p.counts;
    ADD_FAILURE() << "no point at " << threshold;
    return Counts{};
  };
  // 0.70: test points 1, 2 agree, 4 is extra, 3 (0.69) and Hang-cap missed; as compareWithBaseline.
  EXPECT_EQ(at(0.7).tp, 2u);
  EXPECT_EQ(at(0.7).fp, 1u);
  EXPECT_EQ(at(0.7).fn, 2u);
  // 0.69 takes test point 3 (a score exactly on the grid counts); 0.72 drops 4; 0.86 keeps only 1.
  EXPECT_EQ(at(0.69).tp, 3u);
  EXPECT_EQ(at(0.72).fp, 0u);
  EXPECT_EQ(at(0.86).tp, 1u);
  EXPECT_EQ(at(0.86).fn, 3u);
  EXPECT_EQ(at(1.0).tp + at(1.0).fp, 0u);
  // Best F1: 0.75 (tp 3, fp 1, fn 1) at every threshold from 0.30 to 0.69; the lowest of a tie wins.
  const auto best = calibration.best("all", 0.3);
  ASSERT_TRUE(best.has_value());
  EXPECT_NEAR(*best->counts.f1(), 0.75, 1e-12);
  EXPECT_NEAR(best->threshold, 0.3, 1e-12);
  EXPECT_EQ(calibration.best("Hang", 0.3)->counts.tp, 0u);
  EXPECT_TRUE(calibration.curve("Ride", 0.3).empty());
  // From 0.7 up only, the best is 0.72 (F1 2/3 against 0.7's 4/7).
  EXPECT_NEAR(calibration.best("all", 0.7)->threshold, 0.72, 1e-12);
}

TEST(Metrics, RocOfScoresThatSortTheVerdictsPerfectly) {
  // Valid predictions all score 0.8 or more, invalid ones 0.6 or less.
  const std::vector<double> scores = {0.95, 0.9, 0.8, 0.6, 0.4, 0.1};
  const std::vector<bool> valid = {true, true, true, false, false, false};
  const auto curve = rocCurve(scores, valid, 20);
  ASSERT_EQ(curve.size(), 21u);
  EXPECT_EQ(curve.front().threshold, 0.0);
  EXPECT_EQ(curve.back().threshold, 1.0);
  EXPECT_DOUBLE_EQ(*curve[0].precision(), 0.5);  // everything predicted
  EXPECT_DOUBLE_EQ(*curve[0].recall(), 1.0);
  for (const auto& p : curve)
    if (p.threshold > 0.6 && p.threshold <= 0.8) {
      EXPECT_DOUBLE_EQ(*p.precision(), 1.0) << p.threshold;
      EXPECT_DOUBLE_EQ(*p.recall(), 1.0) << p.threshold;
    }
  const auto best = bestByF1(curve);
  ASSERT_TRUE(best.has_value());
  EXPECT_DOUBLE_EQ(*best->f1(), 1.0);
  EXPECT_NEAR(best->threshold, 0.65, 1e-9);            // the lowest threshold that separates them
  EXPECT_FALSE(curve.back().precision().has_value());  // nothing scores 1
  // Judged from 0.3 up only, the curve starts there (0.30 on the grid), and its best is 0.65 still.
  const auto from = rocCurve(scores, valid, 20, 0.3);
  ASSERT_EQ(from.size(), 15u);
  EXPECT_NEAR(from.front().threshold, 0.3, 1e-9);
  EXPECT_NEAR(bestByF1(from)->threshold, 0.65, 1e-9);
}

}  // namespace
}  // namespace aff

// The stage end to end on a small pipeline whose agglomerated descriptor cannot merge anything
// (0.5 mm cells, keyed by pair and orientation): it scores as the single baseline does, so against
// the baseline it must find precision and recall of about 1, and every prediction gets a verdict.
namespace aff {
namespace {

class EvaluateStageTest : public ::testing::Test {
 protected:
  EvaluateStageTest() {
    registerBuiltinStages(registry_);
    initializeVdb();
  }
  std::string config(const std::string& evaluateInputs = "[read, predict, single, objects, pairs]",
                     const std::string& evaluateOptions = "{threshold: 0.3, roc_min_score: 0.1}") {
    return "version: 1\nrun: {output: '" + (dir_ / "out").string() +
           "', seed: 5}\nstages:\n"
           "  - tag: objects\n    type: assets.objects\n    options: {library: '" AFF_SOURCE_DIR
           "/configs/objects', objects: [mug, wood-table], source: procedural}\n"
           "  - tag: pairs\n    type: assets.pairs\n    options: {folder: '" AFF_SOURCE_DIR
           "/configs/affordances', pairs: [Place-mug]}\n"
           "  - tag: train\n    type: train.interaction\n    inputs: [objects, pairs]\n"
           "    options: {query_samples: 3000, scene_samples: 6000, keypoints: 64}\n"
           "  - tag: agglomerate\n    type: agglomerate.descriptors\n"
           "    options: {cell_sizes: [0.0005], key: affordance_orientation}\n"
           "  - tag: scenes\n    type: synthesize.scenes\n    inputs: []\n"
           "    options: {count: 2, room_size: [3, 4], resolution: 0.05}\n"
           "  - tag: read\n    type: readers.scannet\n    options: {voxel_size: 0.05}\n"
           "  - tag: predict\n    type: predict.affordances\n    inputs: [read, agglomerate, objects]\n"
           "    options: {cell_size: 0.0005, test_points: 40, threshold: 0.3, write_scores_from: 0.1, refine: "
           "[Place-*],\n"
           "              refine_margin: 0.2, refine_radius: 0.12}\n"
           "  - tag: single\n    type: predict.affordances\n    inputs: [read, train, objects]\n"
           "    options: {mode: single, test_points: 40, threshold: 0.3}\n"
           "  - tag: evaluate\n    type: evaluate.affordances\n    inputs: " +
           evaluateInputs + "\n    options: " + evaluateOptions +
           "\n"
           "  - tag: audit\n    type: render.audit\n    inputs: [evaluate, read, predict, objects]\n"
           "    options: {per_group: 2, width: 64, height: 48}\n";
  }
  test::TempDir dir_;
  StageRegistry registry_;
};

TEST_F(EvaluateStageTest, AnUnmergedDescriptorAgreesWithTheBaselineAndEveryPredictionIsJudged) {
  Plan plan = makePlan(parseConfig(config(), "t.yaml"), registry_);
  ASSERT_EQ(runPlan(plan, RunOptions{}), kExitOk);
  const auto summary = nlohmann::json::parse(readFile(dir_ / "out/evaluate/summary.json"));
  const auto& against = summary["runs"]["predict"]["against_baseline"];
  EXPECT_EQ(against["baseline"], "single");
  EXPECT_GE(std::stod(against["pooled"]["precision"].get<std::string>()), 0.95) << against.dump();
  EXPECT_GE(std::stod(against["pooled"]["recall"].get<std::string>()), 0.95) << against.dump();
  EXPECT_EQ(summary["runs"]["predict"]["all_scores"], true);  // scores from 0.1 up were written
  EXPECT_EQ(summary["runs"]["predict"]["collision_test"], true);
  EXPECT_TRUE(summary["runs"]["predict"]["rejected_by_collision"].contains("all"));
  // Every prediction at or above the lower threshold has a verdict, in the same order, and so has
  // every refined match (predict's refine), in a table of its own.
  std::size_t matches = 0, refined = 0;
  for (const std::string scene : {"scene9000_00", "scene9001_00"}) {
    const auto rows = readPredictionsCsv(dir_ / ("out/predict/" + scene + ".csv"));
    const std::string oracle = readFile(dir_ / ("out/evaluate/oracle/predict/" + scene + ".csv"));
    EXPECT_EQ(std::size_t(std::count(oracle.begin(), oracle.end(), '\n')), rows.size() + 1) << scene;
    matches += std::size_t(std::count_if(rows.begin(), rows.end(), [](const Prediction& p) { return p.score >= 0.3; }));
    const auto refinedRows = readPredictionsCsv(dir_ / ("out/predict/" + scene + "_refined.csv"));
    const std::string judged = readFile(dir_ / ("out/evaluate/oracle/predict/" + scene + "_refined.csv"));
    EXPECT_EQ(std::size_t(std::count(judged.begin(), judged.end(), '\n')), refinedRows.size() + 1) << scene;
    refined += refinedRows.size();
  }
  EXPECT_GT(refined, 0u);
  const auto& place = summary["runs"]["predict"]["oracle"]["Place"];
  // The category's tally holds both; "refined" the refined alone.
  EXPECT_EQ(place["predictions"].get<std::size_t>(), matches + refined);
  EXPECT_EQ(summary["runs"]["predict"]["refined"]["Place"]["predictions"].get<std::size_t>(), refined);
  EXPECT_GT(place["predictions"].get<int>(), 0);
  EXPECT_LE(place["valid"].get<int>(), place["predictions"].get<int>());
  const std::string table = readFile(dir_ / "out/evaluate/table_1.md");
  EXPECT_NE(table.find("| Placing |"), std::string::npos);
  const std::string roc = readFile(dir_ / "out/evaluate/roc.csv");
  EXPECT_NE(roc.find("predict,Place,0.70,"), std::string::npos) << roc.substr(0, 400);
  // The calibration against the baseline is searched from the run's lowest written score (0.1) up.
  const auto& calibrated = against["calibrated"];
  EXPECT_DOUBLE_EQ(calibrated["from"].get<double>(), 0.1);
  const double best = calibrated["categories"]["all"]["threshold"].get<double>();
  EXPECT_GE(best, 0.1);
  EXPECT_GE(std::stod(calibrated["categories"]["all"]["f1"].get<std::string>()),
            std::stod(against["pooled"]["f1"].get<std::string>()) - 1e-9);
  const std::string calibration = readFile(dir_ / "out/evaluate/calibration.csv");
  EXPECT_NE(calibration.find("predict,0.0005,all,0.30,"), std::string::npos) << calibration.substr(0, 300);
  EXPECT_NE(table.find("| All predictions, one threshold |"), std::string::npos);
  // Every afforded place of the ground truth, per run, with what landed on it; by_model adds them up
  // per furniture (here the project's boxes: by object) and category.
  const std::string places = readFile(dir_ / "out/evaluate/places.csv");
  EXPECT_EQ(places.substr(0, places.find('\n') + 1),
            "run,scene,category,object,model,shape,predictions,valid,reached\n");
  std::size_t placeRows = 0, landedPlace = 0, validPlace = 0, reachedPlace = 0;
  for (std::size_t at = places.find('\n') + 1; at < places.size(); at = places.find('\n', at) + 1) {
    const std::string line = places.substr(at, places.find('\n', at) - at);
    if (line.rfind("predict,", 0) != 0 || line.find(",Place,") == std::string::npos) continue;
    std::vector<std::string> f;
    for (std::size_t b = 0, e; b <= line.size(); b = e + 1) {
      e = std::min(line.find(',', b), line.size());
      f.push_back(line.substr(b, e - b));
    }
    ASSERT_EQ(f.size(), 9u) << line;
    ++placeRows;
    landedPlace += std::stoul(f[6]);
    validPlace += std::stoul(f[7]);
    reachedPlace += std::stoul(f[8]);
    EXPECT_EQ(f[8], std::stoul(f[7]) > 0 ? "1" : "0") << line;
  }
  EXPECT_GT(placeRows, 0u);
  const auto& byModel = summary["runs"]["predict"]["by_model"];
  std::size_t modelPlaces = 0, modelLanded = 0, modelValid = 0, modelReached = 0;
  for (const auto& [model, categories] : byModel.items())
    if (categories.contains("Place")) {
      modelPlaces += categories["Place"]["places"].get<std::size_t>();
      modelLanded += categories["Place"]["predictions"].get<std::size_t>();
      modelValid += categories["Place"]["valid"].get<std::size_t>();
      modelReached += categories["Place"]["reached"].get<std::size_t>();
    }
  EXPECT_EQ(modelPlaces, placeRows);
  EXPECT_EQ(modelLanded, landedPlace);
  EXPECT_EQ(modelValid, validPlace);
  EXPECT_EQ(modelReached, reachedPlace);
  EXPECT_EQ(summary["runs"]["predict"]["surface_recall"]["Place"]["reached"].get<std::size_t>(), reachedPlace);
  // The audit: per category and verdict, those that landed on a place of the ground truth apart, a
  // sample of per_group (or all there are), each with its close-up.
  const auto audit = nlohmann::json::parse(readFile(dir_ / "out/audit/audit.json"));
  std::map<std::string, std::size_t> sampled;
  for (const auto& e : audit["images"]) {
    const std::string landed = e["lands_on"].get<std::string>().empty() ? "" : "/landed";
    ++sampled[e["category"].get<std::string>() + "/" + e["reason"].get<std::string>() + landed];
    EXPECT_TRUE(std::filesystem::is_regular_file(dir_ / "out/audit" / e["file"].get<std::string>())) << e.dump();
    EXPECT_EQ(e["valid"].get<bool>(), e["reason"] == "valid") << e.dump();
  }
  ASSERT_FALSE(audit["judged"].empty());
  bool anyLanded = false;
  for (const auto& [group, n] : audit["judged"].items()) {
    EXPECT_EQ(sampled[group], std::min<std::size_t>(2, n.get<std::size_t>())) << group;
    anyLanded = anyLanded || group.find("/landed") != std::string::npos;
  }
  EXPECT_EQ(sampled.size(), audit["judged"].size());
  EXPECT_EQ(anyLanded, landedPlace > 0);
  // Place-mug's own training pose, judged against the table it was trained on, is valid.
  ASSERT_TRUE(summary.contains("training_poses_rejected"));
  EXPECT_TRUE(summary["training_poses_rejected"].empty()) << summary["training_poses_rejected"].dump();
}

// One threshold: without options.threshold the evaluation judges at the threshold the prediction
// stages recorded; stages that disagree are an error naming each; a threshold given is used and the
// log says where it is not a run's own.
TEST_F(EvaluateStageTest, JudgesAtThePredictionsThresholdUnlessGivenOne) {
  const std::string inputs = "[read, predict, single, objects, pairs]";
  {
    Plan plan = makePlan(parseConfig(config(inputs, "{roc_min_score: 0.1}"), "t.yaml"), registry_);
    ASSERT_EQ(runPlan(plan, RunOptions{}), kExitOk);
    EXPECT_EQ(nlohmann::json::parse(readFile(dir_ / "out/evaluate/summary.json"))["threshold"], 0.3);
  }
  {
    log::Capture capture;
    Plan plan = makePlan(
        parseConfig(config(inputs, "{roc_min_score: 0.1}"), "t.yaml", {{"stages.single.options.threshold", "0.4"}}),
        registry_);
    EXPECT_EQ(runPlan(plan, RunOptions{}), kExitStageFailed);
    EXPECT_NE(capture.text().find("the prediction stages were run at different thresholds (predict at 0.3, single "
                                  "at 0.4): give options.threshold to judge them all at one, or run them at one"),
              std::string::npos)
        << capture.text();
  }
  {
    log::Capture capture;
    Plan plan = makePlan(parseConfig(config(inputs, "{threshold: 0.4, roc_min_score: 0.1}"), "t.yaml",
                                     {{"stages.single.options.threshold", "0.4"}}),
                         registry_);
    EXPECT_EQ(runPlan(plan, RunOptions{}), kExitOk);
    EXPECT_NE(capture.text().find("'predict' was predicted at threshold 0.3; judged at 0.4 (options.threshold)"),
              std::string::npos)
        << capture.text();
    EXPECT_EQ(nlohmann::json::parse(readFile(dir_ / "out/evaluate/summary.json"))["threshold"], 0.4);
  }
}

TEST_F(EvaluateStageTest, InputsItCannotUseAreConfigErrors) {
  try {
    makePlan(parseConfig(config("[read, predict]"), "t.yaml"), registry_);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("needs exactly one assets.objects input, the query objects' meshes (got 0)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace aff
