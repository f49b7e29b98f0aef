// The Delaunay-walk nearest-neighbour index against brute force: random points from any start,
// lattices (every query a tie), duplicates, coplanar and collinear sets, a single point.
#include "pipeline/spatial/delaunay_walk.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace aff {
namespace {

std::uint32_t bruteForce(const std::vector<Vec3f>& points, const Vec3f& q) {
  float best = INFINITY;
  std::uint32_t arg = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float d2 = squaredDistance(points[i], q);
    if (d2 < best) best = d2, arg = std::uint32_t(i);
  }
  return arg;
}

void expectBruteForce(const std::vector<Vec3f>& points, const std::vector<Vec3f>& queries, bool indices = true) {
  const DelaunayWalkIndex index(points);
  std::mt19937 rng(3);
  std::uint32_t start = 0;
  DelaunayWalkIndex::Cursor cursor = index.cursor(0);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    // Alternate warm starts (the previous answer) with random ones, far from the answer; every
    // other query walks from the cursor the previous walk left on its answer.
    if (i % 3 == 0) start = std::uint32_t(rng() % points.size()), cursor = index.cursor(start);
    Vec3f at;
    const std::uint32_t got = i % 2 ? index.nearest(queries[i], cursor, &at) : index.nearest(queries[i], start, &at),
                        want = bruteForce(points, queries[i]);
    if (i % 2 == 0) cursor = index.cursor(got);
    ASSERT_EQ(cursor.block, index.cursor(got).block) << "query " << i;  // the walk left it on its answer
    ASSERT_EQ(at, points[got]) << "query " << i;                        // the position handed back is the answer's
    // The distance always; the index too, but for float coincidences of two points that are not
    // Delaunay neighbours (lattice ties are real ties, and are neighbours).
    ASSERT_EQ(squaredDistance(points[got], queries[i]), squaredDistance(points[want], queries[i])) << "query " << i;
    if (indices) {
      ASSERT_EQ(got, want) << "query " << i;
    }
    start = got;
  }
}

std::vector<Vec3f> uniform(std::size_t n, unsigned seed, float lo, float hi) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(lo, hi);
  std::vector<Vec3f> p;
  for (std::size_t i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng), u(rng));
  return p;
}

TEST(DelaunayWalk, RandomPointsAndQueriesInsideAndOutside) {
  expectBruteForce(uniform(20000, 1, 0.f, 1.f), uniform(3000, 2, -0.5f, 1.5f));
}

TEST(DelaunayWalk, LatticeTiesGoToTheLowestIndex) {
  // A 2 cm lattice on two planes (a floor and a wall), queried at lattice midpoints and cell
  // centres, where 2, 4 or 8 points are equally near.
  std::vector<Vec3f> points;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) {
      points.emplace_back(0.02f * float(i), 0.02f * float(j), 0.f);
      points.emplace_back(0.f, 0.02f * float(i), 0.02f * float(j) + 0.02f);
    }
  std::vector<Vec3f> queries;
  for (int i = 0; i < 29; ++i)
    for (int j = 0; j < 29; ++j) {
      queries.emplace_back(0.02f * float(i) + 0.01f, 0.02f * float(j) + 0.01f, 0.f);
      queries.emplace_back(0.02f * float(i) + 0.01f, 0.02f * float(j), 0.05f);
    }
  expectBruteForce(points, queries);
}

TEST(DelaunayWalk, DuplicatesCoplanarCollinearAndSinglePoints) {
  std::vector<Vec3f> points = uniform(500, 4, 0.f, 1.f);
  for (std::size_t i = 0; i < 100; ++i) points.push_back(points[i * 3]);  // later duplicates
  expectBruteForce(points, uniform(500, 5, 0.f, 1.f));
  std::vector<Vec3f> plane, line;
  for (const auto& p : uniform(400, 6, 0.f, 1.f))
    plane.emplace_back(p.x(), p.y(), 0.5f), line.emplace_back(p.x(), 0.f, 0.f);
  expectBruteForce(plane, uniform(300, 7, -1.f, 2.f));
  // Far from a dense line, float distances form plateaus of equal values around the nearest point.
  expectBruteForce(line, uniform(300, 8, -1.f, 2.f), false);
  expectBruteForce({Vec3f(1, 2, 3)}, uniform(10, 9, 0.f, 1.f));
  expectBruteForce({Vec3f(1, 2, 3), Vec3f(1, 2, 3)}, uniform(10, 9, 0.f, 1.f));
}

}  // namespace
}  // namespace aff

namespace aff {
namespace {

// Queries whose distances overflow or are not numbers end at once (before: the walk explored the whole
// graph as one plateau, again and again), with an index of the points.
TEST(DelaunayWalk, NonFiniteAndHugeQueriesTerminate) {
  std::vector<Vec3f> points;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  for (int i = 0; i < 20000; ++i) points.emplace_back(u(rng), u(rng), u(rng));
  const DelaunayWalkIndex index(points);
  DelaunayWalkIndex::Cursor cursor = index.cursor(0);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  for (const Vec3f& q : {Vec3f(nan, 0.5f, 0.5f), Vec3f(inf, 0, 0), Vec3f(1e30f, -1e30f, 1e30f), Vec3f(0, 0, -inf)})
    EXPECT_LT(index.nearest(q, cursor, nullptr), points.size());
  // And the walk still answers exactly afterwards.
  const Vec3f q(0.25f, 0.5f, 0.75f);
  std::uint32_t brute = 0;
  for (std::uint32_t i = 1; i < points.size(); ++i)
    if (squaredDistance(points[i], q) < squaredDistance(points[brute], q)) brute = i;
  EXPECT_EQ(index.nearest(q, cursor, nullptr), brute);
}

}  // namespace
}  // namespace aff
