// Unseen furniture: furniture YAMLs build from their real models with the regions found on the mesh
// or marked by hand, synthesize.scenes furnishes rooms with them (each model's places in the ground
// truth, on the mesh, wall pieces at their height against a wall), the surface noise is what was
// asked, bad furniture sections name the key, and the shipped library is what the benchmark needs:
// at least three models of every kind, none reserved for independent checks, none a model the pairs
// were trained on or query.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "pipeline/engine/config.h"
#include "pipeline/engine/runner.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/furniture_json.h"
#include "pipeline/io/groundtruth_json.h"
#include "pipeline/io/ply.h"
#include "pipeline/io/scannet.h"
#include "pipeline/io/vdb_store.h"
#include "stages/assets/object_library.h"
#include "stages/builtin.h"
#include "tests/test_util.h"

namespace aff {
namespace {
namespace fs = std::filesystem;

// Boxes written as one OBJ, +Z up, in metres.
void writeBoxesObj(const fs::path& path, const std::vector<std::pair<Vec3d, Vec3d>>& boxes) {
  std::ofstream out(path);
  int base = 1;
  for (const auto& [lo, hi] : boxes) {
    for (int i = 0; i < 8; ++i)
      out << "v " << (i & 1 ? hi.x() : lo.x()) << ' ' << (i & 2 ? hi.y() : lo.y()) << ' ' << (i & 4 ? hi.z() : lo.z())
          << '\n';
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads)
      out << "f " << base + q[0] << ' ' << base + q[1] << ' ' << base + q[2] << ' ' << base + q[3] << '\n';
    base += 8;
  }
}

class UnseenFurniture : public ::testing::Test {
 protected:
  UnseenFurniture() {
    registerBuiltinStages(registry_);
    initializeVdb();
    fs::create_directories(dir_ / "furniture");
    // A chair (seat top 0.45 m, a back over its last 5 cm), a table (top 0.75 m), a towel bar on a
    // wall plate and a sink (basin floor 0.65 m, outlet over it).
    writeBoxesObj(dir_ / "chair.obj", {{Vec3d(0, 0, 0), Vec3d(0.04, 0.04, 0.42)},
                                       {Vec3d(0.36, 0, 0), Vec3d(0.4, 0.04, 0.42)},
                                       {Vec3d(0, 0.36, 0), Vec3d(0.04, 0.4, 0.42)},
                                       {Vec3d(0.36, 0.36, 0), Vec3d(0.4, 0.4, 0.42)},
                                       {Vec3d(0, 0, 0.42), Vec3d(0.4, 0.4, 0.45)},
                                       {Vec3d(0, 0.35, 0.5), Vec3d(0.4, 0.4, 0.9)}});
    writeBoxesObj(dir_ / "table.obj", {{Vec3d(0, 0, 0), Vec3d(0.05, 0.05, 0.71)},
                                       {Vec3d(0.95, 0, 0), Vec3d(1.0, 0.05, 0.71)},
                                       {Vec3d(0, 0.65, 0), Vec3d(0.05, 0.7, 0.71)},
                                       {Vec3d(0.95, 0.65, 0), Vec3d(1.0, 0.7, 0.71)},
                                       {Vec3d(0, 0, 0.71), Vec3d(1.0, 0.7, 0.75)}});
    writeBoxesObj(dir_ / "bar.obj", {{Vec3d(0, 0.04, 0), Vec3d(0.6, 0.06, 0.06)},  // the plate on the wall
                                     {Vec3d(0, 0, 0.02), Vec3d(0.6, 0.02, 0.04)},  // the bar
                                     {Vec3d(0, 0.02, 0.02), Vec3d(0.02, 0.04, 0.04)},
                                     {Vec3d(0.58, 0.02, 0.02), Vec3d(0.6, 0.04, 0.04)}});
    writeBoxesObj(dir_ / "sink.obj", {{Vec3d(0, 0, 0), Vec3d(0.6, 0.5, 0.65)},
                                      {Vec3d(0, 0, 0.65), Vec3d(0.6, 0.05, 0.8)},
                                      {Vec3d(0, 0.45, 0.65), Vec3d(0.6, 0.5, 0.8)},
                                      {Vec3d(0.28, 0.3, 0.8), Vec3d(0.32, 0.5, 0.9)}});
    furniture("chair", "chair", {0.4, 0.4, 0.9}, "");
    furniture("table", "table", {1.0, 0.7, 0.75}, "");
    furniture(
        "rack", "bar", {0.6, 0.06, 0.06},
        "  mount: wall\n  mount_height: 1.2\n  bars:\n    - {from: [-0.3, -0.02, 0.03], to: [0.3, -0.02, 0.03]}\n");
    furniture(
        "sink", "sink", {0.6, 0.5, 0.9},
        "  against_wall: true\n  basin: {min: [-0.3, -0.2, 0.65], max: [0.3, 0.2, 0.8], outlet: [0, 0.05, 0.8]}\n");
  }
  void furniture(const std::string& kind, const std::string& obj, const std::vector<double>& size,
                 const std::string& extra) {
    char sizeText[96];
    std::snprintf(sizeText, sizeof sizeText, "[%g, %g, %g]", size[0], size[1], size[2]);
    writeFileAtomic(dir_ / "furniture" / ("test-" + kind + ".yaml"),
                    "name: test-" + kind + "\nroles: [furniture]\ndimensions: " + sizeText +
                        "\nlicence: CC0-1.0\nreal:\n  path: " + (dir_ / (obj + ".obj")).string() +
                        "\n  up: z\n  size: " + sizeText + "\n  licence: CC0-1.0\nfurniture:\n  kind: " + kind +
                        "\n  model: \"test#" + obj + "\"\n" + extra);
  }
  std::string config(const std::string& scenes) const {
    return "version: 1\nrun: {output: '" + (dir_ / "out").string() +
           "', seed: 3}\nstages:\n  - tag: furniture\n    type: assets.objects\n    options: {library: '" +
           (dir_ / "furniture").string() +
           "'}\n  - tag: scenes\n    type: synthesize.scenes\n    inputs: [furniture]\n    options: {" + scenes + "}\n";
  }
  int run(const std::string& scenes) {
    Plan plan = makePlan(parseConfig(config(scenes), "t.yaml"), registry_);
    return runPlan(plan, RunOptions{});
  }
  test::TempDir dir_;
  StageRegistry registry_;
};

TEST_F(UnseenFurniture, RegionsComeFromTheMeshAndFromTheYaml) {
  ASSERT_EQ(run("count: 1, furniture: unseen, scan: false, resolution: 0.1"), kExitOk);
  const FurnitureModel chair = readFurniture(dir_ / "out/furniture/test-chair_furniture.json");
  EXPECT_EQ(chair.kind, "chair");
  EXPECT_EQ(chair.model, "test#chair");
  ASSERT_EQ(chair.regions.size(), 1u);
  EXPECT_EQ(chair.regions[0].category, "Sit");
  EXPECT_NEAR(chair.regions[0].min.z(), 0.45, 1e-4);
  EXPECT_NEAR(chair.regions[0].min.y(), -0.2, 1e-6);  // the object frame: centred
  EXPECT_LT(chair.regions[0].max.y(), 0.15);          // the back's overhang is no seat
  const FurnitureModel table = readFurniture(dir_ / "out/furniture/test-table_furniture.json");
  ASSERT_EQ(table.regions.size(), 1u);
  EXPECT_EQ(table.regions[0].category, "Place");
  EXPECT_NEAR(table.regions[0].min.z(), 0.75, 1e-4);
  const FurnitureModel rack = readFurniture(dir_ / "out/furniture/test-rack_furniture.json");
  EXPECT_EQ(rack.mount, "wall");
  EXPECT_EQ(rack.mountHeight, 1.2);
  ASSERT_EQ(rack.regions.size(), 1u);
  EXPECT_EQ(rack.regions[0].shape, "bar");
  EXPECT_EQ(rack.regions[0].from, Vec3d(-0.3, -0.02, 0.03));
  const FurnitureModel sink = readFurniture(dir_ / "out/furniture/test-sink_furniture.json");
  EXPECT_TRUE(sink.againstWall);
  ASSERT_EQ(sink.regions.size(), 1u);
  EXPECT_EQ(sink.regions[0].shape, "basin");
  EXPECT_EQ(sink.regions[0].outlet, Vec3d(0, 0.05, 0.8));
}

TEST_F(UnseenFurniture, RoomsHoldTheModelsAndTheirPlacesAreInTheGroundTruth) {
  ASSERT_EQ(run("count: 2, room_kinds: [kitchen, living_room], kind_order: cycle, furniture: unseen, scan: false, "
                "noise: 0, resolution: 0.02, room_size: [4, 5]"),
            kExitOk);
  std::set<std::string> shapes;
  for (const std::string scene : {"scene9000_00", "scene9001_00"}) {
    const fs::path folder = dir_ / "out/scenes" / scene;
    const SceneGroundTruth truth = readGroundTruth(folder / groundTruthFileName(scene));
    EXPECT_EQ(truth.furniture, "unseen");
    EXPECT_EQ(truth.sceneType, scene == "scene9000_00" ? "kitchen" : "living_room");  // in turn
    EXPECT_TRUE(truth.objects.empty()) << "no box furniture";
    std::map<std::string, const SceneGroundTruth::PlacedObject*> placed;
    for (const auto& o : truth.libraryObjects) {
      EXPECT_EQ(o.model, "test#" + std::string(o.object == "test-rack" ? "bar" : o.object.substr(5))) << o.object;
      placed[o.object] = &o;
    }
    // A kitchen: a sink, a table and a chair (no counter or stool in the library); a living room:
    // the table and the rack (no sofa, shelf or armchair).
    if (scene == "scene9000_00") {
      EXPECT_EQ(placed.size(), 3u);
      EXPECT_TRUE(placed.count("test-sink") && placed.count("test-table") && placed.count("test-chair"));
    } else {
      EXPECT_EQ(placed.size(), 2u);
      ASSERT_TRUE(placed.count("test-rack"));
      const auto& rack = *placed.at("test-rack");
      EXPECT_EQ(rack.on, "wall");
      EXPECT_NEAR(rack.min.z(), 1.2, 1e-4);
      // Its back against a wall, 1 cm off it.
      const bool atWall = std::abs(rack.min.x() - 0.01) < 1e-4 || std::abs(rack.min.y() - 0.01) < 1e-4 ||
                          std::abs(rack.max.x() - (truth.width - 0.01)) < 1e-4 ||
                          std::abs(rack.max.y() - (truth.depth - 0.01)) < 1e-4;
      EXPECT_TRUE(atWall) << rack.min.transpose() << " .. " << rack.max.transpose();
    }
    // Every place has mesh vertices on it or at its edge (the models are boxes: vertices at their
    // corners only; the cells of a surface end within a cell of its edge).
    Mesh mesh = readPly(folder / (scene + "_vh_clean_2.ply"));
    SceneMeta meta = readSceneMeta(folder / (scene + ".txt"));
    transform(mesh, *meta.axisAlignment);
    for (const auto& s : truth.surfaces) {
      shapes.insert(s.shape);
      EXPECT_EQ(s.model.substr(0, 5), "test#");
      std::size_t on = 0;
      for (const auto& p : mesh.positions)
        on += p.x() >= s.min.x() - 0.021 && p.x() <= s.max.x() + 0.021 && p.y() >= s.min.y() - 0.021 &&
              p.y() <= s.max.y() + 0.021 && std::abs(p.z() - s.height) < (s.shape == "bar" ? 0.015 : 0.002);
      EXPECT_GT(on, 0u) << s.object << " " << s.shape << " at " << s.height << " over " << s.min.transpose() << " .. "
                        << s.max.transpose();
      if (s.shape == "basin") {
        EXPECT_NEAR(s.height, 0.65, 1e-4);
        EXPECT_GT(s.outlet.z(), s.height);
        EXPECT_GE(s.outlet.x(), s.min.x());
        EXPECT_LE(s.outlet.x(), s.max.x());
      }
      if (s.shape == "bar") {
        EXPECT_NEAR(s.height, 1.23, 1e-4);
      }
    }
  }
  EXPECT_EQ(shapes, (std::set<std::string>{"surface", "bar", "basin"}));
}

TEST_F(UnseenFurniture, SameSeedSameBytesAtAnyThreadCount) {
  const std::string options =
      "count: 3, room_kinds: [kitchen, living_room, bedroom], kind_order: cycle, furniture: unseen, frames: 24, "
      "frame_width: 64, surface_noise: 0.002";
  std::map<std::string, std::string> bytes[2];
  for (int t = 0; t < 2; ++t) {
    Plan plan = makePlan(parseConfig(config(options), "t.yaml"), registry_);
    RunOptions run;
    run.threads = t + 1;
    run.forceAll = true;
    ASSERT_EQ(runPlan(plan, run), kExitOk);
    for (const auto& e : fs::recursive_directory_iterator(dir_ / "out/scenes"))
      if (e.is_regular_file()) bytes[t][fs::relative(e.path(), dir_ / "out").string()] = readFile(e.path());
  }
  EXPECT_EQ(bytes[0].size(), 9u);  // mesh, metadata and ground truth of 3 scenes
  EXPECT_TRUE(bytes[0] == bytes[1]);
}

TEST_F(UnseenFurniture, SurfaceNoiseIsWhatWasAskedAndRecorded) {
  ASSERT_EQ(run("count: 1, furniture: unseen, scan: false, noise: 0, resolution: 0.05, surface_noise: 0.004"), kExitOk);
  const fs::path folder = dir_ / "out/scenes/scene9000_00";
  EXPECT_EQ(readGroundTruth(folder / groundTruthFileName("scene9000_00")).surfaceNoise, 0.004);
  Mesh mesh = readPly(folder / "scene9000_00_vh_clean_2.ply");
  transform(mesh, *readSceneMeta(folder / "scene9000_00.txt").axisAlignment);
  // The floor's vertices away from its edges: their heights are the noise along its normal.
  double sum = 0, squares = 0;
  std::size_t n = 0;
  const SceneGroundTruth truth = readGroundTruth(folder / groundTruthFileName("scene9000_00"));
  for (const auto& p : mesh.positions)
    if (std::abs(p.z()) < 0.03 && p.x() > 0.2 && p.y() > 0.2 && p.x() < truth.width - 0.2 && p.y() < truth.depth - 0.2)
      sum += p.z(), squares += double(p.z()) * p.z(), ++n;
  ASSERT_GT(n, 1000u);
  const double mean = sum / double(n), sd = std::sqrt(squares / double(n) - mean * mean);
  EXPECT_NEAR(mean, 0, 0.0005);
  EXPECT_NEAR(sd, 0.004, 0.0004);
}

TEST_F(UnseenFurniture, WithoutFurnitureModelsTheStageSaysSo) {
  const std::string text = "version: 1\nrun: {output: '" + (dir_ / "bare").string() +
                           "', seed: 3}\nstages:\n  - tag: scenes\n    type: synthesize.scenes\n"
                           "    options: {count: 1, furniture: unseen, scan: false}\n";
  Plan plan = makePlan(parseConfig(text, "t.yaml"), registry_);
  EXPECT_NE(runPlan(plan, RunOptions{}), kExitOk);
  const std::string log = readFile(dir_ / "bare/run.log");
  EXPECT_NE(log.find("furniture: unseen needs an assets.objects input of the furniture library (library: "
                     "configs/furniture); the inputs hold no furniture model"),
            std::string::npos)
      << log;
}

TEST_F(UnseenFurniture, BadFurnitureSectionsNameTheKey) {
  auto errorOf = [&](const std::string& body) {
    writeFileAtomic(dir_ / "bad.yaml", body);
    try {
      loadObjectSpec(dir_ / "bad.yaml");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string f = (dir_ / "bad.yaml").string();
  const std::string head = "name: bad\nroles: [furniture]\ndimensions: [1, 1, 1]\nlicence: CC0-1.0\n";
  const std::string real = "real: {path: /x.obj, licence: CC0-1.0}\n";
  EXPECT_EQ(errorOf(head + real + "furniture: {kind: rack, model: m}\n"),
            f + ":6:12: error: object 'bad': furniture: a rack needs bars");
  EXPECT_EQ(
      errorOf(head + real + "furniture: {kind: wardrobe, model: m}\n"),
      f + ":6:19: error: object 'bad': furniture.kind: 'wardrobe' is not allowed (allowed: one of: chair, armchair, "
          "stool, bench, sofa, bed, table, desk, counter, shelf, rack, sink, vehicle)");
  EXPECT_EQ(errorOf(head + "furniture: {kind: chair, model: m}\n"),
            f + ":1:1: error: object 'bad': furniture needs a real model (real:)");
  EXPECT_EQ(errorOf(head + real +
                    "furniture: {kind: sink, model: m, basin: {min: [0, 0, 1], max: [1, 1, 0.5], "
                    "outlet: [0, 0, 2]}}\n"),
            f + ":6:42: error: object 'bad': furniture.basin: min must be below max on every axis");
  EXPECT_EQ(
      errorOf(head + real + "furniture: {kind: rack, model: m, bars: [{from: [0, 0], to: [1, 0, 0]}]}\n"),
      f + ":6:49: error: object 'bad': furniture.bars[0].from: [0, 0] is not a point (allowed: [x, y, z], metres)");
  EXPECT_EQ(errorOf("name: bad\nroles: [query, furniture]\ndimensions: [1, 1, 1]\nlicence: CC0-1.0\n" + real +
                    "furniture: {kind: chair, model: m}\n"),
            f + ":2:8: error: object 'bad': roles: furniture is a role of its own (allowed: [furniture])");
}

// The shipped library (configs/furniture): what configs/benchmark-unseen.yaml furnishes with.
TEST(FurnitureLibrary, EveryKindThreeTimesNoneReservedNoneTrainedOn) {
  std::map<std::string, std::set<std::string>> byKind;
  std::set<std::string> models, paths;
  for (const auto& file : listObjectFiles(fs::path(AFF_SOURCE_DIR) / "configs/furniture")) {
    const ObjectSpec spec = loadObjectSpec(file);
    ASSERT_TRUE(spec.furniture) << file;
    ASSERT_TRUE(spec.real) << file;
    byKind[spec.furniture->kind].insert(spec.furniture->model);
    EXPECT_TRUE(models.insert(spec.furniture->model).second) << "twice: " << spec.furniture->model;
    paths.insert(spec.real->path);
  }
  for (const auto& kind : furnitureKinds()) EXPECT_GE(byKind[kind].size(), 3u) << kind;
  // No query object's or training scene object's model is furniture.
  for (const auto& file : listObjectFiles(fs::path(AFF_SOURCE_DIR) / "configs/objects")) {
    const ObjectSpec spec = loadObjectSpec(file);
    if (spec.real) {
      EXPECT_FALSE(paths.count(spec.real->path)) << spec.name << " uses " << spec.real->path;
    }
  }
  // The models kept for independent checks (shared/data/reserved-models.txt, where the workplace has it).
  const fs::path reserved = fs::path(AFF_SOURCE_DIR) / "../shared/data/reserved-models.txt";
  if (!fs::exists(reserved)) GTEST_SKIP() << reserved << " is not here; the reserved models were not checked";
  std::ifstream in(reserved);
  std::size_t checked = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    EXPECT_FALSE(models.count(line)) << line << " is reserved for independent checks";
    ++checked;
  }
  EXPECT_GT(checked, 10u);
}

}  // namespace
}  // namespace aff
