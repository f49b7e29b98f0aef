// train.interaction: the Interaction Tensor of every affordance-object pair (paper III-A). For each
// pair posed by an assets.pairs stage it samples both objects' surfaces, computes the IBS, provenance
// vectors, weights, the reference point and the keypoints in every orientation, and writes
// `<pair>.desc` (the versioned binary descriptor), `<pair>_keypoints.ply`, `<pair>_it.ply` (the full
// iT) and `<pair>.json` (metadata); the seconds each pair took go to `timings.json` and the log.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/engine/stage.h"
#include "stages/train/interaction_tensor.h"

namespace aff {

class TrainStage : public Stage {
 public:
  static StageInfo registration();

 private:
  void declareOptions(OptionTable& options) override;
  void checkOptions(StageCheck& check) override;
  void process(StageContext& ctx) override;
  /// Trains one posed pair and writes its outputs; returns the seconds it took, or -1 when the
  /// pair's outputs were reused.
  double trainPair(StageContext& ctx, const StageResult& objects, const ItemRecord& item) const;

  TrainOptions train_;              // bound to the options of the same names
  std::vector<std::string> pairs_;  // names or globs; empty = every pair of the input
};

}  // namespace aff
