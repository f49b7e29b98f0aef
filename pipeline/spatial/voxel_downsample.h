// Voxel downsampling: one point per occupied voxel of a regular grid, the points falling in a voxel
// merged into their mean position and mean colour. Written against a small concept: anything with
// size(), position(i) (an Eigen 3-vector of float), hasColors() and colors[i] (aff::Rgba8), such as
// aff::PointCloud and aff::Mesh.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

/// Integer voxel coordinates of `p` for cells of size `voxel` centred on multiples of `voxel`
/// (round(p / voxel)), the convention of OpenVDB's linear transforms, so that a merged point and the
/// OpenVDB voxel that stores it agree.
inline std::array<std::int64_t, 3> voxelOf(const Vec3f& p, double voxel) {
  return {static_cast<std::int64_t>(std::floor(double(p.x()) / voxel + 0.5)),
          static_cast<std::int64_t>(std::floor(double(p.y()) / voxel + 0.5)),
          static_cast<std::int64_t>(std::floor(double(p.z()) / voxel + 0.5))};
}

/// Merges the points of `cloud` per voxel of size `voxel` (> 0). The output is ordered by voxel
/// (x, then y, then z), so it is deterministic and independent of the input order within a voxel up
/// to floating-point summation order, which follows the input order.
template <class Cloud>
PointCloud voxelDownsample(const Cloud& cloud, double voxel) {
  const std::size_t n = cloud.size();
  std::vector<std::array<std::int64_t, 3>> keys(n);
  for (std::size_t i = 0; i < n; ++i) keys[i] = voxelOf(cloud.position(i), voxel);
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return keys[a] != keys[b] ? keys[a] < keys[b] : a < b; });
  PointCloud out;
  const bool colors = cloud.hasColors();
  for (std::size_t begin = 0; begin < n;) {
    std::size_t end = begin;
    Vec3d sum = Vec3d::Zero();
    std::array<std::uint64_t, 4> rgba{0, 0, 0, 0};
    while (end < n && keys[order[end]] == keys[order[begin]]) {
      const std::uint32_t i = order[end];
      sum += cloud.position(i).template cast<double>();
      if (colors) {
        const Rgba8& c = cloud.colors[i];
        rgba[0] += c.r, rgba[1] += c.g, rgba[2] += c.b, rgba[3] += c.a;
      }
      ++end;
    }
    const double count = double(end - begin);
    out.positions.push_back((sum / count).cast<float>());
    if (colors) {
      auto mean = [&](std::uint64_t s) { return static_cast<std::uint8_t>(std::lround(double(s) / count)); };
      out.colors.push_back(Rgba8{mean(rgba[0]), mean(rgba[1]), mean(rgba[2]), mean(rgba[3])});
    }
    begin = end;
  }
  return out;
}

}  // namespace aff
