// render.pairs: a render of each trained pair's Interaction Tensor (the paper's Figs. 2-3): both
// objects at the training pose (the query in green), the IBS points coloured by weight, and the
// keypoints of the first orientation with their provenance vectors; and a montage of every pair's
// render with its name, to look at all training poses at once. Writes `<pair>.png`, `<pair>.json`
// (caption, camera) and `montage.png`.
#pragma once

#include <string>
#include <vector>

#include "pipeline/engine/stage.h"
#include "stages/render/render_settings.h"

namespace aff {

class RenderPairsStage : public Stage {
 public:
  static StageInfo registration();

 private:
  void declareOptions(OptionTable& options) override;
  void checkOptions(StageCheck& check) override;
  void process(StageContext& ctx) override;

  RenderSettings settings_;
  std::size_t ibsPoints_ = 20000;  // at most this many IBS points drawn (every k-th)
  int montageColumns_ = 8;
  int thumbnailWidth_ = 320;
  std::vector<std::string> pairs_;
};

}  // namespace aff
