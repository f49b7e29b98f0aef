#include "stages/render/render_settings.h"

#include <algorithm>

#include "pipeline/core/error.h"

namespace aff {

void RenderSettings::declare(OptionTable& o) {
  o.bind("width", &width, "Image width, pixels.").atLeast(16).atMost(8192);
  o.bind("height", &height, "Image height, pixels (the caption strip is added below).").atLeast(16).atMost(8192);
  o.bind("fov", &fov, "Vertical field of view, degrees.").atLeast(5).atMost(120);
  o.bind("azimuth", &azimuth, "Direction the three-quarter views look from, degrees about +Z from +X.")
      .atLeast(-360)
      .atMost(360);
  o.bind("elevation", &elevation, "Height of the three-quarter views above the horizon, degrees.")
      .atLeast(0)
      .atMost(89);
  o.bind("supersampling", &supersampling, "Rays per pixel along each axis (2: 4 rays per pixel).").atLeast(1).atMost(8);
  o.bind("ao_samples", &aoSamples, "Ambient-occlusion rays per sample (0: none).").atLeast(0).atMost(256);
  o.bind("ao_radius", &aoRadius, "How far ambient-occlusion rays look, metres.").greaterThan(0).atMost(10);
  o.bind("ray_offset", &rayOffset,
         "How far, metres, shadow and occlusion rays start off a surface: above a scan's noise, or it shadows "
         "itself in speckles.")
      .atLeast(0)
      .atMost(0.1);
  o.bind("shadow_reach", &shadowReach,
         "How far, metres, shadow rays look for an occluder (with the ceiling cut away, walls would otherwise shade "
         "the floor beside them).")
      .greaterThan(0)
      .atMost(1000);
  o.bind("format", &format, "Image format: png (8 bits) or exr (half float).").oneOf({"png", "exr"});
}

RenderOptions RenderSettings::renderOptions() const {
  RenderOptions o;
  o.supersampling = supersampling;
  o.aoSamples = aoSamples;
  o.aoRadius = aoRadius;
  o.rayOffset = rayOffset;
  o.shadowReach = shadowReach;
  return o;
}

namespace {
// `text` broken at spaces into lines no wider than `width` pixels (a word wider than that keeps a
// line of its own).
std::vector<std::string> wrap(const std::string& text, int size, int width) {
  std::vector<std::string> lines;
  std::string line, word;
  auto flush = [&] {
    if (word.empty()) return;
    const std::string joined = line.empty() ? word : line + " " + word;
    if (!line.empty() && textSize(joined, size)[0] > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = joined;
    }
    word.clear();
  };
  for (char c : text) {
    if (c == ' ')
      flush();
    else
      word += c;
  }
  flush();
  if (!line.empty()) lines.push_back(line);
  return lines;
}
}  // namespace

Image withCaption(const Image& image, const std::vector<CaptionLine>& lines) {
  const int size = std::clamp(image.width / 48, 12, 28), row = size * 3 / 2;
  struct Row {
    const std::vector<Rgb>* swatch;  // null on a wrapped line's continuation
    int indent;                      // where the text starts, pixels
    std::string text;
  };
  std::vector<Row> rows;
  for (const auto& l : lines) {
    const int indent = size / 2 + int(l.swatch.size()) * (size + size / 3) + (l.swatch.empty() ? 0 : size / 4);
    auto parts = wrap(l.text, size, image.width - indent - size / 2);
    if (parts.empty()) parts.push_back("");
    for (std::size_t i = 0; i < parts.size(); ++i) rows.push_back({i == 0 ? &l.swatch : nullptr, indent, parts[i]});
  }
  Image out(image.width, image.height + int(rows.size()) * row + (rows.empty() ? 0 : size / 2), {1, 1, 1});
  std::copy(image.pixels.begin(), image.pixels.end(), out.pixels.begin());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const int baseline = image.height + int(i + 1) * row - size / 4;
    int x = size / 2;
    if (rows[i].swatch)
      for (const Rgb& c : *rows[i].swatch) {
        for (int y = baseline - size * 3 / 4; y <= baseline; ++y)
          for (int dx = 0; dx < size; ++dx)
            if (x + dx < out.width && y >= 0 && y < out.height) {
              float* p = out.at(x + dx, y);
              for (int k = 0; k < 3; ++k) p[k] = c[std::size_t(k)];
            }
        x += size + size / 3;
      }
    if (!drawText(out, rows[i].indent, baseline, rows[i].text, size, {0.1f, 0.1f, 0.1f}))
      throw Error(
          "no font for the captions: OpenImageIO finds no DejaVu Sans (install fonts-dejavu-core; "
          "scripts/setup.sh does)");
  }
  return out;
}

Aabb robustBox(const std::vector<Vec3f>& points, double fraction) {
  Aabb box;
  if (points.empty()) return box;
  const std::size_t n = points.size(), k = std::min(n - 1, std::size_t(double(n) * fraction));
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<float> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = points[i][axis];
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    box.min[axis] = v[k];
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(n - 1 - k), v.end());
    box.max[axis] = v[n - 1 - k];
  }
  return box;
}

nlohmann::json cameraJson(const Camera& c) {
  return {{"eye", {c.eye.x(), c.eye.y(), c.eye.z()}},
          {"target", {c.target.x(), c.target.y(), c.target.z()}},
          {"up", {c.up.x(), c.up.y(), c.up.z()}},
          {"fov", c.fovDegrees},
          {"width", c.width},
          {"height", c.height}};
}

Rgb rgbOf(const Rgba8& c) { return {c.r / 255.f, c.g / 255.f, c.b / 255.f}; }

}  // namespace aff
