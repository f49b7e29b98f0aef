#include "pipeline/io/render_summary_json.h"

#include <nlohmann/json.hpp>

#include "pipeline/io/atomic_file.h"
#include "pipeline/io/json_fields.h"

namespace aff {
using nlohmann::json;

namespace {
json vec(const Vec3d& v) { return {v.x(), v.y(), v.z()}; }
}  // namespace

std::string formatRenderSummary(const RenderSummary& s) {
  json images = json::array();
  for (const auto& i : s.images)
    images.push_back({{"file", i.file},
                      {"view", i.view},
                      {"caption", i.caption},
                      {"camera",
                       {{"eye", vec(i.camera.eye)},
                        {"target", vec(i.camera.target)},
                        {"up", vec(i.camera.up)},
                        {"fov", i.camera.fovDegrees},
                        {"width", i.camera.width},
                        {"height", i.camera.height}}}});
  return json({{"scene", s.scene}, {"images", images}}).dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

void writeRenderSummary(const std::filesystem::path& path, const RenderSummary& s) {
  writeFileAtomic(path, formatRenderSummary(s));
}

RenderSummary parseRenderSummary(const std::string& text, const std::string& name) {
  const json doc = parseJson(text, name);
  const JsonField top{doc, "", name};
  RenderSummary s;
  s.scene = top.at("scene").text();
  const JsonField images = top.at("images");
  for (std::size_t k = 0; k < images.size(); ++k) {
    const JsonField i = images.at(k);
    RenderSummary::Image image;
    image.file = i.at("file").text();
    if (image.file.empty() || image.file.find('/') != std::string::npos)
      i.at("file").fail("'" + image.file + "' is not a file name beside the summary");
    image.view = i.at("view").text();
    image.caption = i.at("caption").text();
    const JsonField c = i.at("camera");
    image.camera.eye = c.at("eye").vector<3>();
    image.camera.target = c.at("target").vector<3>();
    image.camera.up = c.at("up").vector<3>();
    image.camera.fovDegrees = c.at("fov").number();
    image.camera.width = int(c.at("width").count());
    image.camera.height = int(c.at("height").count());
    s.images.push_back(std::move(image));
  }
  return s;
}

RenderSummary readRenderSummary(const std::filesystem::path& path) {
  return parseRenderSummary(readFile(path), path.string());
}

}  // namespace aff
