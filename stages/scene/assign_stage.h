// scene.assign: for every scene of a predict.affordances stage, the predictions (its test points'
// matches and its refined ones, `<scene>_refined.csv`, where it refined near misses) that can all happen
// at once (stages/scene/assignment.h): `<scene>_assigned.csv` (the predictions table's columns, the
// kept rows, best first), `<scene>_assigned.ply` (the scene mesh with every kept query object at its
// pose, coloured by category) and `<scene>.json` (what was kept and why the rest was not).
#pragma once

#include <string>
#include <vector>

#include "pipeline/engine/stage.h"
#include "stages/scene/assignment.h"

namespace aff {

class AssignStage : public Stage {
 public:
  static StageInfo registration();

 private:
  void declareOptions(OptionTable& options) override;
  void checkOptions(StageCheck& check) override;
  void process(StageContext& ctx) override;

  AssignOptions assign_;
  std::vector<std::string> scenes_;  // names or globs; empty = every predicted scene
};

}  // namespace aff
