// Area-weighted surface sampling: density proportional to area, samples on their faces, determinism.
#include "pipeline/spatial/surface_sampling.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "pipeline/core/error.h"

namespace aff {
namespace {

// Two separate triangles with areas 1.5 and 0.5.
Mesh twoTriangles() {
  Mesh m;
  m.positions = {Vec3f(0, 0, 0), Vec3f(3, 0, 0), Vec3f(0, 1, 0), Vec3f(5, 0, 1), Vec3f(6, 0, 1), Vec3f(5, 1, 1)};
  m.faces = {{0, 1, 2}, {3, 4, 5}};
  return m;
}

TEST(SurfaceSampling, DensityFollowsAreaAndSamplesLieOnTheirFace) {
  const Mesh m = twoTriangles();
  const SurfaceSamples s = sampleSurface(m, 100000, 42);
  ASSERT_EQ(s.positions.size(), 100000u);
  std::size_t onFirst = 0;
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    const auto& t = m.faces[s.faces[i]];
    const Vec3d a = m.positions[t[0]].cast<double>(), b = m.positions[t[1]].cast<double>(),
                c = m.positions[t[2]].cast<double>(), p = s.positions[i].cast<double>();
    // Barycentric coordinates in the face's plane: all non-negative, and on the plane.
    const Vec3d n = (b - a).cross(c - a);
    EXPECT_NEAR((p - a).dot(n.normalized()), 0.0, 1e-6);
    const double wa = (b - p).cross(c - p).dot(n) / n.squaredNorm(), wb = (c - p).cross(a - p).dot(n) / n.squaredNorm();
    EXPECT_GE(wa, -1e-6);
    EXPECT_GE(wb, -1e-6);
    EXPECT_GE(1 - wa - wb, -1e-6);
    onFirst += s.faces[i] == 0;
  }
  EXPECT_NEAR(double(onFirst) / 100000.0, 0.75, 0.01);  // 1.5 of 2.0 units of area
}

TEST(SurfaceSampling, SameSeedSameSamples) {
  const Mesh m = twoTriangles();
  EXPECT_EQ(sampleSurface(m, 1000, 7).positions, sampleSurface(m, 1000, 7).positions);
  EXPECT_NE(sampleSurface(m, 1000, 7).positions, sampleSurface(m, 1000, 8).positions);
  Mesh flat;
  flat.positions = {Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(2, 0, 0)};
  flat.faces = {{0, 1, 2}};
  EXPECT_THROW(sampleSurface(flat, 10, 1), Error);
}

}  // namespace
}  // namespace aff
