// A scene's ground truth: every field round-trips through its JSON, the text is stable, and a missing
// key or a value of the wrong kind names the file and the key path.
#include "pipeline/io/groundtruth_json.h"

#include <gtest/gtest.h>

#include "pipeline/core/error.h"
#include "pipeline/io/atomic_file.h"
#include "tests/test_util.h"

namespace aff {
namespace {

SceneGroundTruth sample() {
  SceneGroundTruth t;
  t.scene = "scene9001_00";
  t.sceneType = "kitchen";
  t.width = 4.25;
  t.depth = 3.5;
  t.height = 2.75;
  t.objects = {{"table", Vec3d(1, 1, 0.71), Vec3d(2.2, 1.8, 0.75)},
               {"table-leg", Vec3d(1, 1, 0), Vec3d(1.05, 1.05, 0.71)}};
  SceneGroundTruth::PlacedObject sink;
  sink.object = "sink-with-tap";
  sink.on = "floor";
  sink.affordance = "Fill";
  sink.pose(0, 3) = 3.0;
  sink.pose(1, 3) = 0.5;
  sink.pose(0, 1) = -1e-7;
  sink.min = Vec3d(2.7, 0.2, 0);
  sink.max = Vec3d(3.3, 0.8, 1.1);
  SceneGroundTruth::PlacedObject mug = sink;
  mug.object = "mug";
  mug.on = "table";
  mug.affordance = "";
  t.libraryObjects = {sink, mug};
  t.surfaces = {{"table", "Place", 0.75, Eigen::Vector2d(1, 1), Eigen::Vector2d(2.2, 1.8)}};
  return t;
}

// Unseen furniture: a rack's bar and a sink's basin, each naming its catalogue model.
SceneGroundTruth unseenSample() {
  SceneGroundTruth t = sample();
  t.furniture = "unseen";
  t.surfaceNoise = 0.002;
  t.libraryObjects[0].model = "Blend Swap CC-0#washbasin";
  SceneGroundTruth::Surface bar{"rack-towel-bar", "Hang", 1.23, Eigen::Vector2d(0.5, 0.1), Eigen::Vector2d(1.1, 0.14)};
  bar.shape = "bar";
  bar.model = "Blend Swap CC-0#towel3";
  bar.from = Vec3d(0.52, 0.12, 1.23);
  bar.to = Vec3d(1.08, 0.12, 1.23);
  SceneGroundTruth::Surface basin{"sink-washbasin", "Fill", 0.65, Eigen::Vector2d(2.8, 0.3), Eigen::Vector2d(3.2, 0.6)};
  basin.shape = "basin";
  basin.model = "Blend Swap CC-0#washbasin";
  basin.outlet = Vec3d(3.0, 0.55, 0.86);
  t.surfaces.push_back(bar);
  t.surfaces.push_back(basin);
  return t;
}

std::string errorOf(const std::string& text) {
  try {
    parseGroundTruth(text, "gt.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(GroundTruthJson, EveryFieldRoundTrips) {
  test::TempDir dir;
  const SceneGroundTruth t = sample();
  EXPECT_EQ(groundTruthFileName(t.scene), "scene9001_00_groundtruth.json");
  writeGroundTruth(dir / "gt.json", t);
  const SceneGroundTruth back = readGroundTruth(dir / "gt.json");
  EXPECT_EQ(back.scene, t.scene);
  EXPECT_EQ(back.sceneType, t.sceneType);
  EXPECT_EQ(back.frame, t.frame);
  EXPECT_EQ(back.width, t.width);
  EXPECT_EQ(back.depth, t.depth);
  EXPECT_EQ(back.height, t.height);
  ASSERT_EQ(back.objects.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.objects[i].name, t.objects[i].name);
    EXPECT_EQ(back.objects[i].min, t.objects[i].min);
    EXPECT_EQ(back.objects[i].max, t.objects[i].max);
  }
  ASSERT_EQ(back.libraryObjects.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.libraryObjects[i].object, t.libraryObjects[i].object);
    EXPECT_EQ(back.libraryObjects[i].on, t.libraryObjects[i].on);
    EXPECT_EQ(back.libraryObjects[i].affordance, t.libraryObjects[i].affordance);
    EXPECT_EQ(back.libraryObjects[i].pose, t.libraryObjects[i].pose);  // doubles print exactly
    EXPECT_EQ(back.libraryObjects[i].min, t.libraryObjects[i].min);
    EXPECT_EQ(back.libraryObjects[i].max, t.libraryObjects[i].max);
  }
  ASSERT_EQ(back.surfaces.size(), 1u);
  EXPECT_EQ(back.surfaces[0].object, "table");
  EXPECT_EQ(back.surfaces[0].affordance, "Place");
  EXPECT_EQ(back.surfaces[0].height, 0.75);
  EXPECT_EQ(back.surfaces[0].min, Eigen::Vector2d(1, 1));
  EXPECT_EQ(back.surfaces[0].max, Eigen::Vector2d(2.2, 1.8));
  EXPECT_EQ(formatGroundTruth(back), readFile(dir / "gt.json"));
}

TEST(GroundTruthJson, UnseenFurnitureFieldsRoundTrip) {
  const SceneGroundTruth t = unseenSample();
  const SceneGroundTruth back = parseGroundTruth(formatGroundTruth(t), "gt.json");
  EXPECT_EQ(back.furniture, "unseen");
  EXPECT_EQ(back.surfaceNoise, 0.002);
  EXPECT_EQ(back.libraryObjects[0].model, "Blend Swap CC-0#washbasin");
  EXPECT_EQ(back.libraryObjects[1].model, "");
  ASSERT_EQ(back.surfaces.size(), 3u);
  EXPECT_EQ(back.surfaces[0].shape, "surface");
  EXPECT_EQ(back.surfaces[1].shape, "bar");
  EXPECT_EQ(back.surfaces[1].model, "Blend Swap CC-0#towel3");
  EXPECT_EQ(back.surfaces[1].from, Vec3d(0.52, 0.12, 1.23));
  EXPECT_EQ(back.surfaces[1].to, Vec3d(1.08, 0.12, 1.23));
  EXPECT_EQ(back.surfaces[2].shape, "basin");
  EXPECT_EQ(back.surfaces[2].outlet, Vec3d(3.0, 0.55, 0.86));
  EXPECT_EQ(formatGroundTruth(back), formatGroundTruth(t));
}

TEST(GroundTruthJson, FilesBeforeTheUnseenFurnitureReadAsBoxesWithoutNoise) {
  std::string old = formatGroundTruth(sample());
  for (const std::string key : {"  \"furniture\": \"boxes\",\n", "  \"surface_noise\": 0.0,\n"}) {
    const auto at = old.find(key);
    ASSERT_NE(at, std::string::npos) << key;
    old.erase(at, key.size());
  }
  const SceneGroundTruth back = parseGroundTruth(old, "gt.json");
  EXPECT_EQ(back.furniture, "boxes");
  EXPECT_EQ(back.surfaceNoise, 0.0);
}

TEST(GroundTruthJson, BadFilesNameTheKey) {
  const std::string good = formatGroundTruth(sample());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  EXPECT_EQ(errorOf("{").substr(0, 56), "gt.json: not valid JSON ([json.exception.parse_error.101");
  EXPECT_EQ(errorOf("[]"), "gt.json: the top level: expected an object, got a list");
  EXPECT_EQ(errorOf(with("\"scene_type\"", "\"kind\"")), "gt.json: scene_type: missing");
  EXPECT_EQ(errorOf(with("\"height\": 0.75", "\"height\": \"high\"")),
            "gt.json: surfaces[0].height: expected a number, got a string");
  EXPECT_EQ(errorOf(with("\"width\": 4.25", "\"width\": null")), "gt.json: room.width: expected a number, got null");
  std::string pose = good;
  pose.replace(pose.find("\"pose\": ["), 9, "\"pose\": [7, ");
  EXPECT_EQ(errorOf(pose), "gt.json: library_objects[0].pose: expected 16 numbers (a 4x4 matrix, row-major), got 17");
  EXPECT_EQ(errorOf(with("\"objects\": [", "\"objects\": {\"a\": 1}, \"x\": [")),
            "gt.json: objects: expected a list, got an object");
  EXPECT_EQ(errorOf(with("\"furniture\": \"boxes\"", "\"furniture\": \"chairs\"")),
            "gt.json: furniture: expected boxes or unseen, got 'chairs'");
  EXPECT_EQ(errorOf(with("\"shape\": \"surface\"", "\"shape\": \"hook\"")),
            "gt.json: surfaces[0].shape: expected surface, bar or basin, got 'hook'");
  const std::string unseen = formatGroundTruth(unseenSample());
  std::string noAxis = unseen;
  noAxis.replace(noAxis.find("\"from\""), 6, "\"frum\"");
  EXPECT_EQ(errorOf(noAxis), "gt.json: surfaces[1].from: missing");
  // Values that would change the evaluation silently: an affordance it does not know (counted
  // under a category no prediction has), a surface 5 m under the floor (never reached).
  EXPECT_EQ(errorOf(with("\"affordance\": \"Place\"", "\"affordance\": \"place\"")),
            "gt.json: surfaces[0].affordance: 'place' is not an affordance category (allowed: Fill, Hang, Place, "
            "Ride, Sit)");
  EXPECT_EQ(errorOf(with("\"affordance\": \"Fill\"", "\"affordance\": \"hang\"")),
            "gt.json: library_objects[0].affordance: 'hang' is not an affordance category (allowed: Fill, Hang, "
            "Place, Ride, Sit)");
  EXPECT_EQ(errorOf(with("\"height\": 0.75", "\"height\": -5")),
            "gt.json: surfaces[0].height: -5 m lies outside the room (its floor at 0 m, its ceiling at 2.75 m)");
}

}  // namespace
}  // namespace aff
