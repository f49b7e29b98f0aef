// Voxel merging against a brute-force reference: one point per occupied voxel, each the mean of the
// points in that voxel.
#include "pipeline/spatial/voxel_downsample.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace aff {
namespace {

TEST(VoxelDownsample, MatchesBruteForceMeans) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> pos(-1.f, 1.f);
  std::uniform_int_distribution<int> byte(0, 255);
  PointCloud c;
  for (int i = 0; i < 20000; ++i) {
    c.positions.emplace_back(pos(rng), pos(rng), pos(rng) * 0.1f);
    c.colors.push_back({std::uint8_t(byte(rng)), 0, 100, 255});
  }
  const double voxel = 0.1;
  std::map<std::array<std::int64_t, 3>, std::pair<Vec3d, std::pair<double, int>>> reference;
  for (std::size_t i = 0; i < c.size(); ++i) {
    auto& r = reference[voxelOf(c.positions[i], voxel)];
    if (r.second.second == 0) r.first = Vec3d::Zero();
    r.first += c.positions[i].cast<double>();
    r.second.first += c.colors[i].r;
    r.second.second += 1;
  }
  const PointCloud out = voxelDownsample(c, voxel);
  ASSERT_EQ(out.size(), reference.size());
  std::size_t k = 0;
  for (const auto& [key, r] : reference) {  // std::map order is the documented output order
    const Vec3d mean = r.first / r.second.second;
    EXPECT_NEAR((out.positions[k].cast<double>() - mean).norm(), 0.0, 1e-6);
    EXPECT_EQ(out.colors[k].r, std::uint8_t(std::lround(r.second.first / r.second.second)));
    EXPECT_EQ(out.colors[k].b, 100);
    EXPECT_EQ(voxelOf(out.positions[k], voxel), key);
    ++k;
  }
}

TEST(VoxelDownsample, KeepsSeparatePointsAndHandlesEmptyInput) {
  PointCloud c;
  c.positions = {Vec3f(0.01f, 0, 0), Vec3f(0.5f, 0, 0), Vec3f(0.02f, 0, 0)};
  const PointCloud out = voxelDownsample(c, 0.1);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out.positions[0].x(), 0.015f, 1e-7);
  EXPECT_FALSE(out.hasColors());
  EXPECT_EQ(voxelDownsample(PointCloud{}, 0.1).size(), 0u);
}

}  // namespace
}  // namespace aff
