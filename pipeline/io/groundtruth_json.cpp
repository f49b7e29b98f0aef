#include "pipeline/io/groundtruth_json.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "pipeline/core/error.h"
#include "pipeline/core/prediction.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/json_fields.h"

namespace aff {
namespace {
using nlohmann::json;

json vec(const Vec3d& v) { return {v.x(), v.y(), v.z()}; }
json vec(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

}  // namespace

std::string groundTruthFileName(const std::string& scene) { return scene + "_groundtruth.json"; }

std::string formatGroundTruth(const SceneGroundTruth& t) {
  json objects = json::array(), placed = json::array(), surfaces = json::array();
  for (const auto& b : t.objects) objects.push_back({{"name", b.name}, {"min", vec(b.min)}, {"max", vec(b.max)}});
  for (const auto& p : t.libraryObjects) {
    std::vector<double> pose;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) pose.push_back(p.pose(r, c));
    placed.push_back({{"object", p.object},
                      {"model", p.model},
                      {"on", p.on},
                      {"affordance", p.affordance},
                      {"pose", pose},
                      {"min", vec(p.min)},
                      {"max", vec(p.max)}});
  }
  for (const auto& s : t.surfaces) {
    json j = {{"object", s.object}, {"affordance", s.affordance}, {"height", s.height},
              {"min", vec(s.min)},  {"max", vec(s.max)},          {"shape", s.shape}};
    if (!s.model.empty()) j["model"] = s.model;
    if (s.shape == "bar") j["from"] = vec(s.from), j["to"] = vec(s.to);
    if (s.shape == "basin") j["outlet"] = vec(s.outlet);
    surfaces.push_back(j);
  }
  const json truth = {
      {"scene", t.scene},         {"scene_type", t.sceneType},
      {"frame", t.frame},         {"room", {{"width", t.width}, {"depth", t.depth}, {"height", t.height}}},
      {"furniture", t.furniture}, {"surface_noise", t.surfaceNoise},
      {"objects", objects},       {"library_objects", placed},
      {"surfaces", surfaces}};
  return truth.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

void writeGroundTruth(const std::filesystem::path& path, const SceneGroundTruth& truth) {
  writeFileAtomic(path, formatGroundTruth(truth));
}

namespace {
std::string unknownCategory(const std::string& name) {
  std::string allowed;
  for (const auto& c : affordanceCategories()) allowed += (allowed.empty() ? "" : ", ") + c;
  return "'" + name + "' is not an affordance category (allowed: " + allowed + ")";
}
}  // namespace

SceneGroundTruth parseGroundTruth(const std::string& text, const std::string& name) {
  const json doc = parseJson(text, name);
  const JsonField top{doc, "", name};
  SceneGroundTruth t;
  t.scene = top.at("scene").text();
  t.sceneType = top.at("scene_type").text();
  t.frame = top.at("frame").text();
  const JsonField room = top.at("room");
  t.width = room.at("width").number();
  t.depth = room.at("depth").number();
  t.height = room.at("height").number();
  // Written since the unseen furniture; older files are of the project's boxes, without added noise.
  if (top.has("furniture")) t.furniture = top.at("furniture").text();
  if (t.furniture != "boxes" && t.furniture != "unseen")
    top.at("furniture").fail("expected boxes or unseen, got '" + t.furniture + "'");
  if (top.has("surface_noise")) t.surfaceNoise = top.at("surface_noise").number();
  const JsonField objects = top.at("objects");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const JsonField o = objects.at(i);
    t.objects.push_back({o.at("name").text(), o.at("min").vector<3>(), o.at("max").vector<3>()});
  }
  const JsonField placed = top.at("library_objects");
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const JsonField o = placed.at(i);
    SceneGroundTruth::PlacedObject p;
    p.object = o.at("object").text();
    p.on = o.at("on").text();
    p.affordance = o.at("affordance").text();
    if (!p.affordance.empty() && !isAffordanceCategory(p.affordance))
      o.at("affordance").fail(unknownCategory(p.affordance));
    if (o.has("model")) p.model = o.at("model").text();
    const JsonField pose = o.at("pose");
    if (pose.size() != 16)
      pose.fail("expected 16 numbers (a 4x4 matrix, row-major), got " + std::to_string(pose.size()));
    for (int k = 0; k < 16; ++k) p.pose(k / 4, k % 4) = pose.at(std::size_t(k)).number();
    p.min = o.at("min").vector<3>();
    p.max = o.at("max").vector<3>();
    t.libraryObjects.push_back(std::move(p));
  }
  const JsonField surfaces = top.at("surfaces");
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const JsonField s = surfaces.at(i);
    SceneGroundTruth::Surface out{s.at("object").text(), s.at("affordance").text(), s.at("height").number(),
                                  s.at("min").vector<2>(), s.at("max").vector<2>()};
    if (!isAffordanceCategory(out.affordance)) s.at("affordance").fail(unknownCategory(out.affordance));
    // The aligned frame has its floor at z = 0: a surface far under it or over the ceiling is not in
    // this room (a height in millimetres, a wrong frame), and would be counted as never reached.
    if (!(out.height >= -0.5 && out.height <= t.height + 0.5)) {
      char why[160];
      std::snprintf(why, sizeof why, "%g m lies outside the room (its floor at 0 m, its ceiling at %g m)", out.height,
                    t.height);
      s.at("height").fail(why);
    }
    if (s.has("shape")) out.shape = s.at("shape").text();
    if (out.shape != "surface" && out.shape != "bar" && out.shape != "basin")
      s.at("shape").fail("expected surface, bar or basin, got '" + out.shape + "'");
    if (s.has("model")) out.model = s.at("model").text();
    if (out.shape == "bar") out.from = s.at("from").vector<3>(), out.to = s.at("to").vector<3>();
    if (out.shape == "basin") out.outlet = s.at("outlet").vector<3>();
    t.surfaces.push_back(std::move(out));
  }
  return t;
}

SceneGroundTruth readGroundTruth(const std::filesystem::path& path) {
  return parseGroundTruth(readFile(path), path.string());
}

}  // namespace aff
