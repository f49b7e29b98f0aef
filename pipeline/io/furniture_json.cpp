#include "pipeline/io/furniture_json.h"

#include <algorithm>

#include "pipeline/core/prediction.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/json_fields.h"

namespace aff {
namespace {
using nlohmann::json;

json vec(const Vec3d& v) { return {v.x(), v.y(), v.z()}; }

const std::vector<std::string> kShapes = {"surface", "bar", "basin"};

bool oneOf(const std::string& s, const std::vector<std::string>& allowed) {
  return std::find(allowed.begin(), allowed.end(), s) != allowed.end();
}

}  // namespace

std::string formatFurniture(const FurnitureModel& m) {
  json regions = json::array();
  for (const auto& r : m.regions) {
    json j = {{"category", r.category}, {"shape", r.shape}, {"min", vec(r.min)}, {"max", vec(r.max)}};
    if (r.shape == "bar") j["from"] = vec(r.from), j["to"] = vec(r.to);
    if (r.shape == "basin") j["outlet"] = vec(r.outlet);
    if (r.shape == "surface") j["clearance"] = r.clearance;
    regions.push_back(j);
  }
  const json doc = {{"name", m.name},
                    {"model", m.model},
                    {"kind", m.kind},
                    {"mount", m.mount},
                    {"mount_height", m.mountHeight},
                    {"against_wall", m.againstWall},
                    {"size", vec(m.size)},
                    {"regions", regions}};
  return doc.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

void writeFurniture(const std::filesystem::path& path, const FurnitureModel& model) {
  writeFileAtomic(path, formatFurniture(model));
}

FurnitureModel parseFurniture(const std::string& text, const std::string& name) {
  const json doc = parseJson(text, name);
  const JsonField top{doc, "", name};
  FurnitureModel m;
  m.name = top.at("name").text();
  m.model = top.at("model").text();
  m.kind = top.at("kind").text();
  if (!oneOf(m.kind, furnitureKinds())) top.at("kind").fail("unknown kind '" + m.kind + "'");
  m.mount = top.at("mount").text();
  if (m.mount != "floor" && m.mount != "wall") top.at("mount").fail("expected floor or wall, got '" + m.mount + "'");
  m.mountHeight = top.at("mount_height").number();
  m.againstWall = top.at("against_wall").boolean();
  m.size = top.at("size").vector<3>();
  const JsonField regions = top.at("regions");
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const JsonField j = regions.at(i);
    AffordedRegion r;
    r.category = j.at("category").text();
    if (!isAffordanceCategory(r.category)) j.at("category").fail("unknown category '" + r.category + "'");
    r.shape = j.at("shape").text();
    if (!oneOf(r.shape, kShapes)) j.at("shape").fail("unknown shape '" + r.shape + "' (allowed: surface, bar, basin)");
    r.min = j.at("min").vector<3>();
    r.max = j.at("max").vector<3>();
    if ((r.min.array() > r.max.array()).any()) j.fail("min is above max on some axis");
    if (r.shape == "bar") r.from = j.at("from").vector<3>(), r.to = j.at("to").vector<3>();
    if (r.shape == "basin") r.outlet = j.at("outlet").vector<3>();
    if (r.shape == "surface") r.clearance = j.at("clearance").number();
    m.regions.push_back(r);
  }
  return m;
}

FurnitureModel readFurniture(const std::filesystem::path& path) {
  return parseFurniture(readFile(path), path.string());
}

}  // namespace aff
