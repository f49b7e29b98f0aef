// evaluate.affordances: whether the predictions are right. For every prediction stage among its
// inputs it judges each prediction with the geometric oracle (oracle.h) at its pose among the
// scene's points, checks it against the scene's ground truth where there is one (which afforded
// surface it lands on), and compares every agglomerated run with the single baseline on the same
// test points (the paper's Table I and Fig. 9); from runs with every score written it draws the
// oracle's ROC over the threshold (the role of Fig. 10). Writes oracle/<run>/<scene>.csv (each
// prediction's verdict and first failing reason), metrics.csv, fig9.csv, table_1.md, roc.csv and
// summary.json.
#pragma once

#include <string>
#include <vector>

#include "pipeline/engine/stage.h"
#include "stages/evaluate/oracle.h"

namespace aff {

class EvaluateStage : public Stage {
 public:
  static StageInfo registration();

 private:
  void declareOptions(OptionTable& options) override;
  void checkOptions(StageCheck& check) override;
  void process(StageContext& ctx) override;

  struct Run;
  struct Scene;
  /// Every prediction run among the inputs, with its tables and summaries.
  std::vector<Run> loadRuns(StageContext& ctx, Hasher& key) const;
  /// The threshold the runs are judged at: the one their prediction stages recorded (they must
  /// agree), or threshold_ where it is given (the log says where it differs from a run's own).
  double judgingThreshold(const std::vector<Run>& runs) const;

  OracleOptions oracle_;             // the oracle's tolerances
  double threshold_ = 0;             // a prediction is one scored at or above this; 0: the runs' own
  double rocMinScore_ = 0.3;         // the ROC judges rows scored at or above this
  double surfaceTolerance_ = 0.03;   // how near a test point must be to an afforded surface's top
  std::vector<std::string> scenes_;  // names or globs
};

}  // namespace aff
