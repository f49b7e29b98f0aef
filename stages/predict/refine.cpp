#include "stages/predict/refine.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <optional>
#include <set>
#include <tuple>

#include "pipeline/core/parallel.h"
#include "pipeline/spatial/point_box_index.h"
#include "stages/predict/collision_filter.h"

namespace aff {

void RefineOptions::declare(OptionTable& o) {
  o.bind("refine", &pairs,
         "Pairs (names or shell globs) whose near misses are refined, beyond the paper: a test point where the "
         "pair's best orientation scores under the threshold by at most refine_margin has the scene points within "
         "refine_radius scored for that pair, and the best of them at or above the threshold (not colliding) is "
         "written to <scene>_refined.csv. For regions narrower than the test points' spacing (Fill: the opening "
         "under the outlet; Ride: the seat between the pegs); []: the paper's method.");
  o.bind("refine_margin", &margin, "How far under the threshold a test point's score may be to be refined.")
      .greaterThan(0)
      .atMost(1);
  o.bind("refine_radius", &radius, "How far from a near miss, metres, scene points are scored for its pair.")
      .greaterThan(0)
      .atMost(0.5);
  o.bind("refine_seeds", &seeds,
         "Per pair and scene, at most this many near misses are refined, the highest scored (a bound on the cost "
         "where a low threshold makes most test points near misses).")
      .atLeast(1)
      .atMost(1000000);
}

void RefineOptions::check() const { checkBoundOptions(*this, "refine options"); }

namespace {

// A test point with near misses: the refined pairs that missed there, and the scene points near it.
struct Seed {
  std::uint32_t test;
  std::vector<std::uint32_t> pairs;  // ascending
  std::vector<std::uint32_t> near;   // scene points within the radius, ascending
};

// A seed's pairs that one model scores, with that model's slot thresholds: the pairs' own slots at
// the threshold, every other above 1 (never searched for), so that a point costs what those pairs'
// keypoints cost, and the pairs of one seed share their centroids' searches.
struct Group {
  std::size_t seed, model;
  std::vector<std::uint32_t> pairs;
  std::vector<float> thresholds;
  std::size_t firstJob = 0, width = 0;  // its jobs (one per near point); each job's width in scores
};

// Per thread: the scoring buffers and one row of the model's slots.
struct RefineScratch {
  ScoreScratch score;
  std::vector<float> row;
};

}  // namespace

RefineResult refineNearMisses(const RefineInput& in, const RefineOptions& options) {
  options.check();
  RefineResult out;
  // Per pair, its near misses, the highest first (ties to the lower test point), up to the bound.
  const float from = options.from(double(in.threshold));
  std::vector<std::vector<std::uint32_t>> chosen(in.tests.size());  // per test point: its pairs, ascending
  for (std::uint32_t p = 0; p < in.where.size(); ++p) {
    if (!in.refined[p]) continue;
    std::vector<std::pair<float, std::uint32_t>> misses;
    for (std::uint32_t i = 0; i < in.tests.size(); ++i) {
      float best = -1;
      for (int o = 0; o < in.where[p].orientations; ++o)
        best = std::max(best, in.scores[std::size_t(i) * in.slots + in.slotOffset[p] + std::uint32_t(o)]);
      if (best >= from && best < in.threshold) misses.emplace_back(-best, i);
    }
    std::sort(misses.begin(), misses.end());
    misses.resize(std::min(misses.size(), options.seeds));
    for (const auto& [score, i] : misses) chosen[i].push_back(p);
    out.seeds += misses.size();
  }
  std::vector<Seed> seeds;
  for (std::uint32_t i = 0; i < in.tests.size(); ++i)
    if (!chosen[i].empty()) seeds.push_back({i, std::move(chosen[i]), {}});
  if (seeds.empty()) return out;
  const double r = options.radius, r2 = r * r;
  parallelFor(tbb::blocked_range<std::size_t>(0, seeds.size(), 1), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t s = range.begin(); s != range.end(); ++s) {
      const Vec3f& t = in.points[in.tests[seeds[s].test]];
      Aabb box;
      box.extend(t.cast<double>() - Vec3d::Constant(r));
      box.extend(t.cast<double>() + Vec3d::Constant(r));
      std::vector<std::uint32_t>& near = seeds[s].near;
      in.index.forEachInBox(box, [&](std::uint32_t k) {
        if (double(squaredDistance(in.points[k], t)) <= r2) near.push_back(k);
      });
      std::sort(near.begin(), near.end());
    }
  });
  std::vector<Group> groups;
  std::size_t jobs = 0, width = 0;
  for (std::size_t s = 0; s < seeds.size(); ++s)
    for (const std::uint32_t p : seeds[s].pairs) {
      const PairSlots& w = in.where[p];
      if (groups.empty() || groups.back().seed != s || groups.back().model != w.model)
        groups.push_back({s, w.model, {}, std::vector<float>(in.models[w.model].slots, 2.f), 0, 0});
      Group& g = groups.back();
      g.pairs.push_back(p);
      std::fill_n(g.thresholds.begin() + w.first, w.orientations, in.threshold);
      g.width += std::size_t(w.orientations);
    }
  for (Group& g : groups) {
    g.firstJob = jobs;
    jobs += seeds[g.seed].near.size();
  }
  std::vector<std::size_t> jobGroup(jobs), jobFirst(jobs);  // job j's scores at scored[jobFirst[j] ..]
  for (std::size_t k = 0; k < groups.size(); ++k)
    for (std::size_t j = groups[k].firstJob; j < groups[k].firstJob + seeds[groups[k].seed].near.size(); ++j)
      jobGroup[j] = k, jobFirst[j] = width, width += groups[k].width;
  out.scored = jobs;
  std::vector<float> scored(width, -1.f);
  tbb::enumerable_thread_specific<RefineScratch> scratch;
  // Grain 4: a point scored for a few pairs costs tens of microseconds to a millisecond.
  parallelFor(tbb::blocked_range<std::size_t>(0, jobs, 4), [&](const tbb::blocked_range<std::size_t>& range) {
    RefineScratch& local = scratch.local();
    for (std::size_t j = range.begin(); j != range.end(); ++j) {
      const Group& g = groups[jobGroup[j]];
      const PredictorModel& model = in.models[g.model];
      const std::uint32_t point = seeds[g.seed].near[j - g.firstJob];
      local.row.resize(model.slots);
      scoreTestPoint(model, in.search, in.points[point], point, local.score, local.row.data(), 0.f,
                     g.thresholds.data());
      std::size_t at = jobFirst[j];
      for (const std::uint32_t p : g.pairs) {
        const PairSlots& w = in.where[p];
        std::copy_n(local.row.begin() + w.first, w.orientations, scored.begin() + std::ptrdiff_t(at));
        at += std::size_t(w.orientations);
      }
    }
  });
  // Per (seed, pair), its best candidate that does not collide: highest score, then lowest point,
  // then lowest orientation.
  struct Choice {
    std::size_t group, slot;  // the pair's place in its group's job scores
    std::uint32_t pair;
  };
  std::vector<Choice> choices;
  for (std::size_t k = 0; k < groups.size(); ++k) {
    std::size_t at = 0;
    for (const std::uint32_t p : groups[k].pairs) {
      choices.push_back({k, at, p});
      at += std::size_t(in.where[p].orientations);
    }
  }
  std::vector<std::optional<RefinedMatch>> best(choices.size());
  std::vector<std::size_t> rejected(choices.size(), 0);
  parallelFor(tbb::blocked_range<std::size_t>(0, choices.size(), 1), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t c = range.begin(); c != range.end(); ++c) {
      const Group& g = groups[choices[c].group];
      const Seed& seed = seeds[g.seed];
      const std::uint32_t p = choices[c].pair;
      std::vector<RefinedMatch> candidates;
      for (std::size_t k = 0; k < seed.near.size(); ++k)
        for (int o = 0; o < in.where[p].orientations; ++o)
          if (const float v = scored[jobFirst[g.firstJob + k] + choices[c].slot + std::size_t(o)]; v >= in.threshold)
            candidates.push_back({seed.test, seed.near[k], p, o, v});
      std::sort(candidates.begin(), candidates.end(), [](const RefinedMatch& a, const RefinedMatch& b) {
        return std::make_tuple(-a.score, a.point, a.orientation) < std::make_tuple(-b.score, b.point, b.orientation);
      });
      for (const RefinedMatch& m : candidates) {
        if (in.collision && in.collision->collides(in.index, in.points, m.pair, m.orientation, in.points[m.point])) {
          ++rejected[c];
          continue;
        }
        best[c] = m;
        break;
      }
    }
  });
  // Seeds near one another find the same peak of a pair: it is written once, for the first.
  std::set<std::tuple<std::uint32_t, std::uint32_t, int>> written;
  for (std::size_t c = 0; c < choices.size(); ++c) {
    out.rejected += rejected[c];
    if (best[c] && written.insert({best[c]->pair, best[c]->point, best[c]->orientation}).second)
      out.matches.push_back(*best[c]);
  }
  return out;
}

}  // namespace aff
