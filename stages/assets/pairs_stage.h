// assets.pairs: the training pose of every affordance-object pair. For each pair YAML
// (configs/affordances/) it takes both objects' meshes from an assets.objects stage, poses the query
// object against the scene object (rotate, move over the target, drop to contact), checks that they
// touch or nearly touch without interpenetrating, and writes `<pair>.json` (the 4x4 pose and the
// measured clearance) and `<pair>.ply` (both objects together, for viewing).
#pragma once

#include <string>
#include <vector>

#include "pipeline/engine/stage.h"

namespace aff {

class PairPosesStage : public Stage {
 public:
  static StageInfo registration();

 private:
  void declareOptions(OptionTable& options) override;
  void checkOptions(StageCheck& check) override;
  void process(StageContext& ctx) override;

  std::string folder_;              // folder of pair YAMLs
  std::vector<std::string> pairs_;  // names or globs; empty = all
  double voxel_ = 0.003;            // resolution of the signed distance fields, metres
};

}  // namespace aff
