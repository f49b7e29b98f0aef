// The Embree nearest-neighbour index against brute force: every answer, on random and clustered
// point sets, with radius limits, ties and the empty set.
#include "pipeline/spatial/nn_index.h"
#include "pipeline/core/parallel.h"

#include <gtest/gtest.h>

#include <random>

namespace aff {
namespace {

NearestNeighbourIndex::Hit bruteForce(const std::vector<Vec3f>& points, const Vec3f& q, float maxRadius) {
  NearestNeighbourIndex::Hit best;
  float best2 = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float d2 = squaredDistance(points[i], q);
    if (d2 <= maxRadius * maxRadius && (d2 < best2 || (d2 == best2 && std::uint32_t(i) < best.index))) {
      best.found = true;
      best.index = std::uint32_t(i);
      best2 = d2;
    }
  }
  if (best.found) best.distance = (points[best.index] - q).norm();
  return best;
}

std::vector<Vec3f> randomPoints(std::size_t n, unsigned seed, float spread) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-spread, spread);
  std::vector<Vec3f> p;
  for (std::size_t i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng), u(rng) * 0.3f);
  return p;
}

TEST(NearestNeighbourIndex, EqualsBruteForceOnRandomPoints) {
  const auto points = randomPoints(20000, 1, 2.0f);
  const NearestNeighbourIndex index(points);
  const auto queries = randomPoints(2000, 2, 2.5f);
  std::vector<NearestNeighbourIndex::Hit> hits(queries.size());
  // Queries run in parallel, as prediction will run them.
  parallelFor(std::size_t(0), queries.size(), [&](std::size_t i) { hits[i] = index.nearest(queries[i]); });
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const auto want = bruteForce(points, queries[i], std::numeric_limits<float>::infinity());
    ASSERT_TRUE(hits[i].found);
    EXPECT_EQ(hits[i].index, want.index) << i;
    EXPECT_EQ(hits[i].distance, want.distance) << i;
  }
}

TEST(NearestNeighbourIndex, RadiusLimitAndClusters) {
  // Two tight clusters far apart: queries between them, with radii that exclude one or both.
  std::vector<Vec3f> points = randomPoints(500, 3, 0.01f);
  for (const auto& p : randomPoints(500, 4, 0.01f)) points.push_back(p + Vec3f(1, 0, 0));
  const NearestNeighbourIndex index(points);
  for (float x : {0.1f, 0.4f, 0.5f, 0.6f, 0.9f})
    for (float r : {0.05f, 0.45f, 0.55f, 2.0f}) {
      const Vec3f q(x, 0, 0);
      const auto got = index.nearest(q, r);
      const auto want = bruteForce(points, q, r);
      ASSERT_EQ(got.found, want.found) << x << " " << r;
      if (want.found) {
        EXPECT_EQ(got.index, want.index);
        EXPECT_EQ(got.distance, want.distance);
      }
    }
}

TEST(NearestNeighbourIndex, BallConstrainedQueriesEqualBruteForce) {
  const auto points = randomPoints(20000, 5, 2.0f);
  const NearestNeighbourIndex index(points);
  const auto queries = randomPoints(500, 6, 2.5f);
  const Vec3f centre(0.3f, -0.2f, 0.f);
  for (float ball : {0.f, 0.2f, 0.8f, 5.f})
    for (const auto& q : queries) {
      NearestNeighbourIndex::Hit want;
      float best2 = INFINITY;
      for (std::size_t i = 0; i < points.size(); ++i) {
        const float d2 = squaredDistance(points[i], q);
        if (squaredDistance(points[i], centre) <= ball * ball && d2 < best2)
          best2 = d2, want.found = true, want.index = i;
      }
      const auto got = index.nearestInBall(q, centre, ball);
      ASSERT_EQ(got.found, want.found) << ball;
      if (want.found) {
        EXPECT_EQ(got.index, want.index);
      }
    }
}

TEST(NearestNeighbourIndex, TiesGoToTheLowestIndexAndEmptyFindsNothing) {
  const std::vector<Vec3f> points = {Vec3f(1, 0, 0), Vec3f(-1, 0, 0), Vec3f(0, 1, 0), Vec3f(1, 0, 0)};
  const NearestNeighbourIndex index(points);
  const auto hit = index.nearest(Vec3f(0, 0, 0));
  EXPECT_TRUE(hit.found);
  EXPECT_EQ(hit.index, 0u);
  EXPECT_EQ(hit.distance, 1.0f);
  EXPECT_EQ(index.nearest(Vec3f(1, 0, 0)).index, 0u);  // duplicates: the first
  EXPECT_FALSE(NearestNeighbourIndex({}).nearest(Vec3f(0, 0, 0)).found);
}

}  // namespace
}  // namespace aff
