// The test-vector searches of every backend against brute force: the nearest scene point within the
// search ball, each answer handed to the sink once and in order, ties to the lowest index.
#include "stages/predict/test_vectors.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/stages/predict_fixtures.h"

namespace aff {
namespace {
using test::clutteredScene;

TEST(TestVectorSearch, EveryBackendAnswersTheBruteForceNearestInTheBall) {
  const std::vector<Vec3f> points = clutteredScene(3, 5000);
  const auto brute = makeTestVectorSearch(SearchBackend::BruteForce, points);
  const auto embree = makeTestVectorSearch(SearchBackend::Embree, points);
  const auto kdtree = makeTestVectorSearch(SearchBackend::KdTree, points);
  const auto delaunay = makeTestVectorSearch(SearchBackend::Delaunay, points);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-0.6f, 0.6f);
  std::vector<Vec3f> offsets(3000);
  for (auto& o : offsets) o = Vec3f(u(rng), u(rng), 0.5f * u(rng));
  std::size_t outside = 0;
  for (std::uint32_t self : {0u, 20100u, 39999u, 40000u + 17u, 44999u}) {
    const float radius = 0.35f;
    std::vector<std::uint32_t> a(offsets.size()), b(offsets.size()), c(offsets.size()), d(offsets.size());
    std::vector<Vec3f> at[4];
    for (auto& p : at) p.resize(offsets.size());
    brute->nearest(points[self], self, radius, offsets.data(), offsets.size(), a.data(), at[0].data());
    embree->nearest(points[self], self, radius, offsets.data(), offsets.size(), b.data(), at[1].data());
    kdtree->nearest(points[self], self, radius, offsets.data(), offsets.size(), c.data(), at[2].data());
    delaunay->nearest(points[self], self, radius, offsets.data(), offsets.size(), d.data(), at[3].data());
    for (std::size_t i = 0; i < offsets.size(); ++i) {
      const Vec3f q = points[self] + offsets[i];
      // Each backend hands back the position of the point it names, bit for bit.
      EXPECT_EQ(at[0][i], points[a[i]]);
      EXPECT_EQ(at[1][i], points[b[i]]);
      EXPECT_EQ(at[2][i], points[c[i]]);
      EXPECT_EQ(at[3][i], points[d[i]]);
      ASSERT_LE(squaredDistance(points[a[i]], points[self]), radius * radius);
      EXPECT_EQ(a[i], b[i]) << "query " << i;
      EXPECT_EQ(squaredDistance(points[a[i]], q), squaredDistance(points[d[i]], q)) << "query " << i;
      EXPECT_EQ(squaredDistance(points[a[i]], q), squaredDistance(points[c[i]], q)) << "query " << i;
      if ((q - points[self]).norm() > radius) ++outside;
    }
  }
  EXPECT_GT(outside, 1000u);  // many queries lie outside the ball, so the constraint is exercised
  // (The Delaunay walk may pick another of two points at exactly the same float distance when they
  // are not neighbours, as it does once here; its distances always equal brute force's.)
}

TEST(TestVectorSearch, EveryBackendHandsEachAnswerToTheSinkOnceAndInOrder) {
  // (That the answers are the nearest is the test above, through the array form.)
  const std::vector<Vec3f> points = clutteredScene(6, 2000);
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-0.4f, 0.4f);
  std::vector<Vec3f> offsets(500);
  for (auto& o : offsets) o = Vec3f(u(rng), u(rng), u(rng));
  struct Calls final : NearestSink {
    std::vector<std::size_t> order;
    std::vector<std::uint32_t> index;
    std::vector<Vec3f> position;
    void take(std::size_t i, std::uint32_t n, const Vec3f& p) override {
      order.push_back(i);
      index.push_back(n);
      position.push_back(p);
    }
  };
  for (const auto backend :
       {SearchBackend::BruteForce, SearchBackend::Embree, SearchBackend::Delaunay, SearchBackend::KdTree}) {
    const auto search = makeTestVectorSearch(backend, points);
    const std::uint32_t self = 777;
    Calls calls;
    search->search(points[self], self, 0.3f, offsets.data(), offsets.size(), calls);
    ASSERT_EQ(calls.order.size(), offsets.size());
    for (std::size_t i = 0; i < offsets.size(); ++i) {
      EXPECT_EQ(calls.order[i], i);
      EXPECT_EQ(calls.position[i], points[calls.index[i]]);
      EXPECT_LE(squaredDistance(points[calls.index[i]], points[self]), 0.3f * 0.3f);  // inside the ball
    }
  }
}

TEST(TestVectorSearch, EmbreeTiesGoToTheLowestIndex) {
  // Four points at the same distance from every query on the z axis; the test point is the last.
  const std::vector<Vec3f> points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, -2}};
  const auto embree = makeTestVectorSearch(SearchBackend::Embree, points);
  const std::vector<Vec3f> offsets = {{0, 0, 2}, {0, 0, 2.5f}, {0, 0, 3}};
  std::vector<std::uint32_t> out(3);
  std::vector<Vec3f> at(3);
  embree->nearest(points[4], 4, 10.f, offsets.data(), 3, out.data(), at.data());
  EXPECT_EQ(out, (std::vector<std::uint32_t>{0, 0, 0}));
}

}  // namespace
}  // namespace aff
