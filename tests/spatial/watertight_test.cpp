// makeWatertight on meshes whose answer is known: open, cracked, inside-out and single-sheet
// boxes. The output must be closed with positive volume, its vertices must stand the shell's
// thickness off the input surface, and regions the shell encloses must be filled.
#include "pipeline/spatial/watertight.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>

#include "pipeline/core/error.h"
#include "pipeline/core/mesh_measures.h"

namespace aff {
namespace {

// The axis-aligned box [0, s]^3 as 12 triangles, outward unless `inward`; `skipTop` leaves out the
// two faces at z = s; `crack` moves the top face's vertices (their own copies) up by that much.
Mesh box(float s, bool inward = false, bool skipTop = false, float crack = 0) {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.emplace_back(float(i & 1) * s, float((i >> 1) & 1) * s, float((i >> 2) & 1) * s);
  for (int i = 4; i < 8; ++i) m.positions.emplace_back(m.positions[std::size_t(i)] + Vec3f(0, 0, crack));
  const std::uint32_t top = crack > 0 ? 4 : 0;  // the top face uses the shifted copies
  std::vector<std::array<std::uint32_t, 3>> faces = {{0, 2, 1}, {1, 2, 3}, {0, 1, 5}, {0, 5, 4}, {2, 6, 7},
                                                     {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  if (!skipTop) {
    faces.push_back({4 + top, 5 + top, 7 + top});
    faces.push_back({4 + top, 7 + top, 6 + top});
  }
  for (auto f : faces) m.faces.push_back(inward ? std::array<std::uint32_t, 3>{f[0], f[2], f[1]} : f);
  return m;
}

// Distance from p to the surface of the box [0, s]^3.
double boxSurfaceDistance(const Vec3d& p, double s) {
  const Vec3d q = p.array().min(s - p.array()).matrix();  // per axis, the distance to the nearer face (signed)
  if ((q.array() >= 0).all()) return q.minCoeff();        // inside: the nearest face
  return (q.array().min(0.0)).matrix().norm();            // outside: the distance to the box
}

// Over the faces, marching cubes interpolates exact distances: the vertex stands t off to a fifth
// of a voxel. Around the edges the distance is a cylinder's and its chords cut inside, to about
// half a voxel.
void expectShellDistance(const Vec3d& p, double s, double t, double h) {
  const int outsideAxes = int(((p.array() < 0) || (p.array() > s)).count());
  const double d = boxSurfaceDistance(p, s);
  if (outsideAxes == 1 && ((p.array() > h) && (p.array() < s - h)).count() == 2)
    EXPECT_NEAR(d, t, 0.2 * h) << p.transpose();
  else
    EXPECT_TRUE(d > t - 0.5 * h && d < t + 0.2 * h) << d << " at " << p.transpose();
}

TEST(Watertight, ClosedBoxComesBackClosedAndThickenedByTheShell) {
  const double s = 0.1, h = 0.002;
  const Mesh out = makeWatertight(box(float(s)), {h, 0, 0});
  const MeshMeasures m = measure(out);
  EXPECT_TRUE(m.closed()) << m.boundaryEdges << " open, " << m.nonManifoldEdges << " non-manifold";
  const double t = 0.75 * h;
  // Filled, not a hollow shell: the box grown by t (corners rounded, hence the tolerance).
  EXPECT_NEAR(m.volume, std::pow(s + 2 * t, 3), 0.01 * std::pow(s, 3));
  for (const auto& v : out.positions) {
    const Vec3d p = v.cast<double>();
    const bool outside = (p.array() < 0).any() || (p.array() > s).any();
    ASSERT_TRUE(outside) << "a vertex inside the box: the inner side of the shell was not removed";
    expectShellDistance(p, s, t, h);
  }
}

TEST(Watertight, InsideOutAndCrackedBoxesAreRepairedToTheSameSolid) {
  const double s = 0.1, h = 0.002, solid = std::pow(s + 1.5 * h, 3);
  for (const Mesh& input : {box(float(s), /*inward=*/true), box(float(s), false, false, /*crack=*/float(0.5 * h))}) {
    const MeshMeasures before = measure(input);
    EXPECT_FALSE(before.closed() && before.volume > 0);
    const MeshMeasures m = measure(makeWatertight(input, {h, 0, 0}));
    EXPECT_TRUE(m.closed());
    EXPECT_NEAR(m.volume, solid, 0.02 * std::pow(s, 3));
  }
}

TEST(Watertight, OpenBoxBecomesAThinClosedShellAndItsInsideStaysEmpty) {
  const double s = 0.1, h = 0.002, t = 0.75 * h;
  const Mesh out = makeWatertight(box(float(s), false, /*skipTop=*/true), {h, 0, 0});
  const MeshMeasures m = measure(out);
  EXPECT_TRUE(m.closed());
  // Five walls of area s^2, 2t thick.
  EXPECT_NEAR(m.volume, 5 * s * s * 2 * t, 0.15 * 5 * s * s * 2 * t);
  std::size_t inner = 0;
  for (const auto& v : out.positions) {
    const Vec3d p = v.cast<double>();
    if ((p.array() > 0).all() && (p.array() < s).all()) ++inner;
    if (p.z() < s - 2 * h) expectShellDistance(p, s, t, h);
  }
  EXPECT_GT(inner, out.positions.size() / 4) << "the inner walls must be surfaces too";
}

TEST(Watertight, ASingleTriangleBecomesAPlate) {
  Mesh sheet;
  sheet.positions = {{0, 0, 0}, {0.1f, 0, 0}, {0, 0.1f, 0}};
  sheet.faces = {{0, 1, 2}};
  const double h = 0.001, t = 0.001;
  const MeshMeasures m = measure(makeWatertight(sheet, {h, t, 0}));
  EXPECT_TRUE(m.closed());
  EXPECT_NEAR(m.volume, 0.005 * 2 * t, 0.15 * 0.005 * 2 * t);
}

TEST(Watertight, SameMeshAtAnyThreadCount) {
  const Mesh input = box(0.1f, false, true);
  auto at = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    return makeWatertight(input, {0.001, 0, 0.2});
  };
  const Mesh one = at(1), two = at(2);
  ASSERT_EQ(one.positions.size(), two.positions.size());
  EXPECT_TRUE(one.positions == two.positions);
  EXPECT_TRUE(one.faces == two.faces);
}

TEST(Watertight, BadOptionsAndEmptyMeshesAreNamed) {
  auto message = [](const Mesh& mesh, const WatertightOptions& o) {
    try {
      makeWatertight(mesh, o);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const Mesh b = box(0.1f);
  EXPECT_EQ(message(b, {0, 0, 0}), "watertight remeshing: voxel = 0 is not allowed (allowed: > 0 metres)");
  EXPECT_EQ(message(b, {0.01, 0, 2}), "watertight remeshing: adaptivity = 2 is not allowed (allowed: 0 to 1)");
  EXPECT_EQ(message(b, {0.01, 0.001, 0}),
            "watertight remeshing: thickness = 0.001 is not allowed (allowed: 0, or at least half the voxel 0.010000)");
  EXPECT_EQ(message(Mesh{}, {0.01, 0, 0}), "watertight remeshing: the mesh has no faces");
  EXPECT_NE(message(b, {1e-7, 0, 0}).find("voxels of"), std::string::npos);
}

}  // namespace
}  // namespace aff
