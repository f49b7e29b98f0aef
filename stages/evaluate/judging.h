// Judging one run's predictions of one scene with the oracle, and the tallies the evaluation adds
// them up in: verdicts by category and reason, Place above the floor, the afforded places a valid
// prediction reached and the (score, valid) pairs of the oracle's ROC.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/core/prediction.h"
#include "stages/evaluate/oracle.h"
#include "stages/evaluate/oracle_library.h"
#include "stages/evaluate/places.h"

namespace aff {

/// Counts of the oracle's verdicts in one group of predictions.
struct Tally {
  std::size_t judged = 0, valid = 0;
  std::map<std::string, std::size_t> reasons;  // reason -> predictions
  void add(const Verdict& v) {
    ++judged;
    valid += v.valid();
    ++reasons[v.reason];
  }
};

/// One run's tallies over every scene judged so far.
struct RunTally {
  std::map<std::string, Tally> byCategory;  // every match: the test points' and the refined ones ("all" too)
  std::map<std::string, Tally> refined;     // the refined matches alone
  Tally placeAboveFloor;                    // Place matches more than 10 cm above the floor
  std::map<std::string, std::pair<std::size_t, std::size_t>> surfaces;           // category -> (reached, total)
  std::map<std::string, std::map<std::string, ModelTally>> byModel;              // model -> category -> places' totals
  std::map<std::string, std::pair<std::vector<double>, std::vector<bool>>> roc;  // category -> scores, verdicts
};

/// The height the floor is at: the lowest percent of the scene's points (robust to stray points
/// below it).
double floorHeight(const std::vector<Vec3f>& points);

/// Judges one run's rows of one scene (its test points' table, or with `refined` its refined
/// matches: no ROC then, as they were chosen for their scores): adds the rows at or above
/// `threshold` to `t`, the ROC's rows (with `allScores`) too, marks the afforded places a valid
/// match landed on in `reached`, and returns the oracle table (oracle/<run>/<scene>.csv).
std::string judgeRun(const SceneOracle& oracle, OracleLibrary& library, const std::vector<Prediction>& rows,
                     const std::map<std::string, std::vector<AffordedPlace>>& afforded, double floorZ, double threshold,
                     bool allScores, bool refined, RunTally& t, PlaceCounts& reached);

}  // namespace aff
