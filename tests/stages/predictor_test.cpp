// Scoring (paper III-C): the scores against a plain reference written from the formulas, the
// threshold's abandoning leaving surviving scores bit for bit, the single baseline, analytic cases (a
// descriptor of the space above a plane scores 1 on a floor and low on a wall), poses and test-point
// draws.
#include "stages/predict/predictor.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <set>

#include "pipeline/core/error.h"
#include "stages/agglomerate/agglomeration.h"
#include "tests/stages/predict_fixtures.h"

namespace aff {
namespace {
using test::clutteredScene;
using test::planeDescriptor;
using test::referenceScores;

TEST(Predictor, ScoresEqualThePlainReference) {
  const std::vector<Vec3f> points = clutteredScene(7, 300);
  const std::vector<Descriptor> ds = {planeDescriptor("Place-a", 1, 8, 96), planeDescriptor("Place-b", 2, 8, 96),
                                      planeDescriptor("Place-c", 3, 4, 64)};
  for (auto key : {AgglomerationKey::Affordance, AgglomerationKey::AffordanceOrientation})
    for (auto kernel : {ScoreKernel::Authors, ScoreKernel::Paper}) {
      const AgglomeratedDescriptor d = makeAgglomeratedDescriptor(ds, agglomerate(ds, 0.01, key), key);
      ScoreOptions o;
      o.kernel = kernel;
      o.paperMinSigma = 0.05;
      const PredictorModel m = compileAgglomerated(d, o);
      EXPECT_FLOAT_EQ(m.searchRadius, 0.3f);
      ASSERT_EQ(m.slots, 20u);
      const auto search = makeTestVectorSearch(SearchBackend::Embree, points);
      ScoreScratch scratch;
      std::vector<float> scores(m.slots);
      double highest = 0, lowest = 1;
      for (std::uint32_t self : {20100u, 5u, 40000u + 3u, 40000u + 234u}) {
        ASSERT_LT(self, points.size());
        scoreTestPoint(m, *search, points[self], self, scratch, scores.data());
        const auto ref = referenceScores(d, points, self, m.searchRadius, kernel, 0.05);
        for (std::uint32_t s = 0; s < m.slots; ++s) {
          EXPECT_NEAR(scores[s], ref[s], 1e-5) << "slot " << s << " at point " << self;
          highest = std::max(highest, ref[s]);
          lowest = std::min(lowest, ref[s]);
        }
      }
      // Covers high and low scores alike (the printed kernel scores lower: its narrowest windows, the
      // smallest weights, count the most).
      EXPECT_GT(highest, kernel == ScoreKernel::Authors ? 0.6 : 0.15);
      EXPECT_LT(lowest, 0.5);
    }
}

// With a threshold, a slot gets -1 only where its full score is below the threshold, and every
// other slot gets the very bits it gets without one; for agglomerated and single models, on both
// exact backends, over floor points (high scores) and clutter points (low ones).
TEST(Predictor, AThresholdAbandonsOnlySlotsBelowItAndLeavesTheOthersBitForBit) {
  const std::vector<Vec3f> points = clutteredScene(11, 400);
  const std::vector<Descriptor> ds = {planeDescriptor("Place-a", 1, 8, 96), planeDescriptor("Place-b", 2, 8, 96),
                                      planeDescriptor("Place-c", 3, 4, 64)};
  const AgglomerationKey key = AgglomerationKey::Affordance;
  const std::vector<PredictorModel> models = {
      compileAgglomerated(makeAgglomeratedDescriptor(ds, agglomerate(ds, 0.01, key), key), ScoreOptions{}),
      compileSingle(ds[1], ScoreOptions{})};
  std::vector<std::uint32_t> tests;
  for (std::uint32_t i = 0; i < 40; ++i) tests.push_back(i * 997 % 40000), tests.push_back(40000 + i * 7);
  for (const auto backend : {SearchBackend::Delaunay, SearchBackend::Embree}) {
    const auto inner = makeTestVectorSearch(backend, points);
    for (const PredictorModel& m : models) {
      ScoreScratch scratch;
      std::vector<float> all(tests.size() * m.slots), some(m.slots);
      for (std::size_t i = 0; i < tests.size(); ++i)
        scoreTestPoint(m, *inner, points[tests[i]], tests[i], scratch, all.data() + i * m.slots);
      const float highest = *std::max_element(all.begin(), all.end());
      ASSERT_GT(highest, 0.5f);
      // Up to the highest score, so that at every threshold some slot reaches it.
      for (const float threshold : {0.5f * highest, 0.8f * highest, highest}) {
        std::size_t kept = 0, abandoned = 0, searched = 0;
        for (std::size_t i = 0; i < tests.size(); ++i) {
          CountingSearch counting(*inner);
          scoreTestPoint(m, counting, points[tests[i]], tests[i], scratch, some.data(), threshold);
          searched += counting.queries();
          for (std::uint32_t s = 0; s < m.slots; ++s) {
            const float full = all[i * m.slots + s];
            if (some[s] == -1.f) {
              EXPECT_LT(full, threshold) << "slot " << s << " at point " << tests[i];
              ++abandoned;
            } else {
              EXPECT_EQ(some[s], full) << "slot " << s << " at point " << tests[i];
              kept += full >= threshold;
            }
          }
        }
        EXPECT_GT(kept, 0u) << "threshold " << threshold;
        EXPECT_GT(abandoned, 0u) << "threshold " << threshold;
        if (threshold == highest) {
          EXPECT_LT(searched, tests.size() * m.centroids.size() * 9 / 10);
        }
      }
      // At each test point's own best score, with no margin at all, the best slot survives.
      for (std::size_t i = 0; i < tests.size(); ++i) {
        const float* full = all.data() + i * m.slots;
        const std::size_t best = std::size_t(std::max_element(full, full + m.slots) - full);
        scoreTestPoint(m, *inner, points[tests[i]], tests[i], scratch, some.data(), full[best]);
        EXPECT_EQ(some[best], full[best]) << "at point " << tests[i];
      }
    }
  }
}

// Threshold 1: only a perfect score survives, and a slot that can never score is abandoned from
// the start.
TEST(Predictor, AThresholdOfOneAndEmptySlotsAreAbandonedSafely) {
  const std::vector<Vec3f> points = clutteredScene(12, 100);
  PredictorModel m = compileSingle(planeDescriptor("Place-a", 5, 4, 32), ScoreOptions{});
  m.normaliser[2] = 0;  // as if every keypoint of orientation 2 had weight 0
  const auto search = makeTestVectorSearch(SearchBackend::Delaunay, points);
  ScoreScratch scratch;
  std::vector<float> scores(m.slots);
  scoreTestPoint(m, *search, points[20100], 20100, scratch, scores.data(), 1.f);
  for (std::uint32_t s = 0; s < m.slots; ++s) EXPECT_EQ(scores[s], -1.f) << "slot " << s;
  scoreTestPoint(m, *search, points[20100], 20100, scratch, scores.data());
  EXPECT_EQ(scores[2], 0.f);
  EXPECT_GT(scores[0], 0.5f);
}

TEST(Predictor, SingleModeScoresEachPairFromItsOwnKeypoints) {
  const std::vector<Vec3f> points = clutteredScene(9, 2000);
  const Descriptor d = planeDescriptor("Place-a", 4, 8, 64);
  // The single model equals an "agglomeration" that keeps every keypoint in its own cell.
  AgglomeratedDescriptor one;
  one.pairs = {pairInfoOf(d)};
  for (std::size_t k = 0; k < d.keypoints.size(); ++k) {
    one.grid.centroids.push_back({d.keypoints[k].position, std::uint32_t(k), 1});
    one.grid.kept.push_back(
        {0, std::uint16_t(k / 64), d.keypoints[k].position, d.keypoints[k].provenance, d.keypoints[k].weight});
  }
  const PredictorModel m = compileSingle(d, ScoreOptions{});
  const auto search = makeTestVectorSearch(SearchBackend::BruteForce, points);
  ScoreScratch scratch;
  std::vector<float> scores(m.slots);
  scoreTestPoint(m, *search, points[30303], 30303, scratch, scores.data());
  const auto ref = referenceScores(one, points, 30303, m.searchRadius, ScoreKernel::Authors, 0.05);
  for (std::uint32_t s = 0; s < 8; ++s) EXPECT_NEAR(scores[s], ref[s], 1e-5);
}

TEST(Predictor, AgglomeratingInCellsTooSmallToMergeAnythingScoresAsTheSingleBaseline) {
  // Keyed by pair and orientation, at 0.5 mm no two keypoints share a cell: every centroid is one
  // keypoint, and the agglomerated model must score what each pair's own model scores.
  const std::vector<Vec3f> points = clutteredScene(13, 3000);
  const std::vector<Descriptor> ds = {planeDescriptor("Place-a", 5, 8, 64), planeDescriptor("Place-b", 6, 4, 96)};
  const AgglomerationKey key = AgglomerationKey::AffordanceOrientation;
  const Agglomerated grid = agglomerate(ds, 0.0005, key);
  std::size_t keypoints = 0;
  for (const auto& d : ds) keypoints += d.keypoints.size();
  ASSERT_EQ(grid.centroids.size(), keypoints);
  const PredictorModel agglomerated = compileAgglomerated(makeAgglomeratedDescriptor(ds, grid, key), ScoreOptions{});
  const auto search = makeTestVectorSearch(SearchBackend::Delaunay, points);
  ScoreScratch scratch;
  float best = 0;
  for (const std::uint32_t self : {20100u, 30303u, 40000u, 40500u}) {
    std::vector<float> all(agglomerated.slots);
    scoreTestPoint(agglomerated, *search, points[self], self, scratch, all.data());
    std::uint32_t offset = 0;
    for (const auto& d : ds) {
      const PredictorModel single = compileSingle(d, ScoreOptions{}, agglomerated.searchRadius);
      std::vector<float> own(single.slots);
      scoreTestPoint(single, *search, points[self], self, scratch, own.data());
      for (std::uint32_t s = 0; s < single.slots; ++s)
        EXPECT_NEAR(all[offset + s], own[s], 1e-5) << d.pair << " slot " << s << " at " << self;
      for (const float v : own) best = std::max(best, v);
      offset += single.slots;
    }
    EXPECT_EQ(offset, agglomerated.slots);
  }
  EXPECT_GT(best, 0.3f);  // the cluttered floor still half affords placing: not a comparison of zeros
}

// The paper's normaliser: each slot's sum over all of its pair's trained keypoints (authors' kernel:
// their weights), so a slot that lost keypoints to agglomeration scores its kept-normalised score
// times kept weight / trained weight; with a threshold, the survivors keep those bits and the others
// are exactly those below it; where nothing was dropped, both normalisers agree.
TEST(Predictor, TheTrainedNormaliserDividesByEveryTrainedKeypoint) {
  const std::vector<Vec3f> points = clutteredScene(7, 300);
  const std::vector<Descriptor> ds = {planeDescriptor("Place-a", 1, 8, 96), planeDescriptor("Place-b", 2, 8, 96)};
  const AgglomerationKey key = AgglomerationKey::Affordance;
  const AgglomeratedDescriptor d = makeAgglomeratedDescriptor(ds, agglomerate(ds, 0.02, key), key);
  ASSERT_LT(d.grid.kept.size(), d.grid.keypointsBefore);  // agglomeration dropped some
  ScoreOptions trainedOptions;
  trainedOptions.normaliser = ScoreNormaliser::Trained;
  const PredictorModel kept = compileAgglomerated(d, ScoreOptions{});
  const PredictorModel trained = compileAgglomerated(d, trainedOptions);
  const auto search = makeTestVectorSearch(SearchBackend::Delaunay, points);
  ScoreScratch scratch;
  std::vector<float> a(kept.slots), b(kept.slots), pruned(kept.slots);
  std::size_t below = 0, above = 0;
  for (std::uint32_t p = 0; p < 2; ++p)
    for (std::uint32_t o = 0; o < 8; ++o) {
      double all = 0;
      for (std::uint32_t k = 0; k < 96; ++k) all += ds[p].keypoints[o * 96 + k].weight;
      EXPECT_NEAR(trained.divisor[p * 8 + o], all, 1e-9);
      EXPECT_LT(trained.normaliser[p * 8 + o], all);
    }
  float highest = 0;
  for (const std::uint32_t self : {20100u, 5u, 40003u, 40234u}) {
    scoreTestPoint(trained, *search, points[self], self, scratch, b.data());
    highest = std::max(highest, *std::max_element(b.begin(), b.end()));
  }
  const float threshold = 0.9f * highest;
  for (const std::uint32_t self : {20100u, 5u, 40003u, 40234u}) {
    scoreTestPoint(kept, *search, points[self], self, scratch, a.data());
    scoreTestPoint(trained, *search, points[self], self, scratch, b.data());
    scoreTestPoint(trained, *search, points[self], self, scratch, pruned.data(), threshold);
    for (std::uint32_t s = 0; s < kept.slots; ++s) {
      EXPECT_NEAR(b[s], a[s] * kept.normaliser[s] / trained.divisor[s], 1e-6) << "slot " << s;
      EXPECT_LT(b[s], a[s] + 1e-7f);
      if (b[s] >= threshold) {
        EXPECT_EQ(pruned[s], b[s]);
        ++above;
      } else {
        EXPECT_EQ(pruned[s], -1.f);
        ++below;
      }
    }
  }
  EXPECT_GT(above, 0u);
  EXPECT_GT(below, 0u);
  // At 0.5 mm, keyed by orientation, every keypoint is kept: the two normalisers give the same scores.
  const AgglomerationKey each = AgglomerationKey::AffordanceOrientation;
  const AgglomeratedDescriptor full = makeAgglomeratedDescriptor(ds, agglomerate(ds, 0.0005, each), each);
  ASSERT_EQ(full.grid.kept.size(), full.grid.keypointsBefore);
  const PredictorModel k2 = compileAgglomerated(full, ScoreOptions{}), t2 = compileAgglomerated(full, trainedOptions);
  scoreTestPoint(k2, *search, points[20100], 20100, scratch, a.data());
  scoreTestPoint(t2, *search, points[20100], 20100, scratch, b.data());
  for (std::uint32_t s = 0; s < k2.slots; ++s) EXPECT_NEAR(a[s], b[s], 1e-6) << "slot " << s;
}

// A centroid holding more keypoints than one scoring block (2048), between two small ones: the
// blocked, vectorised kernel must still give every slot its terms, as a direct sum does.
TEST(Predictor, CentroidsLargerThanAScoringBlockScoreAsADirectSum) {
  PredictorModel m;
  m.slots = 5;
  m.normaliser.assign(m.slots, 0.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-0.2f, 0.2f);
  const std::uint32_t sizes[] = {3, 5000, 7};
  for (const std::uint32_t size : sizes) {
    m.centroids.emplace_back(u(rng), u(rng), u(rng));
    m.begin.push_back(std::uint32_t(m.kept.size()));
    for (std::uint32_t k = 0; k < size; ++k) {
      const Vec3f p(u(rng), u(rng), u(rng) - 0.25f);
      const float w = 0.5f + u(rng);
      m.normaliser[k % m.slots] += w;
      m.kept.push_back({p, float(1.0 / (2 * 0.16 * (1 + w) * (1 + w)) / p.squaredNorm()), w, k % m.slots,
                        m.normaliser[k % m.slots]});
      m.slot.push_back(k % m.slots);
    }
  }
  m.begin.push_back(std::uint32_t(m.kept.size()));
  m.divisor = m.normaliser;
  m.searchRadius = 1;
  const std::vector<Vec3f> points = clutteredScene(4, 400);
  const auto search = makeTestVectorSearch(SearchBackend::BruteForce, points);
  const std::uint32_t self = 123;
  ScoreScratch scratch;
  std::vector<float> scores(m.slots);
  scoreTestPoint(m, *search, points[self], self, scratch, scores.data());
  std::vector<std::uint32_t> nearest(m.centroids.size());
  std::vector<Vec3f> at(m.centroids.size());
  search->nearest(points[self], self, m.searchRadius, m.centroids.data(), m.centroids.size(), nearest.data(),
                  at.data());
  std::vector<double> sums(m.slots, 0.0);
  for (std::size_t j = 0; j < m.centroids.size(); ++j) {
    const Vec3d v = (points[nearest[j]] - points[self] - m.centroids[j]).cast<double>();
    for (std::uint32_t k = m.begin[j]; k < m.begin[j + 1]; ++k)
      sums[m.slot[k]] += m.kept[k].coefficient *
                         std::exp(-double(m.kept[k].rate) * (v - m.kept[k].provenance.cast<double>()).squaredNorm());
  }
  double highest = 0;
  for (std::uint32_t s = 0; s < m.slots; ++s) {
    EXPECT_NEAR(scores[s], sums[s] / m.normaliser[s], 1e-5) << "slot " << s;
    highest = std::max(highest, sums[s] / m.normaliser[s]);
  }
  EXPECT_GT(highest, 0.01);  // the terms are not all underflowing to zero
}

// Keypoints on a 1 cm lattice above the reference point with provenance straight down: on a floor
// sampled on the same lattice every test vector equals its provenance vector (score 1); on a wall
// the vectors point sideways and nothing reaches the threshold.
TEST(Predictor, AnalyticFloorAndWall) {
  Descriptor d;
  d.pair = "Place-slab";
  d.category = "Place";
  d.queryDiagonal = 0.4;
  d.orientations = 4;  // quarter turns keep the lattice
  d.perOrientation = 0;
  std::vector<Keypoint> base;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j) {
      const float h = 0.01f * float(1 + (i + j + 20) % 6);
      base.push_back({Vec3f(0.01f * float(i), 0.01f * float(j), h), Vec3f(0, 0, -h), 1.f - h / 0.07f});
    }
  d.perOrientation = std::uint32_t(base.size());
  for (int o = 0; o < 4; ++o) {
    const Eigen::Matrix3f r = Eigen::AngleAxisf(float(M_PI / 2 * o), Vec3f::UnitZ()).toRotationMatrix();
    for (const auto& k : base) d.keypoints.push_back({r * k.position, r * k.provenance, k.weight});
  }
  std::vector<Vec3f> floor, wall;
  for (int i = 0; i < 101; ++i)
    for (int j = 0; j < 101; ++j) {
      floor.emplace_back(0.01f * float(i), 0.01f * float(j), 0.f);
      wall.emplace_back(0.f, 0.01f * float(i), 0.01f * float(j));
    }
  const PredictorModel m = compileSingle(d, ScoreOptions{});
  std::vector<float> scores(4);
  ScoreScratch scratch;
  const std::uint32_t centre = 50 * 101 + 50;
  scoreTestPoint(m, *makeTestVectorSearch(SearchBackend::Embree, floor), floor[centre], centre, scratch, scores.data());
  for (float s : scores) EXPECT_NEAR(s, 1.0, 1e-4);
  scoreTestPoint(m, *makeTestVectorSearch(SearchBackend::Embree, wall), wall[centre], centre, scratch, scores.data());
  for (float s : scores) EXPECT_LT(s, 0.5);
}

TEST(Predictor, PoseMovesTheTrainedQueryToTheTestPoint) {
  AgglomeratedPair pair;
  pair.orientations = 8;
  pair.reference = Vec3f(0.2f, -0.1f, 0.75f);
  Eigen::Affine3d training = Eigen::Translation3d(0.3, 0.1, 0.8) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ());
  pair.trainingPose = training.matrix();
  const Vec3f t(2.f, 3.f, 0.5f);
  const Eigen::Vector4d x(0.01, 0.02, 0.03, 1.0);  // a point of the query object, in its own frame
  for (int o : {0, 3, 7}) {
    const Mat4d pose = predictedPose(pair, o, t);
    const Eigen::Vector3d trained = (pair.trainingPose * x).head<3>();
    const Eigen::Vector3d expected = t.cast<double>() + Eigen::AngleAxisd(2 * M_PI * o / 8, Eigen::Vector3d::UnitZ()) *
                                                            (trained - pair.reference.cast<double>());
    EXPECT_LT(((pose * x).head<3>() - expected).norm(), 1e-12);
    const Eigen::Matrix3d rotation = pose.topLeftCorner<3, 3>();
    EXPECT_NEAR(rotation.determinant(), 1.0, 1e-12);
  }
  // The reference point lands on the test point.
  pair.trainingPose.setIdentity();
  const Mat4d pose = predictedPose(pair, 2, t);
  const Eigen::Vector4d r(0.2, -0.1, 0.75, 1.0);
  EXPECT_LT(((pose * r).head<3>() - t.cast<double>()).norm(), 1e-6);
}

TEST(Predictor, TestPointsAreDistinctSortedAndSeeded) {
  const auto a = selectTestPoints(1000, 100, 42);
  EXPECT_EQ(a, selectTestPoints(1000, 100, 42));
  EXPECT_NE(a, selectTestPoints(1000, 100, 43));
  EXPECT_EQ(std::set<std::uint32_t>(a.begin(), a.end()).size(), 100u);
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
  EXPECT_LT(a.back(), 1000u);
  EXPECT_EQ(selectTestPoints(5, 10, 1).size(), 5u);
  EXPECT_TRUE(selectTestPoints(0, 10, 1).empty());
}

TEST(Predictor, TestPointsAreScoredInSpaceFillingOrder) {
  // Points along a line, indexed in a shuffled order: the scoring order walks the line.
  std::vector<Vec3f> points;
  for (int i = 0; i < 64; ++i) points.emplace_back(float((i * 37) % 64) * 0.1f, 0.f, 0.f);
  const std::vector<std::uint32_t> tests = {3, 10, 11, 20, 33, 40, 41, 63};
  const std::vector<std::uint32_t> order = spatialOrder(points, tests);
  ASSERT_EQ(order.size(), tests.size());
  EXPECT_EQ(std::set<std::uint32_t>(order.begin(), order.end()).size(), tests.size());
  for (std::size_t k = 1; k < order.size(); ++k)
    EXPECT_LT(points[tests[order[k - 1]]].x(), points[tests[order[k]]].x()) << k;
  // Equal positions keep their order in `tests`; no test points, no order.
  EXPECT_EQ(spatialOrder(std::vector<Vec3f>(5, Vec3f(1, 2, 3)), {0, 2, 4}), (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_TRUE(spatialOrder(points, {}).empty());
}

TEST(Predictor, RejectsEmptyDescriptors) {
  AgglomeratedDescriptor empty;
  try {
    compileAgglomerated(empty, ScoreOptions{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "the agglomerated descriptor has no centroids");
  }
}

}  // namespace
}  // namespace aff

namespace aff {
namespace {

TEST(Predictor, ScoreOptionsOutsideTheStageRangesAreRefusedByName) {
  ScoreOptions o;
  EXPECT_NO_THROW(o.check());
  o.radiusScale = 20;
  try {
    compileSingle(planeDescriptor("Place-a", 5, 2, 16), o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "score options: search_radius_scale: 20 is out of range (allowed: a number > 0 and <= 10)");
  }
  o = ScoreOptions{};
  o.singleOrderCell = 0;
  EXPECT_THROW(o.check(), Error);
}

}  // namespace
}  // namespace aff

namespace aff {
namespace {

// A keypoint whose scene point (centroid plus provenance) lies beyond the search region can never
// match; searchReachOf measures the share of each pair's keypoint mass that does.
TEST(Predictor, SearchReachCountsTheKeypointMassBeyondTheSearchRegion) {
  Descriptor d;
  d.pair = "Fill-thing";
  d.category = "Fill";
  d.query = "thing";
  d.queryDiagonal = 0.6;  // search radius 0.3 at the default scale 0.5
  d.orientations = 2;
  d.perOrientation = 3;
  for (int o = 0; o < 2; ++o) {
    const float s = o == 0 ? 1.f : -1.f;  // the second orientation turned half way round
    d.keypoints.push_back({Vec3f(0, 0, 0.05f), Vec3f(0, 0, -0.05f), 0.5f});       // reaches 0
    d.keypoints.push_back({Vec3f(s * 0.1f, 0, 0.1f), Vec3f(0, 0, 0.1f), 0.25f});  // reaches 0.224
    d.keypoints.push_back({Vec3f(0, 0, 0.4f), Vec3f(0, 0, 0.1f), 0.25f});         // reaches 0.5: beyond
  }
  const PredictorModel m = compileSingle(d, ScoreOptions{});
  ASSERT_FLOAT_EQ(m.searchRadius, 0.3f);
  const std::vector<SearchReach> reach = searchReachOf(m);
  ASSERT_EQ(reach.size(), 1u);
  EXPECT_EQ(reach[0].pair, "Fill-thing");
  EXPECT_NEAR(reach[0].beyond, 0.25, 1e-9);  // a_k = w_k: 0.25 of 0.5 + 0.25 + 0.25
  EXPECT_FLOAT_EQ(reach[0].reach, 0.5f);
  ScoreOptions wide;
  wide.radiusScale = 1.0;
  EXPECT_EQ(searchReachOf(compileSingle(d, wide))[0].beyond, 0.0);
}

}  // namespace
}  // namespace aff
