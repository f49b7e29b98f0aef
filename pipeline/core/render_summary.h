// What render.scenes made of one scene: its images with their views, captions and cameras, as the
// report and any viewer read them (`<scene>.json` beside the images; pipeline/io/render_summary_json.h).
#pragma once

#include <string>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

struct RenderSummary {
  /// The camera an image was rendered from (the renderer's Camera, in the aligned scene frame).
  struct View {
    Vec3d eye = Vec3d::Zero(), target = Vec3d::Zero(), up = Vec3d::UnitZ();
    double fovDegrees = 40;  // vertical field of view
    int width = 0, height = 0;
  };
  struct Image {
    std::string file;     // beside the summary
    std::string view;     // overview, top, camera, closeup_<category>
    std::string caption;  // what it shows, for a figure's caption
    View camera;
  };
  std::string scene;
  std::vector<Image> images;
};

}  // namespace aff
