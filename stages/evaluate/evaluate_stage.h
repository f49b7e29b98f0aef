// evaluate.affordances: whether the predictions are right. For every prediction stage among its
// inputs it judges each prediction with the geometric oracle (oracle.h) at its pose among the
// scene's points, checks it against the scene's ground truth where there is one (which afforded
// surface it lands on), and compares every agglomerated run with the single baseline on the same
// test points (the paper's Table I and Fig. 9); from runs with every score written it draws the
// oracle's ROC over the threshold (the role of Fig. 10). Writes oracle/<run>/<scene>.csv (each
// prediction's verdict and first failing reason), metrics.csv, fig9.csv, table_1.md, roc.csv and
// summary.json.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pipeline/core/prediction.h"
#include "pipeline/engine/stage.h"
#include "stages/evaluate/oracle.h"

namespace aff {

class OracleLibrary;

class EvaluateStage : public Stage {
 public:
  static StageInfo registration();

 private:
  void declareOptions(OptionTable& options) override;
  void checkOptions(StageCheck& check) override;
  void process(StageContext& ctx) override;

  struct Run;     // one prediction stage among the inputs
  struct Scene;   // one scene of the scene stage
  struct Totals;  // what judging the scenes adds up, per run
  /// Every prediction run among the inputs, with its tables and summaries.
  std::vector<Run> loadRuns(StageContext& ctx, Hasher& key) const;
  /// The scenes judged, their files' hashes added to `key`.
  std::vector<Scene> gatherScenes(StageContext& ctx, Hasher& key) const;
  /// The single-mode run the agglomerated ones are compared with (the first), or null, with a warning.
  const Run* baselineOf(const std::vector<Run>& runs) const;
  /// One scene's rows of every run, scored at or above keepFrom, and its refined matches at or above
  /// the threshold; notes in each run whether it holds scores below its threshold.
  void readSceneRows(const std::string& scene, std::vector<Run>& runs, double threshold, double keepFrom,
                     std::vector<std::optional<std::vector<Prediction>>>& rows,
                     std::vector<std::vector<Prediction>>& refined) const;
  /// Judges one scene's predictions of every run and compares them with the baseline's; writes the
  /// scene's oracle tables.
  void judgeScene(StageContext& ctx, const Scene& scene, std::vector<Run>& runs, const Run* single, double threshold,
                  double keepFrom, OracleLibrary& library, Totals& totals) const;
  /// The tables (metrics, Fig. 9, Table I, ROC, calibration, places) and summary.json.
  void writeResults(StageContext& ctx, std::vector<Run>& runs, const Run* single, double threshold, double keepFrom,
                    std::size_t sceneCount, const OracleLibrary& library, Totals& totals) const;
  /// The log's account of every run's verdicts.
  void logTallies(const std::vector<Run>& runs, const Totals& totals) const;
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
