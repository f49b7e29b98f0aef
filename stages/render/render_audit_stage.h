// render.audit: close-ups for a person to check the oracle. From an evaluate.affordances stage's
// verdicts on one prediction run, a seeded random sample of judged predictions (at or above the
// evaluation's threshold) for every category and verdict (valid, and each reason it fails; those
// that landed on an afforded place of the ground truth apart, as a category's predictions are
// mostly on the floor), each
// rendered as a close-up of the scan with the query object at its pose (green where the oracle
// accepts it, red where it does not; Embree ray casting, OpenImageIO), captioned with the pair,
// score, verdict, the oracle's measures and the place it landed on. Writes `audit/*.png`,
// `audit.json` (the sample with each image) and `audit.md` (a table with a column for a person's
// verdict); report.figures shows them.
#pragma once

#include <string>
#include <vector>

#include "pipeline/engine/stage.h"
#include "stages/render/render_settings.h"

namespace aff {

class RenderAuditStage : public Stage {
 public:
  static StageInfo registration();

 private:
  void declareOptions(OptionTable& options) override;
  void checkOptions(StageCheck& check) override;
  void process(StageContext& ctx) override;

  RenderSettings settings_;
  std::string run_;            // the prediction stage's tag; empty: the evaluation's first agglomerated run
  std::int64_t perGroup_ = 4;  // predictions rendered per category and verdict
  std::vector<std::string> scenes_;
};

}  // namespace aff
