// Pair poses: drop-to-contact against analytic answers, pair YAML errors, and every shipped pair posed
// touching its scene object without interpenetration.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <nlohmann/json.hpp>

#include "pipeline/engine/config.h"
#include "pipeline/engine/log.h"
#include "pipeline/engine/runner.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/descriptor_io.h"
#include "pipeline/io/ply.h"
#include "stages/assets/contact.h"
#include "stages/assets/csg.h"
#include "stages/assets/pair_spec.h"
#include "stages/assets/training_pose.h"
#include "stages/builtin.h"
#include "stages/train/interaction_tensor.h"
#include "tests/csg_util.h"
#include "tests/test_util.h"

namespace aff {
namespace {
namespace fs = std::filesystem;

Mesh solid(const std::string& yaml, double voxel) { return meshCsg(test::csgFromYaml(yaml), voxel); }

TEST(Contact, SphereDropsOntoASlabAtTheGap) {
  const Mesh slab = solid("{box: {size: [0.4, 0.5, 0.2], center: [0, 0, 0.1]}}", 0.005);  // top at z = 0.2
  const SignedDistanceField sdf(slab, 0.003);
  EXPECT_NEAR(sdf.distance(Vec3d(0, 0, 0.203)), 0.003, 2e-4);
  EXPECT_NEAR(sdf.distance(Vec3d(0, 0, 0.1)), -sdf.band(), 1e-6);  // deep inside: saturated, negative
  const Mesh ball = solid("{sphere: {radius: 0.05}}", 0.002);      // centred on the origin
  const auto offset = dropToContact(sdf, ball.positions, Vec3d(0.1, -0.2, 1.0), 0.001);
  ASSERT_TRUE(offset);
  EXPECT_DOUBLE_EQ(offset->x(), 0.1);
  EXPECT_DOUBLE_EQ(offset->y(), -0.2);
  double lowest = 1e9;
  for (const auto& p : ball.positions) lowest = std::min(lowest, double(p.z()) + offset->z());
  EXPECT_NEAR(lowest, 0.201, 5e-4);
  EXPECT_NEAR(sdf.minDistance(ball.positions, *offset), 0.001, 1e-5);
}

TEST(Contact, MissesAndCollisionsAreReported) {
  const Mesh slab = solid("{box: {size: [0.4, 0.5, 0.2], center: [0, 0, 0.1]}}", 0.005);
  const SignedDistanceField sdf(slab, 0.003);
  const Mesh ball = solid("{sphere: {radius: 0.05}}", 0.002);
  EXPECT_FALSE(dropToContact(sdf, ball.positions, Vec3d(1.0, 0, 1.0), 0.001));       // nothing below
  EXPECT_THROW(dropToContact(sdf, ball.positions, Vec3d(0, 0, 0.2), 0.001), Error);  // starts inside
}

std::string pairError(const std::string& name, const std::string& yaml) {
  test::TempDir dir;
  test::writeText(dir / (name + ".yaml"), yaml);
  try {
    loadPairSpec(dir / (name + ".yaml"));
  } catch (const ConfigError& e) {
    std::string text = e.what();
    const std::string prefix = (dir / (name + ".yaml")).string();
    for (auto at = text.find(prefix); at != std::string::npos; at = text.find(prefix))
      text.replace(at, prefix.size(), "F");
    return text;
  }
  return "(no error)";
}

TEST(PairSpec, ErrorsNameTheKeyAndWhatIsAllowed) {
  EXPECT_EQ(
      pairError("Place-mug", "pair: Place-mug\ncategory: Put\nquery: mug\nscene: wood-table\npose: {anchor: [0, 0]}\n"),
      "F:2:11: error: pair 'Place-mug': category: 'Put' is not allowed (allowed: one of: Fill, Hang, Place, Ride, "
      "Sit); did you mean 'Sit'?");
  EXPECT_EQ(
      pairError("Place-mug",
                "pair: Place-cup\ncategory: Place\nquery: mug\nscene: wood-table\npose: [1]\n"
                "reference: [0, 0]\ntolerance: 0.5\n"),
      "F:6:12: error: pair 'Place-mug': reference: [0, 0] has 2 values (allowed: a list of 3 numbers, each >= -10 "
      "and <= 10)\n"
      "F:7:12: error: pair 'Place-mug': tolerance: 0.5 is out of range (allowed: a number > 0 and <= 0.02)\n"
      "F:1:7: error: pair 'Place-mug': pair: 'Place-cup' does not match the file name (allowed: 'Place-mug')\n"
      "F:1:7: error: pair 'Place-mug': pair: 'Place-cup' is not named after its category and query object "
      "(allowed: 'Place-mug')\n"
      "F:5:7: error: pair 'Place-mug': pose: [1] is a list, not a map (allowed: a map of rotate, anchor, target, "
      "drop, gap)");
  EXPECT_EQ(
      pairError("Hang-cap",
                "pair: Hang-cap\ncategory: Hang\nquery: cap\nscene: hanging-rack\n"
                "pose: {anchor: [0, 0, 1], target: [0, 0], gapp: 1}\n"),
      "F:5:43: error: pair 'Hang-cap': pose.gapp: unknown key 'gapp' (allowed: rotate, anchor, target, drop, gap); "
      "did you mean 'gap'?\n"
      "F:5:7: error: pair 'Hang-cap': pose: anchor and target must both give a height or neither (got 3 and 2 "
      "coordinates)");
  EXPECT_EQ(pairError("Fill-cup",
                      "pair: Fill-cup\ncategory: Fill\nquery: cup\nscene: sink-with-tap\npose: {anchor: [0, 0]}\n"
                      "focus: {center: [0, 0.03], share: 0.95, stream: {radius: 0.006}}\n"),
            "F:6:17: error: pair 'Fill-cup': focus.center: [0, 0.03] has 2 values (allowed: a list of 3 numbers, each "
            ">= -10 and <= 10)\n"
            "F:6:35: error: pair 'Fill-cup': focus.share: 0.95 is out of range (allowed: a number > 0 and <= 0.9)\n"
            "F:6:49: error: pair 'Fill-cup': focus.stream.top: required key is missing (allowed: a list of 3 "
            "numbers, each >= -10 and <= 10)");
  EXPECT_EQ(pairError("Hang-cap",
                      "pair: Hang-cap\ncategory: Hang\nquery: cap\nscene: hanging-rack\npose: {}\n"
                      "focus: [0, 0, 1.2]\n"),
            "F:6:8: error: pair 'Hang-cap': focus: [0, 0, 1.2] is a list, not a map (allowed: a map of center, "
            "radius, share)");
  EXPECT_EQ(pairError("Hang-cap",
                      "pair: Hang-cap\ncategory: Hang\nquery: cap\nscene: hanging-rack\npose: {}\n"
                      "focus: {center: [0, 0, 1.2], share: 0.5, probe: {top: [0, 0, 1.1], share: 0.5, lenght: 1}}\n"),
            "F:6:80: error: pair 'Hang-cap': focus.probe.lenght: unknown key 'lenght' (allowed: top, length, radius, "
            "share); did you mean 'length'?\n"
            "F:6:75: error: pair 'Hang-cap': focus.probe.share: 0.500000 and focus.share 0.500000 leave too few "
            "keypoints to the rest (allowed: together <= 0.9)");
  EXPECT_EQ(pairError("Sit-human-sitting",
                      "pair: Sit-human-sitting\ncategory: Sit\nquery: human-sitting\nscene: stool\npose: {}\n"
                      "floor: yes please\n"),
            "F:6:8: error: pair 'Sit-human-sitting': floor: 'yes please' is not a boolean (allowed: true or false)");
  const PairSpec ok = [] {
    test::TempDir dir;
    test::writeText(dir / "Fill-cup.yaml",
                    "pair: Fill-cup\ncategory: Fill\nquery: cup\nscene: sink-with-tap\n"
                    "pose: {rotate: [0, 0, 90], anchor: [0, 0, 0], target: [0, 0.03, 0.66], gap: 0.002}\n");
    return loadPairSpec(dir / "Fill-cup.yaml");
  }();
  EXPECT_TRUE(ok.pose.heightGiven);
  EXPECT_FALSE(ok.floor);
  EXPECT_EQ(ok.pose.rotateDegrees, Vec3d(0, 0, 90));
  EXPECT_EQ(ok.pose.gap, 0.002);
  EXPECT_EQ(ok.tolerance, 0.005);
}

// Where the query touches says whether the pose shows its category's relation.
TEST(PairPoses, TheRelationCheckNamesWhatIsWrong) {
  EXPECT_EQ(relationProblem("Place", 0.0, 0.02), "");
  EXPECT_EQ(relationProblem("Place", 0.4, 0.6),
            "does not rest on its base: it touches the scene object from 40 % to 60 % of its height (a Place pose "
            "needs a contact in its lowest 10 %)");
  EXPECT_EQ(relationProblem("Sit", 0.32, 0.33), "");
  // The human with the feet on the stool top (the pose this check was made for).
  EXPECT_EQ(relationProblem("Sit", 0.0, 0.0),
            "is not seated: it touches the scene object from 0 % to 0 % of its height (a Sit pose needs a contact "
            "above its lowest 25 %)");
  EXPECT_EQ(relationProblem("Sit", 0.02, 0.33),
            "stands on the seat: it touches the scene object from 2 % to 33 % of its height (a Sit pose has no contact "
            "in its lowest 10 %: the feet are off the seat)");
  EXPECT_EQ(relationProblem("Ride", 0.01, 0.09),
            "is not seated: it touches the scene object from 1 % to 9 % of its height (a Ride pose needs a contact "
            "above its lowest 25 %)");
  EXPECT_EQ(relationProblem("Hang", 0.9, 0.99), "");
  EXPECT_EQ(relationProblem("Hang", 0.0, 0.07),
            "does not hang: it touches the scene object from 0 % to 7 % of its height (a Hang pose touches only in its "
            "upper half)");
  // A pair's own contact heights replace the category's rule, both ways.
  EXPECT_EQ(relationProblem("Hang", 0.0, 0.07, std::make_pair(0.0, 0.1)), "");
  EXPECT_EQ(relationProblem("Hang", 0.9, 0.99, std::make_pair(0.0, 0.1)),
            "touches outside its contact heights: it touches the scene object from 90 % to 99 % of its height (the "
            "pair's contact_heights allow 0 % to 10 %)");
  EXPECT_EQ(pairError("Hang-cap",
                      "pair: Hang-cap\ncategory: Hang\nquery: cap\nscene: hanging-rack\npose: {anchor: [0, 0]}\n"
                      "contact_heights: [0.5, 0.2]\n"),
            "F:6:18: error: pair 'Hang-cap': contact_heights: [0.500000, 0.200000] is not [lowest, highest] (allowed: "
            "lowest <= highest)");
}

// Objects and poses are byte-identical at any thread count.
TEST(PairPoses, SameBytesAtAnyThreadCount) {
  test::TempDir dir;
  StageRegistry registry;
  registerBuiltinStages(registry);
  auto run = [&](const std::string& out, int threads) {
    const std::string config =
        "version: 1\nrun: {output: '" + (dir / out).string() +
        "'}\nstages:\n  - tag: objects\n    type: assets.objects\n    options: {library: '" +
        AFF_SOURCE_DIR
        "/configs/objects', objects: [mug, coat-hanger, wood-table, hanging-rack], source: procedural}\n"
        "  - tag: pairs\n    type: assets.pairs\n    options: {folder: '" AFF_SOURCE_DIR
        "/configs/affordances', pairs: [Place-mug, Hang-coat-hanger]}\n"
        "  - tag: train\n    type: train.interaction\n    inputs: [objects, pairs]\n"
        "    options: {query_samples: 3000, scene_samples: 6000, keypoints: 64}\n"
        "  - tag: agglomerate\n    type: agglomerate.descriptors\n"
        "    options: {cell_sizes: [0.005, 0.01]}\n";
    Plan plan = makePlan(parseConfig(config, "t.yaml"), registry);
    RunOptions options;
    options.threads = threads;
    return runPlan(plan, options);
  };
  ASSERT_EQ(run("one", 1), kExitOk);
  ASSERT_EQ(run("eight", 8), kExitOk);  // more threads than cores still splits the work differently
  EXPECT_EQ(readFile(dir / "one/manifest.json"), readFile(dir / "eight/manifest.json"));  // every file's hash
  EXPECT_EQ(readFile(dir / "one/pairs/Hang-coat-hanger.json"), readFile(dir / "eight/pairs/Hang-coat-hanger.json"));
  EXPECT_EQ(readFile(dir / "one/objects/ATTRIBUTION.md"), readFile(dir / "eight/objects/ATTRIBUTION.md"));
  EXPECT_EQ(readFile(dir / "one/train/Place-mug.desc"), readFile(dir / "eight/train/Place-mug.desc"));
  EXPECT_EQ(readFile(dir / "one/agglomerate/agglomerated_0.0050.bin"),
            readFile(dir / "eight/agglomerate/agglomerated_0.0050.bin"));
  // The trained descriptor: 8 orientations of 64 keypoints, readable, with its metadata.
  const Descriptor d = readDescriptor(dir / "one/train/Hang-coat-hanger.desc");
  EXPECT_EQ(d.pair, "Hang-coat-hanger");
  EXPECT_EQ(d.category, "Hang");
  EXPECT_EQ(d.orientations, 8);
  EXPECT_EQ(d.perOrientation, 64u);
  const auto meta = nlohmann::json::parse(readFile(dir / "one/train/Hang-coat-hanger.json"));
  EXPECT_EQ(meta["scene"], "hanging-rack");
  EXPECT_GT(meta["ibs_points"].get<int>(), 1000);
  EXPECT_NEAR(meta["rad"].get<double>(), meta["query_bbox_diagonal"].get<double>(), 1e-9);
  // The reference point is on the rack's bar (z = 1.235 +- its 15 mm radius), under the hook.
  EXPECT_NEAR(d.reference.z(), 1.235f + 0.015f, 0.004f);
  EXPECT_TRUE(std::filesystem::exists(dir / "one/train/Hang-coat-hanger_keypoints.ply"));
  EXPECT_TRUE(std::filesystem::exists(dir / "one/train/Hang-coat-hanger_it.ply"));
}

// Poses that float above or sink into the table are rejected with the measured numbers.
TEST(PairPoses, FloatingAndSinkingPosesAreRejected) {
  test::TempDir dir;
  StageRegistry registry;
  registerBuiltinStages(registry);
  // A fork (4 mm thick) held 6 mm above the table top (z = 0.74), and one pushed 5 mm into it.
  for (const auto& [name, z] : {std::pair<std::string, double>{"Place-fork", 0.746}, {"Place-knife", 0.735}}) {
    const std::string query = name.substr(6);
    test::writeText(dir / ("pairs/" + name + ".yaml"),
                    "pair: " + name + "\ncategory: Place\nquery: " + query +
                        "\nscene: wood-table\npose: {anchor: [0, 0, 0], target: [0, 0, " + std::to_string(z) +
                        "], drop: false}\n");
  }
  const std::string config = "version: 1\nrun: {output: '" + (dir / "out").string() +
                             "'}\nstages:\n  - tag: objects\n    type: assets.objects\n    options: {library: '" +
                             AFF_SOURCE_DIR
                             "/configs/objects', objects: [fork, knife, wood-table], source: procedural}\n"
                             "  - tag: pairs\n    type: assets.pairs\n    options: {folder: '" +
                             (dir / "pairs").string() + "'}\n";
  Plan plan = makePlan(parseConfig(config, "t.yaml"), registry);
  log::Capture capture;
  EXPECT_EQ(runPlan(plan, RunOptions{}), kExitItemsFailed);
  const std::string log = capture.text();
  EXPECT_NE(log.find("Place-fork.yaml: the objects do not touch at the training pose (clearance 6.00 mm"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("Place-knife.yaml: the objects interpenetrate at the training pose (clearance -"),
            std::string::npos)
      << log;
}

// The default source (auto): the real models scripts/setup.sh extracts, where installed, and the
// procedural ones elsewhere; every pair must still pose.
TEST(PairPoses, EveryShippedPairPosesWithTheRealModels) {
  test::TempDir dir;
  StageRegistry registry;
  registerBuiltinStages(registry);
  const std::string config = "version: 1\nrun: {output: '" + (dir / "out").string() +
                             "'}\nstages:\n  - tag: objects\n    type: assets.objects\n    options: {library: '" +
                             AFF_SOURCE_DIR "/configs/objects', source: auto, models: '" AFF_SOURCE_DIR
                                            "/.cache/models'}\n  - tag: pairs\n    type: assets.pairs\n"
                                            "    options: {folder: '" AFF_SOURCE_DIR "/configs/affordances'}\n";
  Plan plan = makePlan(parseConfig(config, "t.yaml"), registry);
  ASSERT_EQ(runPlan(plan, RunOptions{}), kExitOk);
  int real = 0;
  for (const auto& f : listPairFiles(AFF_SOURCE_DIR "/configs/affordances")) {
    const auto j = nlohmann::json::parse(readFile(dir / ("out/pairs/" + f.stem().string() + ".json")));
    EXPECT_LE(j["penetration"].get<double>(), 0.002) << f;
    EXPECT_LE(j["clearance"].get<double>(), j["tolerance"].get<double>()) << f;
    const auto q = nlohmann::json::parse(readFile(dir / ("out/objects/" + j["query"].get<std::string>() + ".json")));
    real += q["source"] == "real";
    if (j["category"] == "Sit" || j["category"] == "Ride") {  // seated: on the buttocks, not the feet
      EXPECT_GT(j["contact_heights"][0].get<double>(), 0.25) << f;
    }
  }
  if (real == 0) GTEST_SKIP() << "no real model installed (scripts/setup.sh extracts them)";
}

// The shipped library: all 85 pairs get a training pose that touches without interpenetrating.
TEST(PairPoses, EveryShippedPairTouchesItsSceneObject) {
  test::TempDir dir;
  StageRegistry registry;
  registerBuiltinStages(registry);
  const std::string config = "version: 1\nrun: {output: '" + (dir / "out").string() +
                             "'}\nstages:\n  - tag: objects\n    type: assets.objects\n    options: {library: '" +
                             AFF_SOURCE_DIR
                             "/configs/objects', source: procedural}\n  - tag: pairs\n    type: assets.pairs\n"
                             "    options: {folder: '" AFF_SOURCE_DIR "/configs/affordances'}\n";
  Plan plan = makePlan(parseConfig(config, "t.yaml"), registry);
  ASSERT_EQ(runPlan(plan, RunOptions{}), kExitOk);
  const auto files = listPairFiles(AFF_SOURCE_DIR "/configs/affordances");
  ASSERT_EQ(files.size(), 85u);
  for (const auto& f : files) {
    const auto j = nlohmann::json::parse(readFile(dir / ("out/pairs/" + f.stem().string() + ".json")));
    EXPECT_LE(j["penetration"].get<double>(), 0.002) << f;
    EXPECT_LE(j["clearance"].get<double>(), j["tolerance"].get<double>()) << f;
    Mat4d pose;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) pose(r, c) = j["pose"][r * 4 + c];
    if (j["category"] == "Sit" || j["category"] == "Ride") {  // seated: on the buttocks, not the feet
      EXPECT_GT(j["contact_heights"][0].get<double>(), 0.25) << f;
    }
    const Eigen::Matrix3d rotation = pose.topLeftCorner<3, 3>();
    EXPECT_NEAR((rotation * rotation.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-9) << f;
    if (j["category"] == "Place") {
      // Resting on the table top (z = 0.74): the query's lowest point sits just above it.
      const Mesh query = readPly(dir / ("out/objects/" + j["query"].get<std::string>() + ".ply"));
      double lowest = 1e9;
      for (const auto& p : query.positions) lowest = std::min(lowest, (pose * p.cast<double>().homogeneous()).z());
      EXPECT_NEAR(lowest, 0.741, 0.002) << f;
    }
  }
}

}  // namespace
}  // namespace aff
