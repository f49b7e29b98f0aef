// readers.scannet end to end on hand-made ScanNet folders: binary and ASCII meshes, with and without
// <scene>.txt, alignment applied, the high-resolution mesh on request, and a malformed scene reported
// and skipped while the others complete, as are entries that are not regular files.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include "pipeline/engine/log.h"
#include "pipeline/engine/runner.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/groundtruth_json.h"
#include "pipeline/io/ply.h"
#include "pipeline/io/vdb_store.h"
#include "stages/builtin.h"
#include "tests/test_util.h"

namespace aff {
namespace {
namespace fs = std::filesystem;

// A 1 m x 1 m floor patch sampled every 5 cm, coloured by position.
Mesh floorPatch() {
  Mesh m;
  const int n = 21;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.positions.emplace_back(0.05f * i, 0.05f * j, 0.0f);
      m.colors.push_back({std::uint8_t(i * 10), std::uint8_t(j * 10), 50, 255});
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const auto a = std::uint32_t(j * n + i);
      m.faces.push_back({a, a + 1, a + std::uint32_t(n)});
      m.faces.push_back({a + 1, a + std::uint32_t(n) + 1, a + std::uint32_t(n)});
    }
  return m;
}

class Reader : public ::testing::Test {
 protected:
  Reader() {
    registerBuiltinStages(registry_);
    initializeVdb();
    const fs::path root = dir_ / "scans";
    // scene0000_00: binary, with an axisAlignment that moves it by (10, 20, 30).
    writePly(root / "scene0000_00/scene0000_00_vh_clean_2.ply", floorPatch());
    test::writeText(root / "scene0000_00/scene0000_00.txt",
                    "axisAlignment = 1 0 0 10 0 1 0 20 0 0 1 30 0 0 0 1\nsceneType = Kitchen\n");
    // scene0001_00: ASCII, no .txt; also a high-resolution mesh with one extra vertex.
    writePly(root / "scene0001_00/scene0001_00_vh_clean_2.ply", floorPatch(), {PlyFormat::Ascii, "ascii"});
    Mesh high = floorPatch();
    high.positions.emplace_back(5.f, 5.f, 5.f);
    high.colors.push_back({});
    writePly(root / "scene0001_00/scene0001_00_vh_clean.ply", high);
    // scene0002_00: truncated.
    std::string bytes = encodePly(floorPatch());
    test::writeText(root / "scene0002_00/scene0002_00_vh_clean_2.ply", bytes.substr(0, bytes.size() / 2));
  }
  int run(const std::vector<ConfigOverride>& overrides = {}) {
    const std::string text = "version: 1\nrun: {output: '" + (dir_ / "out").string() +
                             "'}\nstages:\n  - tag: read\n    type: readers.scannet\n    options:\n      root: '" +
                             (dir_ / "scans").string() + "'\n      voxel_size: 0.1\n";
    Plan plan = makePlan(parseConfig(text, "t.yaml", overrides), registry_);
    return runPlan(plan, RunOptions{});
  }
  nlohmann::json summary(const std::string& scene) {
    return nlohmann::json::parse(readFile(dir_ / ("out/read/" + scene + ".json")));
  }
  test::TempDir dir_;
  StageRegistry registry_;
};

TEST_F(Reader, ReadsGoodScenesAndReportsTheBadOne) {
  log::Capture capture;
  EXPECT_EQ(run(), kExitItemsFailed);
  const std::string log = capture.text();
  EXPECT_NE(log.find("[read] scene0002_00: " + (dir_ / "scans/scene0002_00/scene0002_00_vh_clean_2.ply").string() +
                     ": truncated:"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("scene0000_00: 441 vertices, 800 faces, 121 stored points, bbox [10.000, 20.000, 30.000] - "
                     "[11.000, 21.000, 30.000]"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("scene0001_00: no axisAlignment in (no .txt file); the mesh is used as it is"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "out/read/scene0002_00.vdb"));

  const auto s0 = summary("scene0000_00");
  EXPECT_EQ(s0["vertices"], 441);
  EXPECT_EQ(s0["aligned"], true);
  EXPECT_EQ(s0["scene_type"], "Kitchen");
  EXPECT_EQ(s0["bbox_min"][0], 10.0);
  // Points merged per 10 cm voxel: 11 x 11 voxels (the last row of vertices falls into its own voxel).
  const ScenePoints p = readScenePoints(dir_ / "out/read/scene0000_00.vdb");
  EXPECT_EQ(p.points.size(), 121u);
  EXPECT_DOUBLE_EQ(p.voxelSize, 0.1);
  for (const auto& q : p.points.positions) {
    EXPECT_GE(q.x(), 10.f - 1e-4f);
    EXPECT_NEAR(q.z(), 30.f, 1e-4f);
  }
  // The stored mesh is the aligned one.
  const Mesh stored = readPly(dir_ / "out/read/scene0000_00_mesh.ply");
  EXPECT_EQ(stored.positions[0], Vec3f(10, 20, 30));
  EXPECT_EQ(summary("scene0001_00")["aligned"], false);
}

TEST_F(Reader, RerunSkipsUnchangedScenesAndRedoesChangedOnes) {
  run();
  const auto before = fs::last_write_time(dir_ / "out/read/scene0001_00.vdb");
  test::writeText(dir_ / "scans/scene0000_00/scene0000_00.txt", "axisAlignment = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n");
  log::Capture capture;
  EXPECT_EQ(run(), kExitItemsFailed);  // scene0002_00 is still bad
  EXPECT_NE(capture.text().find("[read] scene0001_00: unchanged, skipped"), std::string::npos);
  EXPECT_EQ(fs::last_write_time(dir_ / "out/read/scene0001_00.vdb"), before);
  EXPECT_EQ(summary("scene0000_00")["bbox_min"][0], 0.0);  // realigned
}

TEST_F(Reader, SceneListGlobsAndHighResolutionMesh) {
  EXPECT_EQ(run({{"stages.read.options.scenes", "[scene0001_*]"}, {"stages.read.options.mesh", "clean"}}), kExitOk);
  EXPECT_EQ(summary("scene0001_00")["vertices"], 442);
  EXPECT_EQ(summary("scene0001_00")["source_mesh"], "scene0001_00_vh_clean.ply");
  EXPECT_FALSE(fs::exists(dir_ / "out/read/scene0000_00.json"));
}

TEST_F(Reader, MissingNamedSceneFailsOnlyThatScene) {
  log::Capture capture;
  EXPECT_EQ(run({{"stages.read.options.scenes", "[scene0000_00, scene0042_00]"}}), kExitItemsFailed);
  EXPECT_NE(capture.text().find("scene0042_00_vh_clean_2.ply: mesh file does not exist"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "out/read/scene0000_00.vdb"));
}

// Entries a hostile or careless user leaves under the root fail as their scenes, each named with
// what it is, and never block: a symlink loop named like a scene, a mesh that is a FIFO (reading it
// would wait for a writer forever), one that is /dev/zero (it never ends), a folder named like the
// mesh, a scene name longer than any file name may be, a .txt that is a FIFO.
TEST_F(Reader, HostileEntriesFailAsTheirScenesAndNeverBlock) {
  const fs::path root = dir_ / "scans";
  fs::create_symlink("scene0003_00", root / "scene0003_00");
  fs::create_directories(root / "scene0004_00");
  ASSERT_EQ(mkfifo((root / "scene0004_00/scene0004_00_vh_clean_2.ply").c_str(), 0644), 0);
  fs::create_directories(root / "scene0005_00");
  fs::create_symlink("/dev/zero", root / "scene0005_00/scene0005_00_vh_clean_2.ply");
  fs::create_directories(root / "scene0006_00/scene0006_00_vh_clean_2.ply");
  writePly(root / "scene0007_00/scene0007_00_vh_clean_2.ply", floorPatch());
  ASSERT_EQ(mkfifo((root / "scene0007_00/scene0007_00.txt").c_str(), 0644), 0);
  const std::string longName = "scene" + std::string(300, 'x');
  log::Capture capture;
  EXPECT_EQ(run({{"stages.read.options.scenes", "[scene000*, " + longName + "]"}}), kExitItemsFailed);
  const std::string log = capture.text();
  const auto failed = [&](const std::string& scene, const std::string& file, const std::string& why) {
    EXPECT_NE(log.find("[read] " + scene + ": " + (root / scene / file).string() + ": " + why), std::string::npos)
        << scene << " should fail with: " << why << "\n"
        << log;
  };
  failed("scene0003_00", "scene0003_00_vh_clean_2.ply", "cannot be read: Too many levels of symbolic links");
  failed("scene0004_00", "scene0004_00_vh_clean_2.ply", "is a FIFO (named pipe), not a regular file");
  failed("scene0005_00", "scene0005_00_vh_clean_2.ply", "is a device, not a regular file");
  failed("scene0006_00", "scene0006_00_vh_clean_2.ply", "is a folder, not a file");
  failed("scene0007_00", "scene0007_00.txt", "is a FIFO (named pipe), not a regular file");
  failed(longName, longName + "_vh_clean_2.ply", "cannot be read: File name too long");
  EXPECT_TRUE(fs::exists(dir_ / "out/read/scene0000_00.vdb"));
  EXPECT_TRUE(fs::exists(dir_ / "out/read/scene0001_00.vdb"));
}

TEST_F(Reader, SceneBeyondMaxExtentFailsAloneWithTheBound) {
  Mesh far = floorPatch();
  for (auto& p : far.positions) p.x() += 1e20f;
  writePly(dir_ / "scans/scene0003_00/scene0003_00_vh_clean_2.ply", far);
  log::Capture capture;
  EXPECT_EQ(run({{"stages.read.options.scenes", "[scene0000_00, scene0003_00]"}}), kExitItemsFailed);
  EXPECT_NE(
      capture.text().find("[read] scene0003_00: " + (dir_ / "scans/scene0003_00/scene0003_00_vh_clean_2.ply").string() +
                          ": a vertex lies 1e+20 m from the origin, beyond max_extent (1000 m); is the mesh in "
                          "metres?"),
      std::string::npos)
      << capture.text();
  EXPECT_TRUE(fs::exists(dir_ / "out/read/scene0000_00.vdb"));
  EXPECT_FALSE(fs::exists(dir_ / "out/read/scene0003_00.vdb"));
}

TEST_F(Reader, SceneBeyondTheMemoryBoundsFailsAloneWithTheBound) {
  const fs::path mesh = dir_ / "scans/scene0000_00/scene0000_00_vh_clean_2.ply";
  const double mb = double(fs::file_size(mesh)) / 1e6;
  log::Capture capture;
  EXPECT_EQ(run({{"stages.read.options.scenes", "[scene0000_00, scene0001_00]"},
                 {"stages.read.options.max_mesh_mb", "0.01"}}),
            kExitItemsFailed);
  char size[32];
  std::snprintf(size, sizeof size, "%.1f", mb);
  EXPECT_NE(capture.text().find("[read] scene0000_00: " + mesh.string() + ": the mesh file is " + size +
                                " MB, beyond max_mesh_mb (0.01 MB); raise it if the machine has about three times "
                                "that in memory"),
            std::string::npos)
      << capture.text();
  EXPECT_FALSE(fs::exists(dir_ / "out/read/scene0000_00.vdb"));
  log::Capture points;
  // 441 vertices on a 5 cm grid: 441 points at 1 cm voxels.
  EXPECT_EQ(run({{"stages.read.options.scenes", "[scene0000_00]"},
                 {"stages.read.options.voxel_size", "0.01"},
                 {"stages.read.options.max_points", "400"}}),
            kExitItemsFailed);
  EXPECT_NE(points.text().find(": 441 points at voxel_size 0.01 m, beyond max_points (400); raise voxel_size, "
                               "or max_points if the machine has about 0.8 KB per point for prediction"),
            std::string::npos)
      << points.text();
  EXPECT_EQ(run({{"stages.read.options.scenes", "[scene0000_00]"},
                 {"stages.read.options.voxel_size", "0.01"},
                 {"stages.read.options.max_points", "441"}}),
            kExitOk);
}

TEST_F(Reader, MissingRootFailsTheStageWithItsName) {
  log::Capture capture;
  EXPECT_EQ(run({{"stages.read.options.root", "/nonexistent/scans"}}), kExitStageFailed);
  EXPECT_NE(capture.text().find("stage 'read': /nonexistent/scans: scene root folder does not exist"),
            std::string::npos)
      << capture.text();
}

TEST_F(Reader, GroundTruthIsCheckedAndPassedOnBesideThePoints) {
  SceneGroundTruth truth;
  truth.scene = "scene0000_00";
  truth.sceneType = "kitchen";
  truth.width = truth.depth = 1;
  truth.height = 2.5;
  truth.surfaces = {{"table", "Place", 0.75, Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.5, 0.4)}};
  writeGroundTruth(dir_ / "scans/scene0000_00/scene0000_00_groundtruth.json", truth);
  // scene0001_00's is malformed: that scene fails, naming the file and the key; the others go on.
  test::writeText(dir_ / "scans/scene0001_00/scene0001_00_groundtruth.json", "{\"scene\": 7}");
  log::Capture capture;
  EXPECT_EQ(run({{"stages.read.options.scenes", "[scene0000_00, scene0001_00]"}}), kExitItemsFailed);
  const fs::path copy = dir_ / "out/read/scene0000_00_groundtruth.json";
  ASSERT_TRUE(fs::exists(copy));
  EXPECT_EQ(readFile(copy), readFile(dir_ / "scans/scene0000_00/scene0000_00_groundtruth.json"));
  EXPECT_EQ(readGroundTruth(copy).surfaces.at(0).height, 0.75);
  EXPECT_NE(capture.text().find("ground truth: 1 afforded surfaces, 0 library objects"), std::string::npos)
      << capture.text();
  EXPECT_NE(capture.text().find(
                "[read] scene0001_00: " + (dir_ / "scans/scene0001_00/scene0001_00_groundtruth.json").string() +
                ": scene: expected a string, got a number"),
            std::string::npos)
      << capture.text();
  EXPECT_FALSE(fs::exists(dir_ / "out/read/scene0001_00.vdb"));  // failed before any work
  // The manifest lists it with role groundtruth, so later stages find it.
  const auto manifest = nlohmann::json::parse(readFile(dir_ / "out/manifest.json"));
  bool listed = false;
  for (const auto& f : manifest["stages"]["read"]["items"]["scene0000_00"]["files"])
    listed |= f["role"] == "groundtruth" && f["path"] == "read/scene0000_00_groundtruth.json";
  EXPECT_TRUE(listed) << manifest.dump(1);

  // Without alignment the points are not in the ground truth's frame: it is not passed on.
  test::writeText(dir_ / "scans/scene0001_00/scene0001_00_groundtruth.json", formatGroundTruth(truth));
  log::Capture second;
  EXPECT_EQ(run({{"stages.read.options.scenes", "[scene0000_00]"}, {"stages.read.options.align", "false"}}), kExitOk);
  EXPECT_NE(second.text().find("scene0000_00: the ground truth is in the aligned frame but the points are not"),
            std::string::npos)
      << second.text();
  const auto after = nlohmann::json::parse(readFile(dir_ / "out/manifest.json"));
  for (const auto& f : after["stages"]["read"]["items"]["scene0000_00"]["files"]) EXPECT_NE(f["role"], "groundtruth");
}

TEST_F(Reader, ScenesWithoutGroundTruthSayNone) {
  log::Capture capture;
  EXPECT_EQ(run({{"stages.read.options.scenes", "[scene0000_00]"}}), kExitOk);
  EXPECT_NE(capture.text().find("ground truth: none"), std::string::npos) << capture.text();
}

}  // namespace
}  // namespace aff
