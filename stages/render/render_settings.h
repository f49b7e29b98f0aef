// What render.scenes and render.pairs share: the image options (size, field of view, quality,
// format), a caption strip under an image with colour swatches, and the robust box a view frames.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/core/types.h"
#include "pipeline/engine/options.h"
#include "pipeline/io/image.h"
#include "pipeline/spatial/renderer.h"

namespace aff {

/// The image options of the render stages. The initialisers are their defaults.
struct RenderSettings {
  int width = 1280, height = 960;  // pixels
  double fov = 40;                 // vertical field of view, degrees
  double azimuth = -125;           // the three-quarter views' direction about +Z, degrees from +X
  double elevation = 40;           // and above the horizon, degrees
  int supersampling = 2;           // samples per pixel along each axis
  int aoSamples = 4;               // ambient-occlusion rays per sample
  double aoRadius = 0.25;          // how far they look, metres
  double rayOffset = 0.01;         // shadow rays start this far off the surface, metres (scan noise)
  double shadowReach = 1.0;        // how far shadow rays look, metres (walls do not shade the floor)
  std::string format = "png";      // png or exr

  /// Binds the fields above to `table`.
  void declare(OptionTable& table);
  /// The renderer's options for these settings.
  RenderOptions renderOptions() const;
};

/// One line of a caption: a colour swatch (none when `swatch` is empty) and its text.
struct CaptionLine {
  std::vector<Rgb> swatch;
  std::string text;
};

/// `image` with a white strip under it holding `lines`, one per row.
Image withCaption(const Image& image, const std::vector<CaptionLine>& lines);

/// The box holding all but the outermost `fraction` of the points along each axis at either end (stray
/// scan points do not widen the view).
Aabb robustBox(const std::vector<Vec3f>& points, double fraction);

/// `camera` as the render stages record it beside their images (eye, target, up, fov, size).
nlohmann::json cameraJson(const Camera& camera);

/// A category's colour as the renderer takes it.
Rgb rgbOf(const Rgba8& c);

}  // namespace aff
