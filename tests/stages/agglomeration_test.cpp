// Algorithm 1 against a brute-force reference: in every cell, per key, the kept keypoint is the one
// closest to the cell centre; centroids are means; counts and independence of input order.
#include "stages/agglomerate/agglomeration.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <fstream>
#include <map>
#include <random>
#include <set>

#include "pipeline/core/error.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/descriptor_io.h"
#include "tests/test_util.h"

namespace aff {
namespace {

Descriptor randomDescriptor(const std::string& name, unsigned seed, int orientations, std::uint32_t n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-0.1f, 0.1f);
  Descriptor d;
  d.pair = name;
  d.orientations = orientations;
  d.perOrientation = n;
  d.queryDiagonal = 0.3;
  for (std::uint32_t i = 0; i < std::uint32_t(orientations) * n; ++i)
    d.keypoints.push_back({Vec3f(u(rng), u(rng), u(rng)), Vec3f(0, 0, -u(rng)), 0.5f});
  return d;
}

TEST(Agglomeration, KeepsTheKeypointClosestToEachCellCentrePerKey) {
  const std::vector<Descriptor> ds = {randomDescriptor("a", 1, 8, 64), randomDescriptor("b", 2, 8, 64),
                                      randomDescriptor("c", 3, 8, 64)};
  const double e = 0.02;
  for (auto kind : {AgglomerationKey::Affordance, AgglomerationKey::AffordanceOrientation}) {
    const Agglomerated a = agglomerate(ds, e, kind);
    EXPECT_EQ(a.keypointsBefore, 3u * 8 * 64);
    // Brute force: group every keypoint by (cell, key) and find the closest to the cell centre.
    Vec3f lo = Vec3f::Constant(1e9f);
    for (const auto& d : ds)
      for (const auto& k : d.keypoints) lo = lo.cwiseMin(k.position);
    std::map<std::tuple<long, long, long, int>, std::pair<double, Vec3f>> best;
    for (int p = 0; p < 3; ++p)
      for (std::size_t i = 0; i < ds[p].keypoints.size(); ++i) {
        const Vec3f x = ds[p].keypoints[i].position;
        const long cx = long(std::floor((x.x() - lo.x()) / e)), cy = long(std::floor((x.y() - lo.y()) / e)),
                   cz = long(std::floor((x.z() - lo.z()) / e));
        const Vec3d centre = lo.cast<double>() + e * Vec3d(cx + 0.5, cy + 0.5, cz + 0.5);
        const int key = kind == AgglomerationKey::Affordance ? p : p * 100 + int(i / 64);
        const double d = (x.cast<double>() - centre).norm();
        auto [it, inserted] = best.emplace(std::make_tuple(cx, cy, cz, key), std::make_pair(d, x));
        if (!inserted && d < it->second.first) it->second = {d, x};
      }
    ASSERT_EQ(a.kept.size(), best.size());
    std::set<std::array<float, 3>> want, got;
    for (const auto& [k, v] : best) want.insert({v.second.x(), v.second.y(), v.second.z()});
    for (const auto& k : a.kept) got.insert({k.position.x(), k.position.y(), k.position.z()});
    EXPECT_EQ(got, want);
    // Centroids: the mean of their kept keypoints, one per non-empty cell.
    std::size_t total = 0;
    for (const auto& c : a.centroids) {
      Vec3d mean = Vec3d::Zero();
      for (std::uint32_t k = c.first; k < c.first + c.count; ++k) mean += a.kept[k].position.cast<double>();
      EXPECT_LT((mean / c.count - c.position.cast<double>()).norm(), 1e-6);
      total += c.count;
    }
    EXPECT_EQ(total, a.kept.size());
  }
  EXPECT_GT(agglomerate(ds, e, AgglomerationKey::AffordanceOrientation).kept.size(),
            agglomerate(ds, e, AgglomerationKey::Affordance).kept.size());
  EXPECT_LT(agglomerate(ds, 0.05, AgglomerationKey::Affordance).centroids.size(),
            agglomerate(ds, 0.01, AgglomerationKey::Affordance).centroids.size());
}

TEST(Agglomeration, IndependentOfKeypointOrderAndChecksItsInput) {
  std::vector<Descriptor> ds = {randomDescriptor("a", 4, 1, 300), randomDescriptor("b", 5, 1, 300)};
  const Agglomerated a = agglomerate(ds, 0.02, AgglomerationKey::Affordance);
  std::reverse(ds[0].keypoints.begin(), ds[0].keypoints.end());
  const Agglomerated b = agglomerate(ds, 0.02, AgglomerationKey::Affordance);
  ASSERT_EQ(a.kept.size(), b.kept.size());
  for (std::size_t i = 0; i < a.kept.size(); ++i) EXPECT_EQ(a.kept[i].position, b.kept[i].position);
  EXPECT_THROW(agglomerate(ds, 0.0, AgglomerationKey::Affordance), Error);
  ds[1].keypoints.clear();
  EXPECT_THROW(agglomerate(ds, 0.01, AgglomerationKey::Affordance), Error);
}

}  // namespace
}  // namespace aff

namespace aff {
namespace {

TEST(Agglomeration, NormalisersAndFileRoundTrip) {
  const std::vector<Descriptor> ds = {randomDescriptor("Place-a", 6, 8, 32), randomDescriptor("Hang-b", 7, 8, 32)};
  const auto d =
      makeAgglomeratedDescriptor(ds, agglomerate(ds, 0.01, AgglomerationKey::Affordance), AgglomerationKey::Affordance);
  // Normalisers: the kept keypoints' weights per (pair, orientation).
  double sum = 0;
  for (const auto& p : d.pairs)
    for (double x : p.normalisers) sum += x;
  EXPECT_NEAR(sum, 0.5 * double(d.grid.kept.size()), 1e-9);
  // What agglomeration makes passes the reader's checks (normalisers included) and writes back the
  // same bytes; every field's round trip is tests/io/descriptor_io_test.cpp's.
  test::TempDir dir;
  writeAgglomerated(dir / "a.bin", d);
  const auto back = readAgglomerated(dir / "a.bin");
  EXPECT_EQ(back.key, "affordance");
  EXPECT_EQ(back.grid.keypointsBefore, 2u * 8 * 32);
  writeAgglomerated(dir / "b.bin", back);
  EXPECT_EQ(readFile(dir / "b.bin"), readFile(dir / "a.bin"));
}

}  // namespace
}  // namespace aff
