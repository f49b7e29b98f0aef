// synthesize.scenes: ScanNet-format folders that readers.scannet reads like real ones, the exact
// header layout, ground truth that matches the mesh, exact surfaces when noise-free, and identical
// bytes at any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "pipeline/core/hash.h"
#include "pipeline/engine/runner.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/ply.h"
#include "pipeline/io/scannet.h"
#include "pipeline/io/vdb_store.h"
#include "stages/builtin.h"
#include "tests/test_util.h"

namespace aff {
namespace {
namespace fs = std::filesystem;

class Synthesize : public ::testing::Test {
 protected:
  Synthesize() {
    registerBuiltinStages(registry_);
    initializeVdb();
  }
  int run(const std::string& out, int threads, const std::string& extra = "", Shard shard = {}) {
    const std::string text =
        "version: 1\nrun: {output: '" + (dir_ / out).string() +
        "', seed: 11}\nstages:\n  - tag: scenes\n    type: synthesize.scenes\n    options: {" +
        (extra.find("count") == std::string::npos ? "count: 3, " : "") + "room_size: [3, 4], resolution: 0.1" +
        (extra.find("frames") == std::string::npos ? ", frames: 48, frame_width: 96" : "") + extra +
        "}\n  - tag: read\n    type: readers.scannet\n"
        "    options: {voxel_size: 0.05}\n";
    Plan plan = makePlan(parseConfig(text, "t.yaml"), registry_);
    RunOptions options;
    options.threads = threads;
    options.shard = shard;
    return runPlan(plan, options);
  }
  // Procedural library `objects`, scenes furnished from them (`scenes`: synthesize.scenes options)
  // and scanned at 48 frames of 128 rays into 1 cm voxels, read at 1 cm.
  std::string libraryConfig(const std::string& out, const std::string& objects, const std::string& scenes) const {
    return "version: 1\nrun: {output: '" + (dir_ / out).string() +
           "', seed: 5}\nstages:\n  - tag: objects\n    type: assets.objects\n"
           "    options: {library: '" AFF_SOURCE_DIR "/configs/objects', objects: [" +
           objects + "], source: procedural}\n  - tag: scenes\n    type: synthesize.scenes\n    inputs: [objects]\n" +
           "    options: {" + scenes + ", frames: 48, frame_width: 128, tsdf_voxel: 0.01}\n" +
           "  - tag: read\n    type: readers.scannet\n    options: {voxel_size: 0.01}\n";
  }
  // Every file of a run with its content hash.
  std::map<std::string, std::string> hashes(const std::string& out) {
    std::map<std::string, std::string> h;
    for (const auto& e : fs::recursive_directory_iterator(dir_ / out)) {
      const std::string name = fs::relative(e.path(), dir_ / out).string();
      // run.json, run.log and the run's lock (.run.lock) record the run, not its results.
      if (e.is_regular_file() && name.rfind("run", 0) != 0 && name.rfind(".run", 0) != 0) h[name] = hashFile(e.path());
    }
    return h;
  }
  test::TempDir dir_;
  StageRegistry registry_;
};

TEST_F(Synthesize, WritesScanNetFoldersThatTheReaderReads) {
  ASSERT_EQ(run("out", 0), kExitOk);
  const fs::path folder = dir_ / "out/scenes/scene9001_00";
  const std::string ply = readFile(folder / "scene9001_00_vh_clean_2.ply");
  const auto vertexLine = ply.find("element vertex ");
  const auto faceLine = ply.find("element face ");
  ASSERT_NE(vertexLine, std::string::npos);
  EXPECT_EQ(ply.substr(0, vertexLine), "ply\nformat binary_little_endian 1.0\ncomment VCGLIB generated\n");
  const auto afterVertex = ply.find('\n', vertexLine) + 1;
  EXPECT_EQ(ply.substr(afterVertex, faceLine - afterVertex),
            "property float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
            "property uchar blue\nproperty uchar alpha\n");
  EXPECT_EQ(ply.substr(ply.find('\n', faceLine) + 1, 50), "property list uchar int vertex_indices\nend_header\n");

  const SceneMeta meta = readSceneMeta(folder / "scene9001_00.txt");
  ASSERT_TRUE(meta.axisAlignment);
  EXPECT_FALSE(meta.sceneType.empty());
  // After alignment the room's floor is at z = 0 and the room starts at the origin: the scan sees
  // the inner faces of the walls and the top of the floor (within the depth noise).
  const auto summary = nlohmann::json::parse(readFile(dir_ / "out/read/scene9001_00.json"));
  EXPECT_EQ(summary["aligned"], true);
  EXPECT_NEAR(summary["bbox_min"][0].get<double>(), 0.0, 0.05);
  EXPECT_NEAR(summary["bbox_min"][1].get<double>(), 0.0, 0.05);
  EXPECT_NEAR(summary["bbox_min"][2].get<double>(), 0.0, 0.05);
  EXPECT_GT(summary["stored_points"].get<int>(), 1000);
}

TEST_F(Synthesize, GroundTruthSurfacesHaveMeshVerticesOnThem) {
  ASSERT_EQ(run("out", 0), kExitOk);
  for (int id = 9000; id < 9003; ++id) {
    const std::string scene = "scene" + std::to_string(id) + "_00";
    const auto truth =
        nlohmann::json::parse(readFile(dir_ / ("out/scenes/" + scene + "/" + scene + "_groundtruth.json")));
    Mesh mesh = readPly(dir_ / ("out/read/" + scene + "_mesh.ply"));
    ASSERT_FALSE(truth["surfaces"].empty()) << scene;
    for (const auto& s : truth["surfaces"]) {
      const double h = s["height"];
      int near = 0;
      for (const auto& p : mesh.positions)
        near += std::abs(p.z() - h) < 0.01 && p.x() >= s["min"][0].get<double>() &&
                p.x() <= s["max"][0].get<double>() && p.y() >= s["min"][1].get<double>() &&
                p.y() <= s["max"][1].get<double>();
      EXPECT_GT(near, 4) << scene << " " << s["object"] << " at " << h;
    }
  }
}

// The room's boxes from its ground truth: floor, walls (10 cm thick) and furniture.
std::vector<std::pair<Vec3d, Vec3d>> roomBoxes(const nlohmann::json& truth) {
  const double w = truth["room"]["width"], d = truth["room"]["depth"], hgt = truth["room"]["height"];
  std::vector<std::pair<Vec3d, Vec3d>> boxes = {{Vec3d(-0.1, -0.1, -0.05), Vec3d(w + 0.1, d + 0.1, 0)},
                                                {Vec3d(-0.1, -0.1, 0), Vec3d(w + 0.1, 0, hgt)},
                                                {Vec3d(-0.1, d, 0), Vec3d(w + 0.1, d + 0.1, hgt)},
                                                {Vec3d(-0.1, 0, 0), Vec3d(0, d, hgt)},
                                                {Vec3d(w, 0, 0), Vec3d(w + 0.1, d, hgt)}};
  auto vec = [](const nlohmann::json& a) { return Vec3d(a[0].get<double>(), a[1].get<double>(), a[2].get<double>()); };
  for (const auto& o : truth["objects"]) boxes.emplace_back(vec(o["min"]), vec(o["max"]));
  return boxes;
}

// Distance from q to the nearest surface of the boxes.
double distanceToBoxes(const std::vector<std::pair<Vec3d, Vec3d>>& boxes, const Vec3d& q) {
  double best = 1e9;
  for (const auto& [lo, hi] : boxes) {
    const Vec3d clamped = q.cwiseMax(lo).cwiseMin(hi);
    const double outside = (q - clamped).norm();
    const double inside = std::min((q - lo).cwiseAbs().minCoeff(), (hi - q).cwiseAbs().minCoeff());
    best = std::min(best, outside > 0 ? outside : inside);
  }
  return best;
}

TEST_F(Synthesize, CadModeWithoutJitterReproducesTheBoxesExactly) {
  ASSERT_EQ(run("out", 0, ", scan: false, noise: 0"), kExitOk);
  const auto truth = nlohmann::json::parse(readFile(dir_ / "out/scenes/scene9000_00/scene9000_00_groundtruth.json"));
  const Mesh mesh = readPly(dir_ / "out/read/scene9000_00_mesh.ply");
  // Every vertex lies on the surface of the floor, a wall or a listed object, within float precision
  // after the round trip through the raw (unaligned) frame.
  const auto boxes = roomBoxes(truth);
  double worst = 0;
  for (const auto& p : mesh.positions) worst = std::max(worst, distanceToBoxes(boxes, p.cast<double>()));
  EXPECT_LT(worst, 1e-4);
}

TEST_F(Synthesize, NoiseFreeScanReproducesTheSurfacesWithinMillimetres) {
  ASSERT_EQ(run("out", 0, ", count: 1, depth_noise: false, tsdf_voxel: 0.01"), kExitOk);
  const auto truth = nlohmann::json::parse(readFile(dir_ / "out/scenes/scene9000_00/scene9000_00_groundtruth.json"));
  const Mesh mesh = readPly(dir_ / "out/read/scene9000_00_mesh.ply");
  ASSERT_GT(mesh.positions.size(), 10000u);
  std::vector<double> d;
  const auto boxes = roomBoxes(truth);
  for (const auto& p : mesh.positions) d.push_back(distanceToBoxes(boxes, p.cast<double>()));
  std::sort(d.begin(), d.end());
  EXPECT_LT(d[d.size() / 2], 0.002);         // the TSDF's zero crossing lies on the surfaces
  EXPECT_LT(d[d.size() * 95 / 100], 0.006);  // edges and corners are rounded by a voxel or so
}

TEST_F(Synthesize, ScansHaveSensorNoiseHolesAndAScanNetDensity) {
  ASSERT_EQ(run("noisy", 0, ", count: 1, frames: 96, frame_width: 160"), kExitOk);
  ASSERT_EQ(run("clean", 0, ", count: 1, frames: 96, frame_width: 160, depth_noise: false"), kExitOk);
  const auto truth = nlohmann::json::parse(readFile(dir_ / "noisy/scenes/scene9000_00/scene9000_00_groundtruth.json"));
  const Mesh noisy = readPly(dir_ / "noisy/read/scene9000_00_mesh.ply"),
             clean = readPly(dir_ / "clean/read/scene9000_00_mesh.ply");
  // Tens to hundreds of thousands of vertices, as ScanNet's _vh_clean_2 meshes have.
  EXPECT_GT(noisy.positions.size(), 30000u);
  EXPECT_LT(noisy.positions.size(), 1000000u);
  const auto boxes = roomBoxes(truth);
  auto rms = [&](const Mesh& m) {
    double sum = 0;
    for (const auto& p : m.positions) sum += std::pow(distanceToBoxes(boxes, p.cast<double>()), 2);
    return std::sqrt(sum / double(m.positions.size()));
  };
  EXPECT_GT(rms(noisy), 1.5 * rms(clean));  // depth noise survives the fusion as surface roughness
  // Holes: occlusion, range limits and grazing angles leave open boundaries (edges used by one face).
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& f : noisy.faces)
    for (int k = 0; k < 3; ++k) ++edges[std::minmax(f[k], f[(k + 1) % 3])];
  const auto open = std::count_if(edges.begin(), edges.end(), [](const auto& e) { return e.second == 1; });
  EXPECT_GT(open, 500);
  const SceneMeta meta = readSceneMeta(dir_ / "noisy/scenes/scene9000_00/scene9000_00.txt");
  EXPECT_EQ(meta.values.at("numDepthFrames"), "96");
}

TEST_F(Synthesize, LibraryObjectsAreFurnishedScannedAndListed) {
  Plan plan = makePlan(parseConfig(libraryConfig("lib", "mug, bowl, book, sink-with-tap, hanging-rack, stool",
                                                 "count: 3, room_size: [3, 5]"),
                                   "t.yaml"),
                       registry_);
  ASSERT_EQ(runPlan(plan, RunOptions{}), kExitOk);
  std::set<std::string> objects, affordances;
  int seen = 0, total = 0;
  for (int id = 9000; id < 9003; ++id) {
    const std::string scene = "scene" + std::to_string(id) + "_00";
    const auto truth =
        nlohmann::json::parse(readFile(dir_ / ("lib/scenes/" + scene + "/" + scene + "_groundtruth.json")));
    const Mesh mesh = readPly(dir_ / ("lib/read/" + scene + "_mesh.ply"));
    for (const auto& p : truth["library_objects"]) {
      objects.insert(p["object"].get<std::string>());
      if (!p["affordance"].get<std::string>().empty()) affordances.insert(p["affordance"].get<std::string>());
      // Upright: the pose turns about +Z only, and the object stands where its box says.
      EXPECT_NEAR(p["pose"][10].get<double>(), 1.0, 1e-9);
      EXPECT_NEAR(p["pose"][11].get<double>(), p["min"][2].get<double>(), 1e-6);
      // The scan saw it: reconstructed vertices inside its box, above what it stands on.
      const Vec3d lo(p["min"][0].get<double>() - 0.01, p["min"][1].get<double>() - 0.01,
                     p["min"][2].get<double>() + 0.01);
      const Vec3d hi(p["max"][0].get<double>() + 0.01, p["max"][1].get<double>() + 0.01,
                     p["max"][2].get<double>() + 0.01);
      int inside = 0;
      for (const auto& v : mesh.positions)
        inside += (v.cast<double>().array() >= lo.array()).all() && (v.cast<double>().array() <= hi.array()).all();
      seen += inside >= 5;
      ++total;
    }
  }
  EXPECT_GE(total, 6);
  EXPECT_GE(seen * 10, total * 6);  // props on shelves above eye height, or behind others, stay unseen
  EXPECT_TRUE(objects.count("mug") || objects.count("bowl") || objects.count("book"));
  EXPECT_TRUE(affordances.count("Fill") || affordances.count("Hang") || affordances.count("Sit"));
}

TEST_F(Synthesize, GaragesHaveTheSportBikeAndOnlyWhenNamed) {
  auto config = [&](const std::string& name, const std::string& kinds) {
    return "version: 1\nrun: {output: '" + (dir_ / name).string() +
           "', seed: 5}\nstages:\n  - tag: objects\n    type: assets.objects\n"
           "    options: {library: '" AFF_SOURCE_DIR
           "/configs/objects', objects: [sport-bike, stool, mug], source: procedural}\n"
           "  - tag: scenes\n    type: synthesize.scenes\n    inputs: [objects]\n"
           "    options: {count: 4, room_size: [3, 5], scan: false, resolution: 0.2" +
           kinds + "}\n";
  };
  auto kindsAndBikes = [&](const std::string& name) {
    std::vector<std::pair<std::string, int>> out;
    for (int id = 9000; id < 9004; ++id) {
      const std::string scene = "scene" + std::to_string(id) + "_00";
      const auto truth =
          nlohmann::json::parse(readFile(dir_ / (name + "/scenes/" + scene + "/" + scene + "_groundtruth.json")));
      int bikes = 0;
      for (const auto& p : truth["library_objects"]) {
        if (p["object"] != "sport-bike") continue;
        ++bikes;
        EXPECT_EQ(p["affordance"], "Ride");
        EXPECT_EQ(p["on"], "floor");
        // Inside the room, 20 cm from its walls.
        EXPECT_GE(p["min"][0].get<double>(), 0.2 - 1e-9);
        EXPECT_GE(p["min"][1].get<double>(), 0.2 - 1e-9);
        EXPECT_LE(p["max"][0].get<double>(), truth["room"]["width"].get<double>() - 0.2 + 1e-9);
        EXPECT_LE(p["max"][1].get<double>(), truth["room"]["depth"].get<double>() - 0.2 + 1e-9);
      }
      out.emplace_back(truth["scene_type"].get<std::string>(), bikes);
    }
    return out;
  };
  Plan garages = makePlan(parseConfig(config("garage", ", room_kinds: [garage]"), "t.yaml"), registry_);
  ASSERT_EQ(runPlan(garages, RunOptions{}), kExitOk);
  for (const auto& [kind, bikes] : kindsAndBikes("garage")) {
    EXPECT_EQ(kind, "garage");
    EXPECT_EQ(bikes, 1);
  }
  Plan defaults = makePlan(parseConfig(config("default", ""), "t.yaml"), registry_);
  ASSERT_EQ(runPlan(defaults, RunOptions{}), kExitOk);
  for (const auto& [kind, bikes] : kindsAndBikes("default")) {
    EXPECT_NE(kind, "garage");
    EXPECT_EQ(bikes, 0);
  }
}

// A shelf is open: boards about 40 cm apart, each a Place surface, the space between them free
// but for the props on them, which fit under the next board; the scanner (eyes at 1.3-1.6 m) sees
// the boards below its eyes, where a solid box afforded only its top at 1.6-1.8 m.
TEST_F(Synthesize, ShelvesAreOpenWithBoardsTheScanSees) {
  Plan plan =
      makePlan(parseConfig(libraryConfig("shelf", "mug, bowl, book",
                                         "count: 2, room_size: [3, 4], room_kinds: [office], props_per_surface: 2"),
                           "t.yaml"),
               registry_);
  ASSERT_EQ(runPlan(plan, RunOptions{}), kExitOk);
  int propsOnBoards = 0;
  for (int id = 9000; id < 9002; ++id) {
    const std::string scene = "scene" + std::to_string(id) + "_00";
    const auto truth =
        nlohmann::json::parse(readFile(dir_ / ("shelf/scenes/" + scene + "/" + scene + "_groundtruth.json")));
    const Mesh mesh = readPly(dir_ / ("shelf/read/" + scene + "_mesh.ply"));
    std::vector<nlohmann::json> boards;
    for (const auto& s : truth["surfaces"])
      if (s["object"] == "shelf") boards.push_back(s);
    ASSERT_GE(boards.size(), 4u) << scene;
    EXPECT_NEAR(boards.front()["height"].get<double>(), 0.08, 1e-9) << scene;
    EXPECT_NEAR(boards.back()["height"].get<double>(), 1.8, 1e-9) << scene;
    for (std::size_t k = 0; k + 1 < boards.size(); ++k) {
      const double h = boards[k]["height"], next = boards[k + 1]["height"];
      const double underside = next - (k + 2 == boards.size() ? 0.04 : 0.02);  // of the board above
      EXPECT_GT(next - h, 0.3) << scene;
      EXPECT_LT(next - h, 0.5) << scene;
      // The compartment above the board (1 cm in from its sides) holds no furniture box.
      const Vec3d lo(boards[k]["min"][0].get<double>() + 0.01, boards[k]["min"][1].get<double>() + 0.01, h + 0.01);
      const Vec3d hi(boards[k]["max"][0].get<double>() - 0.01, boards[k]["max"][1].get<double>() - 0.01,
                     underside - 0.01);
      for (const auto& o : truth["objects"]) {
        const bool apart = o["max"][0].get<double>() <= lo.x() || o["min"][0].get<double>() >= hi.x() ||
                           o["max"][1].get<double>() <= lo.y() || o["min"][1].get<double>() >= hi.y() ||
                           o["max"][2].get<double>() <= lo.z() || o["min"][2].get<double>() >= hi.z();
        EXPECT_TRUE(apart) << scene << ": a box in the compartment above the board at " << h;
      }
      // Props on the board stand on it and end under the next board (2 cm thick, the top 4 cm).
      for (const auto& p : truth["library_objects"]) {
        if (p["on"] != "shelf" || std::abs(p["min"][2].get<double>() - h) > 1e-6) continue;
        ++propsOnBoards;
        EXPECT_LT(p["max"][2].get<double>(), underside) << scene << " " << p["object"];
      }
      // The scan saw the boards well below its eyes.
      if (h > 1.2) continue;
      int seen = 0;
      for (const auto& v : mesh.positions)
        seen += std::abs(v.z() - h) < 0.01 && v.x() > lo.x() && v.x() < hi.x() && v.y() > lo.y() && v.y() < hi.y();
      EXPECT_GT(seen, 20) << scene << ": the board at " << h;
    }
  }
  EXPECT_GT(propsOnBoards, 0);
}

TEST_F(Synthesize, ShardsSplitTheScenesAndMatchAnUnshardedRun) {
  ASSERT_EQ(run("whole", 2, ", count: 5"), kExitOk);
  ASSERT_EQ(run("sharded", 1, ", count: 5", {0, 2}), kExitOk);
  ASSERT_EQ(run("sharded", 1, ", count: 5", {1, 2}), kExitOk);
  auto readScenes = [&](const std::string& manifest) {
    const auto j = nlohmann::json::parse(readFile(dir_ / manifest));
    std::vector<std::string> names;
    for (const auto& [name, item] : j["stages"]["read"]["items"].items()) names.push_back(name);
    return names;
  };
  EXPECT_EQ(readScenes("sharded/manifest-shard-0-of-2.json"),
            (std::vector<std::string>{"scene9000_00", "scene9002_00", "scene9004_00"}));
  EXPECT_EQ(readScenes("sharded/manifest-shard-1-of-2.json"),
            (std::vector<std::string>{"scene9001_00", "scene9003_00"}));
  // Together the shards wrote exactly the files of the unsharded run, byte for byte.
  auto outputs = [&](const std::string& out) {
    auto h = hashes(out);
    for (auto it = h.begin(); it != h.end();) it = it->first.rfind("manifest", 0) == 0 ? h.erase(it) : std::next(it);
    return h;
  };
  EXPECT_EQ(outputs("whole"), outputs("sharded"));
}

TEST_F(Synthesize, SameSeedSameBytesAtAnyThreadCount) {
  ASSERT_EQ(run("one", 1), kExitOk);
  ASSERT_EQ(run("two", 2), kExitOk);
  const auto a = hashes("one"), b = hashes("two");
  EXPECT_GT(a.size(), 10u);
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace aff
