// Refinement of near misses: against a brute force that scores every scene point near every near
// miss in full, for agglomerated and single models; per-slot thresholds leave the scores that reach
// them bit for bit.
#include "stages/predict/refine.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <set>
#include <tuple>

#include "pipeline/core/error.h"
#include "pipeline/spatial/point_box_index.h"
#include "stages/agglomerate/agglomeration.h"
#include "tests/stages/predict_fixtures.h"

namespace aff {
namespace {
using test::clutteredScene;
using test::planeDescriptor;

// A slot under its own threshold gets -1, one reaching it its full score's bits, one above 1 is
// never scored: whatever the thresholds of the others.
TEST(Predictor, SlotThresholdsAbandonEachSlotOnItsOwn) {
  const std::vector<Vec3f> points = clutteredScene(21, 400);
  const std::vector<Descriptor> ds = {planeDescriptor("Place-a", 1, 4, 64), planeDescriptor("Place-b", 2, 4, 64)};
  const AgglomerationKey key = AgglomerationKey::Affordance;
  const PredictorModel m =
      compileAgglomerated(makeAgglomeratedDescriptor(ds, agglomerate(ds, 0.01, key), key), ScoreOptions{});
  ASSERT_EQ(m.slots, 8u);
  const auto search = makeTestVectorSearch(SearchBackend::Delaunay, points);
  ScoreScratch scratch;
  std::vector<float> full(m.slots), some(m.slots);
  std::size_t kept = 0, abandoned = 0;
  for (std::uint32_t self : {20100u, 5u, 12345u, 40000u + 3u, 40000u + 17u}) {
    scoreTestPoint(m, *search, points[self], self, scratch, full.data());
    // Pair a's slots at a threshold between its scores, b's never scored.
    const float middle =
        0.5f * (*std::min_element(full.begin(), full.begin() + 4) + *std::max_element(full.begin(), full.begin() + 4));
    const std::vector<float> thresholds = {middle, middle, middle, middle, 2.f, 2.f, 2.f, 2.f};
    scoreTestPoint(m, *search, points[self], self, scratch, some.data(), 0.f, thresholds.data());
    for (std::uint32_t s = 0; s < 4; ++s) {
      if (full[s] >= middle) {
        EXPECT_EQ(some[s], full[s]) << "slot " << s << " at " << self;
        ++kept;
      } else if (some[s] == -1.f) {
        ++abandoned;
      } else {
        EXPECT_EQ(some[s], full[s]) << "slot " << s << " at " << self;  // not provably below: scored in full
      }
    }
    for (std::uint32_t s = 4; s < 8; ++s) EXPECT_EQ(some[s], -1.f) << "slot " << s << " at " << self;
  }
  EXPECT_GT(kept, 0u);
  EXPECT_GT(abandoned, 0u);
}

struct Fixture {
  std::vector<Vec3f> points = clutteredScene(31, 600);
  std::vector<Descriptor> ds = {planeDescriptor("Fill-a", 3, 4, 64), planeDescriptor("Place-b", 4, 4, 64)};
};

// The brute force: every near miss of a refined pair (best orientation in [threshold - margin,
// threshold)), every scene point within the radius scored in full, the best at or above the
// threshold (ties to the lowest point, then orientation), each (pair, point, orientation) once, in
// (test point, pair) order.
std::vector<RefinedMatch> bruteForce(const std::vector<PredictorModel>& models, const std::vector<PairSlots>& where,
                                     const std::vector<bool>& refined, const std::vector<Vec3f>& points,
                                     const std::vector<std::uint32_t>& tests, const std::vector<float>& scores,
                                     std::uint32_t slots, float threshold, const RefineOptions& o) {
  const auto search = makeTestVectorSearch(SearchBackend::Embree, points);  // refinement's is the Delaunay walk
  ScoreScratch scratch;
  std::vector<RefinedMatch> out;
  std::set<std::tuple<std::uint32_t, std::uint32_t, int>> seen;
  for (std::uint32_t i = 0; i < tests.size(); ++i)
    for (std::uint32_t p = 0; p < where.size(); ++p) {
      if (!refined[p]) continue;
      const auto row0 = scores.begin() + std::ptrdiff_t(i * slots + 4 * p);
      const float best = *std::max_element(row0, row0 + 4);
      if (!(best >= threshold - float(o.margin) && best < threshold)) continue;
      const PredictorModel& m = models[where[p].model];
      std::vector<float> row(m.slots);
      std::optional<RefinedMatch> top;
      for (std::uint32_t k = 0; k < points.size(); ++k) {
        if ((points[k] - points[tests[i]]).norm() > float(o.radius)) continue;
        scoreTestPoint(m, *search, points[k], k, scratch, row.data());
        for (int r = 0; r < 4; ++r) {
          const float s = row[where[p].first + std::uint32_t(r)];
          if (s >= threshold && (!top || s > top->score)) top = RefinedMatch{i, k, p, r, s};
        }
      }
      if (top && seen.insert({p, top->point, top->orientation}).second) out.push_back(*top);
    }
  return out;
}

void expectRefinedAsTheBruteForce(const std::vector<PredictorModel>& models, const std::vector<PairSlots>& where,
                                  const std::vector<Vec3f>& points) {
  const std::uint32_t slots = 8;
  const std::vector<std::uint32_t> slotOffset = {0, 4};
  // Test points every 12 cm along a line across the floor and its clutter; their full scores.
  std::vector<std::uint32_t> tests;
  for (std::uint32_t i = 5; i < 200; i += 24) tests.push_back(i * 200 + 100);
  std::vector<float> scores(tests.size() * slots);
  const auto search = makeTestVectorSearch(SearchBackend::Delaunay, points);
  ScoreScratch scratch;
  std::vector<float> row;
  for (std::size_t i = 0; i < tests.size(); ++i)
    for (std::size_t p = 0; p < 2; ++p) {
      const PredictorModel& m = models[where[p].model];
      row.resize(m.slots);
      scoreTestPoint(m, *search, points[tests[i]], tests[i], scratch, row.data());
      std::copy_n(row.begin() + where[p].first, 4, scores.begin() + std::ptrdiff_t(i * slots + slotOffset[p]));
    }
  // A threshold that most test points miss by a little: the median of their best scores of pair 0.
  std::vector<float> best;
  for (std::size_t i = 0; i < tests.size(); ++i)
    best.push_back(
        *std::max_element(scores.begin() + std::ptrdiff_t(i * slots), scores.begin() + std::ptrdiff_t(i * slots + 4)));
  std::sort(best.begin(), best.end());
  const float threshold = best[best.size() / 2] + 1e-4f;
  RefineOptions o;
  o.margin = 0.2;
  o.radius = 0.03;
  const PointBoxIndex index(points, 0.05);
  // Pair 0 alone, and both: a seed's pairs are scored together where one model holds them.
  for (const std::vector<bool>& chosen : {std::vector<bool>{true, false}, std::vector<bool>{true, true}}) {
    const RefineResult got = refineNearMisses(
        {models, where, chosen, slotOffset, slots, *search, points, index, tests, scores, threshold, nullptr}, o);
    const std::vector<RefinedMatch> want =
        bruteForce(models, where, chosen, points, tests, scores, slots, threshold, o);
    ASSERT_FALSE(want.empty());
    EXPECT_GE(got.seeds, want.size());
    EXPECT_GT(got.scored, 50u);  // a 5 mm floor: about 110 points within 3 cm of each seed
    ASSERT_EQ(got.matches.size(), want.size());
    for (std::size_t k = 0; k < want.size(); ++k) {
      EXPECT_EQ(got.matches[k].seed, want[k].seed) << k;
      EXPECT_EQ(got.matches[k].point, want[k].point) << k;
      EXPECT_EQ(got.matches[k].pair, want[k].pair) << k;
      EXPECT_EQ(got.matches[k].orientation, want[k].orientation) << k;
      EXPECT_EQ(got.matches[k].score, want[k].score) << k;  // the same bits: the same scoring
      EXPECT_GE(got.matches[k].score, threshold);
      EXPECT_LE((points[got.matches[k].point] - points[tests[got.matches[k].seed]]).norm(), 0.03f);
    }
  }
  const std::vector<bool> refined = {true, false};
  // Nothing to refine: a pair not chosen, or no near miss.
  EXPECT_TRUE(
      refineNearMisses(
          {models, where, {false, false}, slotOffset, slots, *search, points, index, tests, scores, threshold, nullptr},
          o)
          .matches.empty());
  // At most refine_seeds near misses per pair: the highest.
  o.seeds = 1;
  std::uint32_t highest = 0;
  float top = -1;
  for (std::uint32_t i = 0; i < tests.size(); ++i) {
    const float b =
        *std::max_element(scores.begin() + std::ptrdiff_t(i * slots), scores.begin() + std::ptrdiff_t(i * slots + 4));
    if (b < threshold && b >= threshold - float(o.margin) && b > top) top = b, highest = i;
  }
  const RefineResult one = refineNearMisses(
      {models, where, refined, slotOffset, slots, *search, points, index, tests, scores, threshold, nullptr}, o);
  EXPECT_EQ(one.seeds, 1u);
  for (const RefinedMatch& m : one.matches) EXPECT_EQ(m.seed, highest);
  o.margin = 1e-9;
  EXPECT_EQ(
      refineNearMisses(
          {models, where, refined, slotOffset, slots, *search, points, index, tests, scores, threshold, nullptr}, o)
          .seeds,
      0u);
}

TEST(Refine, FindsTheBestPointNearEveryNearMissAsABruteForceDoesAgglomerated) {
  const Fixture f;
  const AgglomerationKey key = AgglomerationKey::Affordance;
  const std::vector<PredictorModel> models = {
      compileAgglomerated(makeAgglomeratedDescriptor(f.ds, agglomerate(f.ds, 0.01, key), key), ScoreOptions{})};
  expectRefinedAsTheBruteForce(models, {{0, 0, 4}, {0, 4, 4}}, f.points);
}

TEST(Refine, FindsTheBestPointNearEveryNearMissAsABruteForceDoesSingle) {
  const Fixture f;
  const std::vector<PredictorModel> models = {compileSingle(f.ds[0], ScoreOptions{}, 0.3f),
                                              compileSingle(f.ds[1], ScoreOptions{}, 0.3f)};
  expectRefinedAsTheBruteForce(models, {{0, 0, 4}, {1, 0, 4}}, f.points);
}

TEST(Refine, OptionsOutsideTheirRangesAreRefusedByName) {
  RefineOptions o;
  o.margin = 0;
  try {
    o.check();
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("refine options: refine_margin"), std::string::npos) << e.what();
  }
  o = RefineOptions{};
  o.radius = 2;
  EXPECT_THROW(o.check(), Error);
  o = RefineOptions{};
  o.seeds = 0;
  EXPECT_THROW(o.check(), Error);
  EXPECT_FLOAT_EQ(RefineOptions{}.from(0.7), 0.5f);
  EXPECT_EQ(RefineOptions{}.from(0.2), 0.f);
}

}  // namespace
}  // namespace aff
