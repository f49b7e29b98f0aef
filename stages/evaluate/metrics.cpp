#include "stages/evaluate/metrics.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

namespace aff {
namespace {

std::optional<double> ratio(std::size_t a, std::size_t b) {
  if (b == 0) return std::nullopt;
  return double(a) / double(b);
}

std::optional<double> harmonic(std::optional<double> p, std::optional<double> r) {
  if (!p || !r) return std::nullopt;
  return *p + *r > 0 ? 2 * *p * *r / (*p + *r) : 0.0;
}

std::optional<double> mean(const std::vector<double>& v) {
  if (v.empty()) return std::nullopt;
  double s = 0;
  for (double x : v) s += x;
  return s / double(v.size());
}

using PairKey = std::tuple<std::string, std::uint64_t, std::string>;  // scene, test point, pair
using SlotKey = std::tuple<std::string, std::uint64_t, std::string, int>;

}  // namespace

std::optional<double> Counts::precision() const { return ratio(tp, tp + fp); }
std::optional<double> Counts::recall() const { return ratio(tp, tp + fn); }
std::optional<double> Counts::f1() const { return harmonic(precision(), recall()); }
Counts& Counts::operator+=(const Counts& o) {
  tp += o.tp, fp += o.fp, fn += o.fn;
  return *this;
}

std::vector<PairComparison> compareWithBaseline(const std::vector<Prediction>& agglomerated,
                                                const std::vector<Prediction>& baseline, double threshold) {
  std::map<std::string, std::string> category;
  std::set<PairKey> aPairs, bPairs;
  std::set<SlotKey> aSlots, bSlots;
  auto collect = [&](const std::vector<Prediction>& rows, std::set<PairKey>& pairs, std::set<SlotKey>& slots) {
    for (const auto& p : rows) {
      category.emplace(p.pair, p.category);
      if (p.score < threshold) continue;
      pairs.emplace(p.scene, p.testPoint, p.pair);
      slots.emplace(p.scene, p.testPoint, p.pair, p.orientation);
    }
  };
  collect(agglomerated, aPairs, aSlots);
  collect(baseline, bPairs, bSlots);
  std::map<std::string, PairComparison> out;
  for (const auto& [pair, cat] : category) out[pair] = {pair, cat, {}, {}};
  for (const auto& k : aPairs) ++(bPairs.count(k) ? out[std::get<2>(k)].byPair.tp : out[std::get<2>(k)].byPair.fp);
  for (const auto& k : bPairs)
    if (!aPairs.count(k)) ++out[std::get<2>(k)].byPair.fn;
  for (const auto& k : aSlots)
    ++(bSlots.count(k) ? out[std::get<2>(k)].byOrientation.tp : out[std::get<2>(k)].byOrientation.fp);
  for (const auto& k : bSlots)
    if (!aSlots.count(k)) ++out[std::get<2>(k)].byOrientation.fn;
  std::vector<PairComparison> list;
  for (auto& [name, c] : out) list.push_back(std::move(c));
  return list;
}

namespace {
// The highest step k of the grid with score >= k / 100, as the stage compares (score >= threshold).
int gridStep(double score) {
  int k = std::clamp(int(std::floor(score * 100)), 0, 100);
  while (k < 100 && score >= double(k + 1) / 100) ++k;
  while (k > 0 && score < double(k) / 100) --k;
  return k;
}
}  // namespace

void BaselineCalibration::add(const std::vector<Prediction>& agglomerated, const std::vector<Prediction>& baseline,
                              double baselineThreshold) {
  struct Entry {
    double best = -1;  // the run's best score (-1: none written)
    bool positive = false;
    const std::string* category = nullptr;
  };
  std::map<PairKey, Entry> entries;
  for (const auto& p : agglomerated) {
    Entry& e = entries[{p.scene, p.testPoint, p.pair}];
    e.best = std::max(e.best, p.score);
    e.category = &p.category;
  }
  for (const auto& p : baseline) {
    if (p.score < baselineThreshold) continue;
    Entry& e = entries[{p.scene, p.testPoint, p.pair}];
    e.positive = true;
    if (!e.category) e.category = &p.category;
  }
  for (const auto& [key, e] : entries)
    for (const std::string& c : {*e.category, std::string("all")}) {
      Histogram& h = histograms_[c];
      h.positives += e.positive;
      if (e.best >= 0) ++(e.positive ? h.positive : h.negative)[std::size_t(gridStep(e.best))];
    }
}

std::vector<BaselineCalibration::Point> BaselineCalibration::curve(const std::string& category, double from) const {
  const auto it = histograms_.find(category);
  if (it == histograms_.end()) return {};
  const Histogram& h = it->second;
  std::vector<Point> out;
  std::size_t tp = 0, fp = 0;  // of the scores at or above the step, summed from the top down
  for (int k = kSteps; k >= 0; --k) {
    tp += h.positive[std::size_t(k)];
    fp += h.negative[std::size_t(k)];
    const double threshold = double(k) / 100;
    if (threshold < from - 1e-9) break;
    Point p;
    p.threshold = threshold;
    p.counts.tp = tp;
    p.counts.fp = fp;
    p.counts.fn = h.positives - tp;
    out.push_back(p);
  }
  std::reverse(out.begin(), out.end());
  return out;
}

std::optional<BaselineCalibration::Point> BaselineCalibration::best(const std::string& category, double from) const {
  std::optional<Point> best;
  for (const auto& p : curve(category, from)) {
    const auto f = p.counts.f1();
    if (f && (!best || *f > *best->counts.f1())) best = p;
  }
  return best;
}

std::vector<std::string> BaselineCalibration::categories() const {
  std::vector<std::string> out;
  for (const auto& [c, h] : histograms_)
    if (c != "all") out.push_back(c);
  if (histograms_.count("all")) out.push_back("all");
  return out;
}

Summary summarise(const std::vector<Counts>& members) {
  Summary s;
  std::vector<double> p, r, f;
  for (const auto& c : members) {
    s.pooled += c;
    if (auto x = c.precision()) p.push_back(*x);
    if (auto x = c.recall()) r.push_back(*x);
    if (auto x = c.f1()) f.push_back(*x);
  }
  s.members = members.size();
  s.meanPrecision = mean(p);
  s.meanRecall = mean(r);
  s.meanF1 = mean(f);
  return s;
}

CategoryTable categoryTable(const std::vector<PairComparison>& pairs, bool byOrientation) {
  std::map<std::string, std::vector<Counts>> members;
  std::vector<Counts> all;
  for (const auto& p : pairs) {
    const Counts& c = byOrientation ? p.byOrientation : p.byPair;
    members[p.category].push_back(c);
    all.push_back(c);
  }
  CategoryTable t;
  std::vector<double> pr, rc, f1;
  for (const auto& [cat, counts] : members) {
    t.categories[cat] = summarise(counts);
    const Counts& pooled = t.categories[cat].pooled;
    if (auto x = pooled.precision()) pr.push_back(*x);
    if (auto x = pooled.recall()) rc.push_back(*x);
    if (auto x = pooled.f1()) f1.push_back(*x);
  }
  t.overall = summarise(all);
  t.categoryMeanPrecision = mean(pr);
  t.categoryMeanRecall = mean(rc);
  t.categoryMeanF1 = mean(f1);
  return t;
}

std::optional<double> RocPoint::precision() const { return ratio(validPredicted, predicted); }
std::optional<double> RocPoint::recall() const { return ratio(validPredicted, valid); }
std::optional<double> RocPoint::f1() const { return harmonic(precision(), recall()); }

std::vector<RocPoint> rocCurve(const std::vector<double>& scores, const std::vector<bool>& valid, int steps,
                               double from) {
  std::vector<RocPoint> curve;
  std::size_t validCount = 0;
  for (bool v : valid) validCount += v;
  for (int s = 0; s <= steps; ++s) {
    RocPoint p;
    // Thresholds on a decimal grid (0, 0.05, ...), exact enough that 0.7 is the stage's 0.7.
    p.threshold = std::round(1e6 * double(s) / steps) / 1e6;
    if (p.threshold < from - 1e-9) continue;
    p.valid = validCount;
    p.total = scores.size();
    for (std::size_t i = 0; i < scores.size(); ++i)
      if (scores[i] >= p.threshold) ++p.predicted, p.validPredicted += valid[i];
    curve.push_back(p);
  }
  return curve;
}

std::optional<RocPoint> bestByF1(const std::vector<RocPoint>& curve) {
  std::optional<RocPoint> best;
  for (const auto& p : curve) {
    const auto f = p.f1();
    if (f && (!best || *f > *best->f1())) best = p;
  }
  return best;
}

}  // namespace aff
