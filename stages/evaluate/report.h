// The evaluation's tables: metrics.csv (one row per pair, category and overall, per cell size and
// match level, with the counts), fig9.csv (precision per pair per cell size), table_1.md (the paper's
// Table I layout with the paper's numbers beside ours) and roc.csv. Every number comes with the
// counts it is computed from.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "stages/evaluate/metrics.h"

namespace aff {

/// One agglomerated prediction run compared with the baseline.
struct BaselineResult {
  std::string run;  // the predict stage's tag
  double cellSize = 0;
  std::vector<PairComparison> pairs;
  BaselineCalibration calibration;  // the pair-level agreement as the run's threshold moves
  double calibrationFrom = 0;       // the lowest threshold whose counts are known (the run's lowest score)
  double threshold = 0;             // the threshold of the comparison above (the baseline's)
};

std::string metricsCsv(const std::vector<BaselineResult>& results);
std::string fig9Csv(const std::vector<BaselineResult>& results);
/// The paper's Table I (pooled precision and recall in percent, F1) for each cell size, ours and the
/// paper's where the paper has that cell size.
std::string table1Markdown(const std::vector<BaselineResult>& results);

/// calibration.csv: every calibration curve, run by run and category by category, with the counts.
std::string calibrationCsv(const std::vector<BaselineResult>& results);

/// One ROC curve: a prediction run and category ("all" for every category).
struct RocResult {
  std::string run, category;
  std::vector<RocPoint> curve;
};
std::string rocCsv(const std::vector<RocResult>& results);

/// "0.8123" or "" for a measure that is not defined.
std::string formatMeasure(const std::optional<double>& v);

}  // namespace aff
