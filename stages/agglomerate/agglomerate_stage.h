// agglomerate.descriptors: paper Algorithm 1 over every descriptor of a train.interaction stage, for
// one or more cell sizes e (a sweep: 0.005, 0.0075, 0.01). Per cell size it writes
// `agglomerated_<e>.bin` (versioned binary: centroids, kept keypoints, per (pair, orientation)
// normalisers), `agglomerated_<e>.ply` (centroids, with how many keypoints each keeps) and
// `agglomerated_<e>.json` (counts before and after, per pair).
#pragma once

#include <string>
#include <vector>

#include "pipeline/engine/stage.h"

namespace aff {

class AgglomerateStage : public Stage {
 public:
  static StageInfo registration();

 private:
  void declareOptions(OptionTable& options) override;
  void checkOptions(StageCheck& check) override;
  void process(StageContext& ctx) override;

  std::vector<double> cellSizes_;   // metres
  std::string key_;                 // affordance or affordance_orientation
  std::vector<std::string> pairs_;  // names or globs; empty = every trained pair
};

}  // namespace aff
