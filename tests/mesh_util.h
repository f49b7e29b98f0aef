// Shared by the tests that need a closed box mesh with a known inside.
#pragma once

#include <cstdint>

#include "pipeline/core/types.h"

namespace aff::test {

/// The closed box [lo, hi] with outward faces (12 triangles); `inward` turns every face around (a
/// room seen from inside).
inline Mesh boxMesh(const Vec3f& lo, const Vec3f& hi, bool inward = false) {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.faces.push_back({std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])});
    m.faces.push_back({std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])});
  }
  if (inward)
    for (auto& f : m.faces) std::swap(f[1], f[2]);
  return m;
}

/// The box [-h, h]^2 x [0, 2h]: standing on z = 0, as objects do in their frame.
inline Mesh standingBox(float h) { return boxMesh(Vec3f(-h, -h, 0), Vec3f(h, h, 2 * h)); }

}  // namespace aff::test
