// The Interaction Bisector Surface against analytic answers: two equal spheres (their bisector
// plane) and a sphere over a plane (a paraboloid), plus degenerate inputs.
#include "stages/train/ibs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pipeline/core/error.h"

namespace aff {
namespace {

// n points spread evenly over a sphere (Fibonacci lattice).
std::vector<Vec3f> spherePoints(std::size_t n, const Vec3d& center, double radius) {
  std::vector<Vec3f> out;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (double(i) + 0.5) / double(n);
    const double r = std::sqrt(1.0 - z * z), phi = golden * double(i);
    out.push_back((center + radius * Vec3d(r * std::cos(phi), r * std::sin(phi), z)).cast<float>());
  }
  return out;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::size_t(q * double(v.size() - 1))];
}

TEST(Ibs, TwoEqualSpheresGiveTheirBisectorPlane) {
  const auto left = spherePoints(3000, Vec3d(-0.15, 0, 0), 0.1), right = spherePoints(3000, Vec3d(0.15, 0, 0), 0.1);
  IbsOptions o;
  o.center = Vec3d(-0.15, 0, 0);
  o.radius = 0.3;
  const auto ibs = interactionBisectorSurface(left, right, o);
  ASSERT_GT(ibs.size(), 100u);
  std::vector<double> offPlane;
  for (const auto& p : ibs) {
    offPlane.push_back(std::abs(p.x()));
    EXPECT_LE((p.cast<double>() - o.center).norm(), o.radius + 1e-6);
  }
  // Sample spacing is about 6 mm; the Voronoi vertices sit far closer to the plane than that.
  EXPECT_LT(percentile(offPlane, 0.5), 2e-4);
  EXPECT_LT(percentile(offPlane, 0.9), 5e-4);
  EXPECT_LT(percentile(offPlane, 0.99), 5e-3);
}

TEST(Ibs, SphereOverAPlaneGivesAParaboloid) {
  // Sphere of radius R centred at height h over the plane z = 0: the points equidistant from both
  // satisfy z = (x^2 + y^2 + h^2 - R^2) / (2 (R + h)).
  const double R = 0.1, h = 0.2;
  const auto sphere = spherePoints(4000, Vec3d(0, 0, h), R);
  std::vector<Vec3f> plane;
  for (int i = -60; i <= 60; ++i)
    for (int j = -60; j <= 60; ++j) plane.emplace_back(float(i) * 0.005f, float(j) * 0.005f, 0.f);
  IbsOptions o;
  o.center = Vec3d(0, 0, h);
  o.radius = 0.25;
  const auto ibs = interactionBisectorSurface(sphere, plane, o);
  std::vector<double> errors;
  for (const auto& p : ibs) {
    const double r2 = double(p.x()) * p.x() + double(p.y()) * p.y();
    if (r2 > 0.1 * 0.1) continue;  // the analytic answer ignores the plane's edge
    errors.push_back(std::abs(p.z() - (r2 + h * h - R * R) / (2 * (R + h))));
  }
  ASSERT_GT(errors.size(), 100u);
  EXPECT_LT(percentile(errors, 0.5), 2e-4);
  EXPECT_LT(percentile(errors, 0.9), 5e-4);
  EXPECT_LT(percentile(errors, 0.99), 5e-3);
}

TEST(Ibs, DegenerateInputsAreClearErrors) {
  const auto ball = spherePoints(200, Vec3d(0, 0, 0), 0.1);
  EXPECT_THROW(interactionBisectorSurface({}, ball, {}), Error);
  IbsOptions far;
  far.center = Vec3d(0, 0, 0);
  far.radius = 0.01;  // the other object is 10 m away: nothing survives the clip
  try {
    interactionBisectorSurface(ball, spherePoints(200, Vec3d(10, 0, 0), 0.1), far);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no IBS point lies within"), std::string::npos);
  }
  // Deterministic order and content.
  IbsOptions o;
  o.radius = 1;
  const auto other = spherePoints(200, Vec3d(0.3, 0, 0), 0.1);
  EXPECT_EQ(interactionBisectorSurface(ball, other, o), interactionBisectorSurface(ball, other, o));
}

}  // namespace
}  // namespace aff
