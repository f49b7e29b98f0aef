// The collision test shared by prediction and the evaluation: a box standing on a plane of points
// holds none of them, sunk 3 cm into it holds exactly those more than the tolerance from its sides
// (a count made by hand), the count stops early when asked; and prediction's filter marks exactly
// the rows whose posed object collides, at or above its floor, counting the rejected matches.
#include "pipeline/spatial/collision.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "pipeline/core/error.h"
#include "pipeline/spatial/point_box_index.h"
#include "stages/predict/collision_filter.h"
#include "tests/mesh_util.h"

namespace aff {
namespace {

Mesh box(float h) { return test::standingBox(h); }

// A floor of points 1 cm apart, offset half a centimetre so that none lies on a test's boundary.
std::vector<Vec3f> floorPoints() {
  std::vector<Vec3f> p;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j) p.emplace_back(-0.995f + 0.01f * float(i), -0.995f + 0.01f * float(j), 0.f);
  return p;
}

Mat4d lifted(double z) {
  Mat4d m = Mat4d::Identity();
  m(2, 3) = z;
  return m;
}

TEST(Collision, ABoxOnAFloorAndSunkIntoIt) {
  const std::vector<Vec3f> points = floorPoints();
  const PointBoxIndex index(points, 0.05);
  const CollisionObject object(box(0.1f), 0.004, 0.02);
  EXPECT_EQ(pointsInside(index, points, object, lifted(0.002), 0.01, 1000000), 0u);
  // Sunk 3 cm: inside deeper than 1 cm are the points more than 1 cm from the sides, |x|, |y| < 0.09:
  // 18 x 18 of them (0.005 to 0.085 on each side of 0).
  EXPECT_EQ(pointsInside(index, points, object, lifted(-0.03), 0.01, 1000000), 324u);
  // Sunk only 5 mm, no point is 1 cm deep.
  EXPECT_EQ(pointsInside(index, points, object, lifted(-0.005), 0.01, 1000000), 0u);
  // Asked to stop after 5, it says 6: more than allowed, without counting the rest.
  EXPECT_EQ(pointsInside(index, points, object, lifted(-0.03), 0.01, 5), 6u);
  // Turned 45 degrees about +Z it is the same box for points that deep in the middle.
  Eigen::Affine3d turned = Eigen::Translation3d(0, 0, -0.03) * Eigen::AngleAxisd(M_PI / 4, Vec3d::UnitZ());
  const std::size_t n = pointsInside(index, points, object, turned.matrix(), 0.01, 1000000);
  EXPECT_GT(n, 300u);
  EXPECT_LT(n, 350u);
}

TEST(Collision, ThePredictionFilterRejectsExactlyTheCollidingMatches) {
  const std::vector<Vec3f> points = floorPoints();
  const Mesh query = box(0.05f);
  std::vector<AgglomeratedPair> pairs(2);
  pairs[0].name = "Place-sunk";
  pairs[0].category = "Place";
  pairs[0].orientations = 2;
  pairs[0].trainingPose = lifted(-0.03);  // every pose of this pair sinks 3 cm into the floor
  pairs[1].name = "Place-resting";
  pairs[1].category = "Place";
  pairs[1].orientations = 2;
  pairs[1].trainingPose = lifted(0.001);
  CollisionOptions options;
  const CollisionFilter filter(pairs, {&query, &query}, options);
  const std::vector<std::uint32_t> tests = {20100, 100};  // two floor points
  const std::vector<std::uint32_t> offsets = {0, 2};
  // Test point 0: every slot a match (0.9); test point 1: sunk slots at 0.5, below the floor 0.6.
  std::vector<float> scores = {0.9f, 0.9f, 0.9f, 0.9f, 0.5f, 0.65f, 0.9f, 0.9f};
  const PointBoxIndex index(points, 0.05);
  const CollisionCounts counts = filter.apply(index, points, tests, offsets, 4, 0.6f, 0.7f, scores);
  EXPECT_EQ(scores, (std::vector<float>{kCollides, kCollides, 0.9f, 0.9f, 0.5f, kCollides, 0.9f, 0.9f}));
  EXPECT_EQ(counts.tested, 7u);    // the rows at or above 0.6
  EXPECT_EQ(counts.rejected, 2u);  // the matches (>= 0.7) rejected; the 0.65 row was not a match
  EXPECT_EQ(counts.perCategory, (std::map<std::string, std::size_t>{{"Place", 2}}));
  EXPECT_TRUE(filter.collides(index, points, 0, 1, points[100]));
  EXPECT_FALSE(filter.collides(index, points, 1, 1, points[100]));
  options.depth = -1;
  EXPECT_THROW(CollisionFilter(pairs, {&query, &query}, options), Error);
}

}  // namespace
}  // namespace aff
