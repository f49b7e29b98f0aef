// The evaluation's measures over prediction tables: the agglomerated descriptor against the single
// baseline on the same test points (paper IV-B, Table I and Fig. 9), and the ROC of the oracle's
// verdicts over the score threshold (the role of Fig. 10). Plain counting over Prediction records;
// the stage reads the tables and writes the results.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/core/prediction.h"

namespace aff {

/// Counts of one comparison, with the measures they give (none where a denominator is 0).
struct Counts {
  std::size_t tp = 0, fp = 0, fn = 0;
  std::optional<double> precision() const;
  std::optional<double> recall() const;
  std::optional<double> f1() const;
  Counts& operator+=(const Counts& o);
};

/// One pair's comparison, at the level of the pair (the baseline predicts the same pair at the test
/// point, in any orientation) and of the orientation (the same pair and orientation).
struct PairComparison {
  std::string pair, category;
  Counts byPair, byOrientation;
};

/// The agglomerated predictions against the baseline's, both at or above `threshold`, on the same
/// test points (identified by scene and test point number). Pairs that either table names are listed,
/// sorted by name; a prediction of a pair the baseline did not score at all is still a false positive.
std::vector<PairComparison> compareWithBaseline(const std::vector<Prediction>& agglomerated,
                                                const std::vector<Prediction>& baseline, double threshold);

/// The agreement with the baseline as the agglomerated run's threshold moves and the baseline's
/// stays (the calibration: which threshold makes the agglomerated descriptor predict what
/// the baseline does). Per (scene, test point, pair): the run's best score over the orientations,
/// against whether the baseline predicts the pair there; added scene by scene, kept as histograms
/// on a grid of 0.01, so any number of predictions costs 101 counters per category.
class BaselineCalibration {
 public:
  /// One point of the curve: the pair-level counts with the agglomerated threshold at `threshold`.
  struct Point {
    double threshold = 0;
    Counts counts;
  };
  /// Adds one scene's rows (any scores; the baseline's count from `baselineThreshold`).
  void add(const std::vector<Prediction>& agglomerated, const std::vector<Prediction>& baseline,
           double baselineThreshold);
  /// The curve of `category` ("all" for every category) on the grid 0, 0.01, ..., 1 from `from` up
  /// (below the lowest score the run wrote, its counts are not known). Empty for an unknown category.
  std::vector<Point> curve(const std::string& category, double from) const;
  /// The point of best F1 on that curve (the lowest threshold among ties), or nothing.
  std::optional<Point> best(const std::string& category, double from) const;
  /// The categories seen, sorted, then "all".
  std::vector<std::string> categories() const;

 private:
  static constexpr int kSteps = 100;
  struct Histogram {
    std::vector<std::size_t> positive = std::vector<std::size_t>(kSteps + 1, 0);  // by the grid step a score reaches
    std::vector<std::size_t> negative = std::vector<std::size_t>(kSteps + 1, 0);
    std::size_t positives = 0;  // the baseline's, whatever the run scored
  };
  std::map<std::string, Histogram> histograms_;
};

/// Averages of a set of comparisons, both ways the paper's Table I could mean: pooled (the counts
/// summed, then the measures) and the mean of the members' measures (over those where it is defined).
struct Summary {
  Counts pooled;
  std::optional<double> meanPrecision, meanRecall, meanF1;
  std::size_t members = 0;
};
Summary summarise(const std::vector<Counts>& members);

/// Per category, then overall: `overallOfCategories` averages the categories' pooled measures, as
/// the paper's Table I "Average" row averages its category rows.
struct CategoryTable {
  std::map<std::string, Summary> categories;
  Summary overall;  // over all pairs
  std::optional<double> categoryMeanPrecision, categoryMeanRecall, categoryMeanF1;
};
CategoryTable categoryTable(const std::vector<PairComparison>& pairs, bool byOrientation);

/// One point of an ROC: at `threshold`, the predictions scored at or above it, how many the oracle
/// judged valid, and how many valid ones (at any score) there are.
struct RocPoint {
  double threshold = 0;
  std::size_t predicted = 0, validPredicted = 0, valid = 0, total = 0;
  std::optional<double> precision() const;
  std::optional<double> recall() const;
  std::optional<double> f1() const;
};
/// `scores` and `valid` side by side; thresholds from 0 to 1 in `steps` steps, those below `from`
/// left out (below the lowest score judged, the counts are not known).
std::vector<RocPoint> rocCurve(const std::vector<double>& scores, const std::vector<bool>& valid, int steps = 20,
                               double from = 0);
/// The point of best F1 (the lowest threshold among ties), or nothing for an empty curve.
std::optional<RocPoint> bestByF1(const std::vector<RocPoint>& curve);

}  // namespace aff
