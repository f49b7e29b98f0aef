// report.figures: the paper's figures and tables and a static report page from the run's recorded
// outputs. It writes its plotting script (stages/report/figures.py, compiled in) and the list of the
// input stages' files beside it, runs the script with Debian's python3 and matplotlib, and checks
// what it wrote: `report.html` (every figure with its caption, Table I, the renders, the run's
// provenance; it opens from the file system), `fig9_<evaluation>.png`, `fig10_<evaluation>.png`,
// `timings/fig7.png` and `timings/fig8.png` (they show this run's timings) and `figures.json`.
#pragma once

#include <string>

#include "pipeline/engine/stage.h"

namespace aff {

class ReportStage : public Stage {
 public:
  static StageInfo registration();

 private:
  void declareOptions(OptionTable& options) override;
  void checkOptions(StageCheck& check) override;
  void process(StageContext& ctx) override;

  std::string python_;  // the interpreter that imports matplotlib
};

}  // namespace aff
