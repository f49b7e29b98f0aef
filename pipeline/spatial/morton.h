// Morton (Z-order) codes: the interleaved bits of a cell index, 21 bits per axis. Sorting by them
// puts points that are near in space near in memory, which the nearest-neighbour indices and the
// predictor's centroid order rely on.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

/// The Morton code of cell (x, y, z); each coordinate is clamped to 21 bits.
inline std::uint64_t mortonCode(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  const std::uint32_t cell[3] = {std::min(x, 2097151u), std::min(y, 2097151u), std::min(z, 2097151u)};
  std::uint64_t code = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 21; ++b) code |= std::uint64_t((cell[a] >> b) & 1u) << (3 * b + a);
  return code;
}

/// The Morton code of each point's cell on a grid of 2^21 cells along the longest side of their
/// bounding box.
inline std::vector<std::uint64_t> mortonCodes(const std::vector<Vec3f>& points) {
  std::vector<std::uint64_t> codes(points.size());
  if (points.empty()) return codes;
  Vec3f lo = points[0], hi = points[0];
  for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const float scale = 2097151.f / std::max((hi - lo).maxCoeff(), 1e-6f);
  auto cell = [&](float v, float origin) { return std::uint32_t(std::clamp((v - origin) * scale, 0.f, 2097151.f)); };
  for (std::size_t i = 0; i < points.size(); ++i)
    codes[i] = mortonCode(cell(points[i].x(), lo.x()), cell(points[i].y(), lo.y()), cell(points[i].z(), lo.z()));
  return codes;
}

}  // namespace aff
