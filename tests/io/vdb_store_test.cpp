// The OpenVDB scene store: round trip of positions and colours, byte-identical files for identical
// input, and clear errors for files that are not scene stores.
#include "pipeline/io/vdb_store.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "pipeline/spatial/voxel_downsample.h"

#include "pipeline/core/error.h"
#include "pipeline/core/hash.h"
#include "pipeline/io/atomic_file.h"
#include "tests/test_util.h"

namespace aff {
namespace {

PointCloud randomCloud(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-3.f, 3.f);
  std::uniform_int_distribution<int> byte(0, 255);
  PointCloud c;
  for (std::size_t i = 0; i < n; ++i) {
    c.positions.emplace_back(pos(rng), pos(rng), pos(rng));
    c.colors.push_back({std::uint8_t(byte(rng)), std::uint8_t(byte(rng)), std::uint8_t(byte(rng)), 255});
  }
  return c;
}

// Points sorted by position so two clouds can be compared as sets.
std::vector<std::pair<std::array<float, 3>, Rgba8>> sorted(const PointCloud& c) {
  std::vector<std::pair<std::array<float, 3>, Rgba8>> out;
  for (std::size_t i = 0; i < c.size(); ++i)
    out.push_back({{c.positions[i].x(), c.positions[i].y(), c.positions[i].z()}, c.colors[i]});
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

TEST(VdbStore, RoundTripKeepsEveryPointAndColour) {
  test::TempDir dir;
  const PointCloud cloud = randomCloud(5000, 1);
  writeScenePoints(dir / "s.vdb", cloud, 0.02);
  const ScenePoints back = readScenePoints(dir / "s.vdb");
  EXPECT_DOUBLE_EQ(back.voxelSize, 0.02);
  ASSERT_EQ(back.points.size(), cloud.size());
  const auto a = sorted(cloud), b = sorted(back.points);
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[i].first[k], b[i].first[k], 1e-6) << i;
    EXPECT_EQ(a[i].second, b[i].second) << i;
  }
}

TEST(VdbStore, IdenticalInputGivesIdenticalBytes) {
  test::TempDir dir;
  const PointCloud cloud = randomCloud(2000, 2);
  writeScenePoints(dir / "a.vdb", cloud, 0.01);
  writeScenePoints(dir / "b.vdb", cloud, 0.01);
  EXPECT_EQ(hashFile(dir / "a.vdb"), hashFile(dir / "b.vdb"));
  EXPECT_NE(hashFile(dir / "a.vdb"),
            (writeScenePoints(dir / "c.vdb", randomCloud(2000, 3), 0.01), hashFile(dir / "c.vdb")));
  // Only the final files remain: no scratch or temporary files.
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 3u);
}

TEST(VdbStore, MergedPointsLandOnePerOpenVdbVoxel) {
  test::TempDir dir;
  const double voxel = 0.05;
  const PointCloud merged = voxelDownsample(randomCloud(50000, 4), voxel);
  writeScenePoints(dir / "m.vdb", merged, voxel);
  const ScenePoints back = readScenePoints(dir / "m.vdb");
  ASSERT_EQ(back.points.size(), merged.size());
  // OpenVDB's linear transform centres voxel (i, j, k) on (i, j, k) * voxel.
  std::set<std::array<long, 3>> voxels;
  for (const auto& p : back.points.positions)
    voxels.insert({std::lround(p.x() / voxel), std::lround(p.y() / voxel), std::lround(p.z() / voxel)});
  EXPECT_EQ(voxels.size(), back.points.size());
}

TEST(VdbStore, EmptyCloudRoundTrips) {
  test::TempDir dir;
  writeScenePoints(dir / "e.vdb", PointCloud{}, 0.05);
  EXPECT_EQ(readScenePoints(dir / "e.vdb").points.size(), 0u);
}

TEST(VdbStore, RejectsFilesThatAreNotSceneStores) {
  test::TempDir dir;
  test::writeText(dir / "junk.vdb", "this is not a vdb file");
  try {
    readScenePoints(dir / "junk.vdb");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir / "junk.vdb").string() + ": not a readable OpenVDB file", 0), 0u)
        << e.what();
  }
  try {
    readScenePoints(dir / "absent.vdb");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "absent.vdb").string() + ": scene store file does not exist");
  }
  EXPECT_THROW(writeScenePoints(dir / "x.vdb", PointCloud{}, 0.0), Error);
}

}  // namespace
}  // namespace aff
