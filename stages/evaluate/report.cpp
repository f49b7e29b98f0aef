#include "stages/evaluate/report.h"

#include <cmath>
#include <cstdio>
#include <set>

namespace aff {
namespace {

// The paper's Table I: precision %, recall %, F1 per category and cell size (Ruiz & Mayol-Cuevas).
struct PaperRow {
  double p, r, f;
};
const std::map<double, std::map<std::string, PaperRow>>& paperTable() {
  static const std::map<double, std::map<std::string, PaperRow>> t = {{0.005,
                                                                       {{"Fill", {94.28, 49.44, 0.6261}},
                                                                        {"Hang", {97.08, 18.11, 0.2792}},
                                                                        {"Place", {92.34, 59.48, 0.6853}},
                                                                        {"Ride", {73.24, 60.70, 0.6646}},
                                                                        {"Sit", {23.85, 16.76, 0.1968}},
                                                                        {"Average", {76.16, 40.90, 0.4904}}}},
                                                                      {0.0075,
                                                                       {{"Fill", {98.19, 27.55, 0.4224}},
                                                                        {"Hang", {98.69, 10.17, 0.1724}},
                                                                        {"Place", {90.48, 32.44, 0.4613}},
                                                                        {"Ride", {65.00, 47.26, 0.5473}},
                                                                        {"Sit", {50.00, 14.95, 0.2302}},
                                                                        {"Average", {80.47, 26.48, 0.3667}}}},
                                                                      {0.01,
                                                                       {{"Fill", {99.74, 5.6663, 0.1063}},
                                                                        {"Hang", {98.69, 2.2375, 0.0418}},
                                                                        {"Place", {84.13, 5.5334, 0.0954}},
                                                                        {"Ride", {64.30, 33.51, 0.4406}},
                                                                        {"Sit", {91.57, 13.15, 0.2300}},
                                                                        {"Average", {87.68, 12.02, 0.1828}}}}};
  return t;
}

const PaperRow* paperRow(double cell, const std::string& row) {
  for (const auto& [e, rows] : paperTable())
    if (std::abs(e - cell) < 1e-9) {
      const auto it = rows.find(row);
      return it == rows.end() ? nullptr : &it->second;
    }
  return nullptr;
}

std::string num(double v, const char* format) {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

std::string percent(const std::optional<double>& v) { return v ? num(100 * *v, "%.2f") : "-"; }

std::string cellName(double e) { return num(100 * e, "%g") + " cm"; }

void metricsRow(std::string& out, const BaselineResult& r, const char* level, const std::string& name,
                const std::string& category, const std::string& match, const Counts& c, std::size_t members,
                const std::optional<double>& meanP, const std::optional<double>& meanR,
                const std::optional<double>& meanF) {
  out += r.run + "," + num(r.cellSize, "%g") + "," + level + "," + name + "," + category + "," + match + "," +
         std::to_string(c.tp) + "," + std::to_string(c.fp) + "," + std::to_string(c.fn) + "," +
         formatMeasure(c.precision()) + "," + formatMeasure(c.recall()) + "," + formatMeasure(c.f1()) + "," +
         std::to_string(members) + "," + formatMeasure(meanP) + "," + formatMeasure(meanR) + "," +
         formatMeasure(meanF) + "\n";
}

// The run's threshold calibrated against the baseline: one for the run (the "all" row, the mode's
// threshold) and, for comparison, each category's own.
std::string calibratedMarkdown(const BaselineResult& r) {
  const auto cats = r.calibration.categories();
  if (cats.empty()) return "";
  std::string out = "\nThe agglomerated threshold of best F1 against the baseline (at " + num(r.threshold, "%.2f") +
                    "), searched on a 0.01 grid from " + num(r.calibrationFrom, "%.2f") +
                    " (the lowest score the run wrote) up; the first row is the one threshold for the whole run, the "
                    "others each category's own.\n\n| calibrated | threshold | precision | recall | F1 | tp | fp | fn "
                    "|\n|---|---|---|---|---|---|---|---|\n";
  std::vector<std::string> order = {"all"};
  for (const auto& c : cats)
    if (c != "all") order.push_back(c);
  for (const auto& c : order) {
    const auto best = r.calibration.best(c, r.calibrationFrom);
    if (!best) continue;
    const Counts& k = best->counts;
    out += "| " + (c == "all" ? std::string("All predictions, one threshold") : c) + " | " +
           num(best->threshold, "%.2f") + " | " + percent(k.precision()) + " | " + percent(k.recall()) + " | " +
           (k.f1() ? num(*k.f1(), "%.4f") : "-") + " | " + std::to_string(k.tp) + " | " + std::to_string(k.fp) + " | " +
           std::to_string(k.fn) + " |\n";
  }
  return out;
}

}  // namespace

std::string calibrationCsv(const std::vector<BaselineResult>& results) {
  std::string out = "run,cell_size,category,threshold,tp,fp,fn,precision,recall,f1\n";
  for (const auto& r : results)
    for (const auto& c : r.calibration.categories())
      for (const auto& p : r.calibration.curve(c, r.calibrationFrom))
        out += r.run + "," + num(r.cellSize, "%g") + "," + c + "," + num(p.threshold, "%.2f") + "," +
               std::to_string(p.counts.tp) + "," + std::to_string(p.counts.fp) + "," + std::to_string(p.counts.fn) +
               "," + formatMeasure(p.counts.precision()) + "," + formatMeasure(p.counts.recall()) + "," +
               formatMeasure(p.counts.f1()) + "\n";
  return out;
}

std::string formatMeasure(const std::optional<double>& v) { return v ? num(*v, "%.4f") : ""; }

std::string metricsCsv(const std::vector<BaselineResult>& results) {
  std::string out =
      "run,cell_size,level,name,category,match,tp,fp,fn,precision,recall,f1,pairs,mean_precision,mean_recall,"
      "mean_f1\n";
  for (const auto& r : results)
    for (const bool byOrientation : {false, true}) {
      const char* match = byOrientation ? "pair_and_orientation" : "pair";
      for (const auto& p : r.pairs) {
        const Counts& c = byOrientation ? p.byOrientation : p.byPair;
        metricsRow(out, r, "pair", p.pair, p.category, match, c, 1, c.precision(), c.recall(), c.f1());
      }
      const CategoryTable t = categoryTable(r.pairs, byOrientation);
      for (const auto& [cat, s] : t.categories)
        metricsRow(out, r, "category", cat, cat, match, s.pooled, s.members, s.meanPrecision, s.meanRecall, s.meanF1);
      metricsRow(out, r, "overall", "all", "", match, t.overall.pooled, t.overall.members, t.overall.meanPrecision,
                 t.overall.meanRecall, t.overall.meanF1);
    }
  return out;
}

std::string fig9Csv(const std::vector<BaselineResult>& results) {
  std::string out = "pair,category";
  std::map<std::string, std::string> category;
  for (const auto& r : results) {
    out += ",precision_" + r.run + "_" + num(r.cellSize, "%g") + ",tp_" + r.run + ",fp_" + r.run;
    for (const auto& p : r.pairs) category[p.pair] = p.category;
  }
  out += "\n";
  for (const auto& [pair, cat] : category) {
    out += pair + "," + cat;
    for (const auto& r : results) {
      const PairComparison* found = nullptr;
      for (const auto& p : r.pairs)
        if (p.pair == pair) found = &p;
      out += found ? "," + formatMeasure(found->byPair.precision()) + "," + std::to_string(found->byPair.tp) + "," +
                         std::to_string(found->byPair.fp)
                   : ",,,";
    }
    out += "\n";
  }
  return out;
}

std::string table1Markdown(const std::vector<BaselineResult>& results) {
  static const std::vector<std::pair<std::string, std::string>> rows = {
      {"Fill", "Filling"}, {"Hang", "Hanging"}, {"Place", "Placing"}, {"Ride", "Riding"}, {"Sit", "Sitting"}};
  std::string out =
      "# Table I: the agglomerated descriptor against the single-affordance baseline\n\n"
      "A prediction of the agglomerated descriptor is a true positive when the baseline predicts the same pair at "
      "the same test point. Precision and recall in percent, pooled over the category's predictions (counts in "
      "metrics.csv, with the mean over pairs beside them); the Average row is the mean of the category rows, as the "
      "paper's is. Paper: Ruiz & Mayol-Cuevas, Table I; '-' where a measure is not defined (no predictions, or no "
      "baseline positives) or the paper has no such cell size.\n";
  for (const auto& r : results) {
    const CategoryTable t = categoryTable(r.pairs, false);
    out += "\n## " + r.run + ", cell size " + cellName(r.cellSize) +
           "\n\n| category | precision | recall | F1 | tp | fp | fn | paper precision | paper recall | paper F1 |\n"
           "|---|---|---|---|---|---|---|---|---|---|\n";
    auto line = [&](const std::string& label, const std::string& key, const std::optional<double>& p,
                    const std::optional<double>& rc, const std::optional<double>& f, const Counts* c) {
      const PaperRow* paper = paperRow(r.cellSize, key);
      out += "| " + label + " | " + percent(p) + " | " + percent(rc) + " | " + (f ? num(*f, "%.4f") : "-") + " | " +
             (c ? std::to_string(c->tp) + " | " + std::to_string(c->fp) + " | " + std::to_string(c->fn)
                : std::string("| |")) +
             " | " + (paper ? num(paper->p, "%.2f") : "-") + " | " + (paper ? num(paper->r, "%.2f") : "-") + " | " +
             (paper ? num(paper->f, "%.4f") : "-") + " |\n";
    };
    for (const auto& [key, label] : rows) {
      const auto it = t.categories.find(key);
      if (it == t.categories.end()) {
        line(label, key, std::nullopt, std::nullopt, std::nullopt, nullptr);
        continue;
      }
      const Counts& c = it->second.pooled;
      line(label, key, c.precision(), c.recall(), c.f1(), &c);
    }
    line("Average", "Average", t.categoryMeanPrecision, t.categoryMeanRecall, t.categoryMeanF1, nullptr);
    line("All predictions, pooled", "", t.overall.pooled.precision(), t.overall.pooled.recall(), t.overall.pooled.f1(),
         &t.overall.pooled);
    out += calibratedMarkdown(r);
  }
  return out;
}

std::string rocCsv(const std::vector<RocResult>& results) {
  std::string out = "run,category,threshold,predicted,valid_predicted,valid,total,precision,recall,f1\n";
  for (const auto& r : results)
    for (const auto& p : r.curve)
      out += r.run + "," + r.category + "," + num(p.threshold, "%.2f") + "," + std::to_string(p.predicted) + "," +
             std::to_string(p.validPredicted) + "," + std::to_string(p.valid) + "," + std::to_string(p.total) + "," +
             formatMeasure(p.precision()) + "," + formatMeasure(p.recall()) + "," + formatMeasure(p.f1()) + "\n";
  return out;
}

}  // namespace aff
