// render.scenes: offline renders of every scene of a scene.assign stage (Embree ray casting, images
// written by OpenImageIO): a three-quarter view from above and a top view of the scene mesh in its
// colours with the near walls and ceiling cut away and the assigned query objects at their poses in
// their categories' colours (Place green, as the paper's Fig. 6), and a close-up of each category's
// best assigned prediction (and a view from a camera given in the config); each image has a caption
// strip naming what it shows. Writes
// `<scene>_overview.png`, `<scene>_top.png`, `<scene>_closeup_<category>.png` and `<scene>.json`
// (the images with their captions and cameras).
#pragma once

#include <string>
#include <vector>

#include "pipeline/engine/stage.h"
#include "stages/render/render_settings.h"

namespace aff {

class RenderScenesStage : public Stage {
 public:
  static StageInfo registration();

 private:
  void declareOptions(OptionTable& options) override;
  void checkOptions(StageCheck& check) override;
  void process(StageContext& ctx) override;

  RenderSettings settings_;
  bool topView_ = true;
  bool closeUps_ = true;
  std::vector<double> eye_, target_;  // a camera of the user's (scene frame, metres); empty: none
  std::vector<std::string> scenes_;
};

}  // namespace aff
