// Prediction speed (not a test): test points per second on a ScanNet-sized synthetic room for the
// agglomerated descriptor at several cell sizes, the one-pair-at-a-time baseline, each test-vector
// backend, 1 to 85 pairs (the paper's Fig. 8) and 10K to 1M scene points; with the predict stage's
// default threshold (slots abandoned early) and, for some rows, every score. "searched" is the
// percentage of centroid queries made; the time the scoring alone takes (fed recorded answers) is
// printed for the default and the KD-tree variant. Each row is timed --repeat times (default 3)
// and reports the median and the best: this machine's timings drift by up to 25 % from one run to
// the next. Reads the descriptors of a finished training run (configs/train.yaml); run it with
// scripts/bench-predict.sh (--quick: only the 1 cm delaunay rows, with both agglomeration keys).
#include <sys/resource.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "pipeline/core/error.h"
#include "pipeline/core/names.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/descriptor_io.h"
#include "pipeline/spatial/surface_sampling.h"
#include "stages/agglomerate/agglomeration.h"
#include "stages/predict/predictor.h"
#include "stages/predict/refine.h"

namespace aff {
namespace {

void addBox(Mesh& m, const Vec3f& lo, const Vec3f& hi) {
  const auto base = std::uint32_t(m.positions.size());
  for (int i = 0; i < 8; ++i)
    m.positions.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces) m.faces.push_back({base + f[0], base + f[1], base + f[2]});
}

// A furnished 6 x 5 x 2.6 m room: floor, walls, two tables, a kitchen counter, a shelf, a sofa, a
// stool and a rail; `n` points spread over its surfaces by area, like a reconstruction's vertices.
std::vector<Vec3f> roomScene(std::size_t n) {
  Mesh room;
  addBox(room, {0, 0, -0.05f}, {6, 5, 0});
  addBox(room, {-0.1f, 0, 0}, {0, 5, 2.6f});
  addBox(room, {6, 0, 0}, {6.1f, 5, 2.6f});
  addBox(room, {0, -0.1f, 0}, {6, 0, 2.6f});
  addBox(room, {0, 5, 0}, {6, 5.1f, 2.6f});
  addBox(room, {1, 1, 0.72f}, {2.2f, 1.8f, 0.75f});      // table top
  addBox(room, {1.05f, 1.05f, 0}, {1.1f, 1.1f, 0.72f});  // a leg
  addBox(room, {3.5f, 3, 0.72f}, {4.5f, 4, 0.75f});
  addBox(room, {0, 3.2f, 0}, {0.6f, 5, 0.9f});          // counter
  addBox(room, {5.6f, 0.5f, 0}, {6, 1.5f, 1.8f});       // shelf
  addBox(room, {2.5f, 0, 0}, {4.5f, 0.9f, 0.45f});      // sofa
  addBox(room, {4.8f, 2.5f, 0}, {5.1f, 2.8f, 0.65f});   // stool
  addBox(room, {5.9f, 3, 1.6f}, {5.95f, 4.5f, 1.63f});  // rail
  return sampleSurface(room, n, 17).positions;
}

struct Timing {
  std::vector<double> seconds;  // one per repetition
  std::size_t tests = 0;
  double searched = 0;  // the share of the centroids searched, over all test points
  float threshold = 0;
  bool spatial = true;  // scored in spatialOrder (the stage's order), not in index order
  double rate(double s) const { return s > 0 ? double(tests) / s : 0; }
  double median() const {
    std::vector<double> v = seconds;
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : rate(v[v.size() / 2]);
  }
  double best() const { return seconds.empty() ? 0 : rate(*std::min_element(seconds.begin(), seconds.end())); }
};

int repeats = 3;

// Scores `tests` test points with every model in turn (one model: agglomerated; several: single).
// `thresholds`, if given, the one model's slot thresholds instead of `threshold`.
double scoreAll(const std::vector<PredictorModel>& models, const TestVectorSearch& search,
                const std::vector<std::uint32_t>& tests, float threshold, bool spatial,
                const std::vector<float>* thresholds = nullptr) {
  std::uint32_t slots = 0;
  for (const auto& m : models) slots = std::max(slots, m.slots);
  tbb::enumerable_thread_specific<ScoreScratch> scratch;
  tbb::enumerable_thread_specific<std::vector<float>> scores{std::vector<float>(slots)};
  std::vector<Vec3f> points(search.size());
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = search.position(i);
  const auto t0 = std::chrono::steady_clock::now();
  // In the stage's order: neighbours one after another (spatialOrder, part of the timing).
  std::vector<std::uint32_t> order(tests.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = std::uint32_t(k);
  if (spatial) order = spatialOrder(points, tests);
  for (const auto& m : models)
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tests.size(), 1), [&](const auto& r) {
      for (std::size_t k = r.begin(); k != r.end(); ++k) {
        const std::uint32_t i = tests[order[k]];
        scoreTestPoint(m, search, search.position(i), i, scratch.local(), scores.local().data(), threshold,
                       thresholds ? thresholds->data() : nullptr);
      }
    });
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The same seeded test points for every row, so that rows compare like with like (test points
// differ a lot in cost: a corner has more surface in its search region than the middle of a floor).
// threshold: the predict stage's default 0.7, below which slots are abandoned early; 0: every score
// (write_all_scores).
Timing measure(const std::vector<PredictorModel>& models, const TestVectorSearch& search, std::size_t tests,
               float threshold = 0.7f, bool spatial = true, int repetitions = repeats,
               const std::vector<float>* thresholds = nullptr) {
  Timing t;
  t.tests = std::min(tests, search.size());
  t.threshold = threshold;
  t.spatial = spatial;
  const std::vector<std::uint32_t> chosen = selectTestPoints(search.size(), t.tests, 2);
  for (int r = 0; r < std::max(repetitions, 1); ++r) {
    const CountingSearch counting(search);
    t.seconds.push_back(scoreAll(models, counting, chosen, threshold, spatial, thresholds));
    std::size_t centroids = 0;
    for (const auto& m : models) centroids += m.centroids.size();
    t.searched = double(counting.queries()) / double(std::max<std::size_t>(1, centroids * t.tests));
  }
  return t;
}

// The stage's spatial order and index order, timed turn about (this machine's speed drifts over tens
// of seconds, which consecutive repetitions would take for a difference between the two).
std::pair<Timing, Timing> measureOrders(const PredictorModel& m, const TestVectorSearch& search, std::size_t tests) {
  Timing spatial = measure({m}, search, tests, 0.7f, true, 1), index = measure({m}, search, tests, 0.7f, false, 1);
  for (int r = 1; r < repeats; ++r) {
    spatial.seconds.push_back(measure({m}, search, tests, 0.7f, true, 1).seconds.at(0));
    index.seconds.push_back(measure({m}, search, tests, 0.7f, false, 1).seconds.at(0));
  }
  return {spatial, index};
}

// The answers of one test point's searches, in the order scoring asked for them: recorded while
// passing every call on, or replayed without searching, so that the scoring can be timed alone.
class RecordedSearch final : public TestVectorSearch {
 public:
  explicit RecordedSearch(const TestVectorSearch& inner) : inner_(inner) {}
  void search(const Vec3f& t, std::uint32_t start, float radius, const Vec3f* offsets, std::size_t n,
              NearestSink& sink) const override {
    if (replaying_) {
      for (std::size_t i = 0; i < n; ++i, ++next_) sink.take(i, answers_[next_].first, answers_[next_].second);
      return;
    }
    struct Tee final : NearestSink {
      NearestSink& sink;
      std::vector<std::pair<std::uint32_t, Vec3f>>& answers;
      Tee(NearestSink& s, std::vector<std::pair<std::uint32_t, Vec3f>>& a) : sink(s), answers(a) {}
      void take(std::size_t i, std::uint32_t index, const Vec3f& position) override {
        answers.emplace_back(index, position);
        sink.take(i, index, position);
      }
    } tee(sink, answers_);
    inner_.search(t, start, radius, offsets, n, tee);
  }
  std::size_t size() const override { return inner_.size(); }
  const Vec3f& position(std::size_t i) const override { return inner_.position(i); }
  void record() { answers_.clear(), replaying_ = false; }
  void replay() { next_ = 0, replaying_ = true; }

 private:
  const TestVectorSearch& inner_;
  mutable std::vector<std::pair<std::uint32_t, Vec3f>> answers_;
  mutable std::size_t next_ = 0;
  bool replaying_ = false;
};

// Where a test point's time goes at 1 cm and 0.7, summed over threads: ms per test point in all,
// and for the scoring alone, fed the recorded answers of its searches (right after they were
// recorded, so with warm caches: if anything, too little).
std::pair<double, double> scoringShare(const PredictorModel& m, const TestVectorSearch& search, std::size_t tests) {
  const std::vector<std::uint32_t> chosen = selectTestPoints(search.size(), std::min(tests, search.size()), 2);
  tbb::enumerable_thread_specific<ScoreScratch> scratch;
  tbb::enumerable_thread_specific<std::vector<float>> scores{std::vector<float>(m.slots)};
  tbb::enumerable_thread_specific<std::pair<double, double>> busy{std::pair<double, double>(0, 0)};
  std::vector<Vec3f> points(search.size());
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = search.position(i);
  const std::vector<std::uint32_t> order = spatialOrder(points, chosen);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chosen.size(), 1), [&](const auto& r) {
    RecordedSearch recorded(search);
    for (std::size_t k = r.begin(); k != r.end(); ++k) {
      const std::uint32_t i = chosen[order[k]];
      auto timed = [&](const TestVectorSearch& s) {
        const auto t0 = std::chrono::steady_clock::now();
        scoreTestPoint(m, s, points[i], i, scratch.local(), scores.local().data(), 0.7f);
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      };
      busy.local().first += timed(search);
      recorded.record();
      timed(recorded);
      recorded.replay();
      busy.local().second += timed(recorded);
    }
  });
  const auto sum = busy.combine([](auto a, auto b) { return std::make_pair(a.first + b.first, a.second + b.second); });
  return {1e3 * sum.first / double(chosen.size()), 1e3 * sum.second / double(chosen.size())};
}

std::size_t peakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return std::size_t(u.ru_maxrss / 1024);
}

}  // namespace
}  // namespace aff

int main(int argc, char** argv) {
  using namespace aff;
  std::string dir = "out/train/train";
  std::size_t tests = 256;  // test points per row
  int threads = int(tbb::info::default_concurrency());
  bool quick = false;  // --quick: only the 1 cm delaunay rows, with both agglomeration keys
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[i], "--tests") && i + 1 < argc)
      tests = std::size_t(std::atol(argv[++i]));
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
      threads = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc)
      repeats = std::max(1, std::atoi(argv[++i]));
    else
      dir = argv[i];
  }
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  std::vector<Descriptor> all;
  try {
    for (const auto& f : listFiles(dir, ".desc", "descriptor")) all.push_back(readDescriptor(f));
  } catch (const Error& e) {
    std::fprintf(stderr, "predict_bench: %s\n", e.what());
    return 1;
  }
  if (all.empty()) {
    std::fprintf(stderr, "predict_bench: no .desc files in %s (run configs/train.yaml first)\n", dir.c_str());
    return 1;
  }
  std::printf(
      "%zu descriptors from %s, %d threads, the same %zu seeded test points per row, each row timed %d times\n\n",
      all.size(), dir.c_str(), threads, tests, repeats);
  const ScoreOptions options;
  // The stage's default key (a keypoint per pair and orientation); the paper's where asked for.
  auto agglomerated = [&](const std::vector<Descriptor>& ds, double e,
                          AgglomerationKey key = AgglomerationKey::AffordanceOrientation) {
    return compileAgglomerated(makeAgglomeratedDescriptor(ds, agglomerate(ds, e, key), key), options);
  };
  auto single = [&](const std::vector<Descriptor>& ds) {
    double diagonal = 0;
    for (const auto& d : ds) diagonal = std::max(diagonal, d.queryDiagonal);
    std::vector<PredictorModel> models;
    for (const auto& d : ds) models.push_back(compileSingle(d, options, float(options.radiusScale * diagonal)));
    return models;
  };
  auto row = [](const char* what, std::size_t pairs, double e, std::size_t points, std::size_t centroids,
                std::size_t keypoints, const char* backend, const Timing& t) {
    std::printf("| %-13s | %5zu | %6s | %9zu | %9zu | %9zu | %-11s | %9s | %8.1f | %10.1f | %10.1f | %8.3f |\n", what,
                pairs, e > 0 ? (std::to_string(e * 100).substr(0, 4)).c_str() : "-", points, centroids, keypoints,
                (std::string(backend) + (t.spatial ? "" : " (index order)")).c_str(),
                t.threshold > 0 ? std::to_string(t.threshold).substr(0, 3).c_str() : "all", 100 * t.searched,
                t.median(), t.best(), 1e3 / std::max(t.median(), 1e-9));
    std::fflush(stdout);
  };
  std::printf(
      "| mode          | pairs | e (cm) | points    | centroids | keypoints | backend     | threshold | searched | "
      "test pts/s | best       | ms/point |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");

  const std::vector<Vec3f> scene = roomScene(300000);
  if (quick) {  // the rows turn about, as the machine's speed drifts
    const auto search = makeTestVectorSearch(SearchBackend::Delaunay, scene);
    const PredictorModel own = agglomerated(all, 0.01);
    const PredictorModel paper = agglomerated(all, 0.01, AgglomerationKey::Affordance);
    // The predict stage's default refine: the Fill and Ride pairs' slots kept down to 0.5 (their
    // near misses seed the refinement), the others abandoned under 0.7. The refinement itself is
    // timed by the stage (timings/<scene>.json).
    // With refine_margin 0.1 and 0.15 beside the default 0.2, to see what the margin costs.
    auto refining = [&](double margin) {
      RefineOptions o;
      o.margin = margin;
      std::vector<float> t(own.slots, 0.7f);
      for (std::size_t p = 0; p < own.pairs.size(); ++p)
        if (matchesAny(own.pairs[p].name, o.pairs))
          std::fill_n(t.begin() + own.slotOffset[p], own.pairs[p].orientations, o.from(0.7));
      return t;
    };
    const std::vector<std::vector<float>> margins = {refining(0.1), refining(0.15), refining(RefineOptions{}.margin)};
    const char* names[] = {"agg., ref. .1", "agg., ref. .15", "agg., refine"};
    for (int turn = 0; turn < 2; ++turn) {
      row("agglomerated", all.size(), 0.01, scene.size(), own.centroids.size(), own.keypoints(), "delaunay",
          measure({own}, *search, tests));
      for (std::size_t k = 0; k < margins.size(); ++k)
        row(names[k], all.size(), 0.01, scene.size(), own.centroids.size(), own.keypoints(), "delaunay",
            measure({own}, *search, tests, 0.7f, true, repeats, &margins[k]));
      row("agg. per pair", all.size(), 0.01, scene.size(), paper.centroids.size(), paper.keypoints(), "delaunay",
          measure({paper}, *search, tests));
    }
    return 0;
  }
  for (const char* backend : {"embree", "delaunay", "kdtree"}) {
    const auto search = makeTestVectorSearch(searchBackendFromName(backend), scene);
    for (double e : {0.005, 0.0075, 0.01}) {
      if (std::string(backend) == "kdtree" && e != 0.01) continue;
      const PredictorModel m = agglomerated(all, e);
      if (e == 0.01 && std::string(backend) == "delaunay") {  // and what the stage's spatialOrder saves
        const auto [spatial, index] = measureOrders(m, *search, tests);
        row("agglomerated", all.size(), e, scene.size(), m.centroids.size(), m.keypoints(), backend, spatial);
        row("agglomerated", all.size(), e, scene.size(), m.centroids.size(), m.keypoints(), backend, index);
      } else {
        row("agglomerated", all.size(), e, scene.size(), m.centroids.size(), m.keypoints(), backend,
            measure({m}, *search, tests));
      }
      if (e == 0.01)  // every score, as write_all_scores asks
        row("agglomerated", all.size(), e, scene.size(), m.centroids.size(), m.keypoints(), backend,
            measure({m}, *search, tests, 0.f));
    }
  }
  const auto embree = makeTestVectorSearch(SearchBackend::Embree, scene);
  const auto delaunay = makeTestVectorSearch(SearchBackend::Delaunay, scene);
  {
    // The KD-tree variant runs the same scoring; only its searches differ. Its time over the
    // default's scoring alone bounds what any search could make the ratio.
    const PredictorModel m = agglomerated(all, 0.01);
    const auto kdtree = makeTestVectorSearch(SearchBackend::KdTree, scene);
    const auto [dTotal, dScoring] = scoringShare(m, *delaunay, tests);
    const auto [kTotal, kScoring] = scoringShare(m, *kdtree, tests);
    std::printf(
        "1 cm, 0.7, ms per test point summed over threads: delaunay %.3f, of which the scoring alone (fed recorded "
        "answers) %.3f; kdtree %.3f (%.3f); even a search that took no time would make the default at most %.1fx "
        "the kdtree variant\n",
        dTotal, dScoring, kTotal, kScoring, kTotal / std::max(dScoring, 1e-9));
  }
  for (const auto* search : {embree.get(), delaunay.get()}) {
    const auto models = single(all);
    std::size_t keypoints = 0;
    for (const auto& m : models) keypoints += m.keypoints();
    row("single", all.size(), 0, scene.size(), keypoints, keypoints, search == embree.get() ? "embree" : "delaunay",
        measure(models, *search, tests));
    if (search == delaunay.get())
      row("single", all.size(), 0, scene.size(), keypoints, keypoints, "delaunay",
          measure(models, *search, tests, 0.f));
  }
  std::printf("peak memory after the 300K-point rows: %zu MB\n\n", peakRssMb());

  // Fig. 8: cost against the number of pairs, evenly spread over the sorted pair list.
  for (std::size_t k : {1, 10, 20, 40, 85}) {
    if (k > all.size()) continue;
    std::vector<Descriptor> some;
    for (std::size_t i = 0; i < k; ++i) some.push_back(all[i * all.size() / k]);
    const PredictorModel m = agglomerated(some, 0.01);
    row("agglomerated", k, 0.01, scene.size(), m.centroids.size(), m.keypoints(), "delaunay",
        measure({m}, *delaunay, tests));
    const auto models = single(some);
    std::size_t keypoints = 0;
    for (const auto& s : models) keypoints += s.keypoints();
    row("single", k, 0, scene.size(), keypoints, keypoints, "delaunay", measure(models, *delaunay, tests));
  }
  // Scene size.
  const PredictorModel m = agglomerated(all, 0.01);
  for (std::size_t n : {10000, 100000, 1000000}) {
    const std::vector<Vec3f> points = roomScene(n);
    const auto t0 = std::chrono::steady_clock::now();
    const auto search = makeTestVectorSearch(SearchBackend::Delaunay, points);
    const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    row("agglomerated", all.size(), 0.01, n, m.centroids.size(), m.keypoints(), "delaunay",
        measure({m}, *search, tests));
    std::printf("  (index build for %zu points: %.2f s)\n", n, build);
  }
  std::printf("peak memory: %zu MB\n", peakRssMb());
  return 0;
}
