#include "pipeline/io/pair_pose_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "pipeline/core/error.h"
#include "pipeline/io/atomic_file.h"

namespace aff {

std::string formatPairPose(const PairPose& p) {
  std::vector<double> rowMajor;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) rowMajor.push_back(p.pose(r, c));
  nlohmann::json j = {
      {"pair", p.pair},           {"category", p.category},
      {"query", p.query},         {"scene", p.scene},
      {"pose", rowMajor},         {"pose_frame", "query object frame -> scene object frame, row-major 4x4"},
      {"clearance", p.clearance}, {"penetration", p.penetration},
      {"tolerance", p.tolerance}, {"source_file", p.sourceFile}};
  if (p.reference) j["reference"] = {p.reference->x(), p.reference->y(), p.reference->z()};
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void writePairPose(const std::filesystem::path& path, const PairPose& p) { writeFileAtomic(path, formatPairPose(p)); }

PairPose readPairPose(const std::filesystem::path& path) {
  const std::string name = path.string();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readFile(path));
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(name + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw Error(name + ": expected a JSON object");
  auto at = [&](const char* key) -> const nlohmann::json& {
    if (!j.contains(key)) throw Error(name + ": " + key + ": missing");
    return j.at(key);
  };
  auto text = [&](const char* key) {
    if (!at(key).is_string()) throw Error(name + ": " + key + ": expected a string");
    return at(key).get<std::string>();
  };
  auto number = [&](const nlohmann::json& v, const std::string& key) {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      throw Error(name + ": " + key + ": expected a finite number");
    return v.get<double>();
  };
  PairPose p;
  p.pair = text("pair");
  p.category = text("category");
  p.query = text("query");
  p.scene = text("scene");
  const auto& pose = at("pose");
  if (!pose.is_array() || pose.size() != 16) throw Error(name + ": pose: expected 16 numbers (row-major 4x4)");
  for (int k = 0; k < 16; ++k) p.pose(k / 4, k % 4) = number(pose[std::size_t(k)], "pose[" + std::to_string(k) + "]");
  p.clearance = number(at("clearance"), "clearance");
  p.penetration = number(at("penetration"), "penetration");
  p.tolerance = number(at("tolerance"), "tolerance");
  p.sourceFile = text("source_file");
  if (j.contains("reference")) {
    const auto& r = j.at("reference");
    if (!r.is_array() || r.size() != 3) throw Error(name + ": reference: expected [x, y, z]");
    p.reference = Vec3d(number(r[0], "reference[0]"), number(r[1], "reference[1]"), number(r[2], "reference[2]"));
  }
  return p;
}

}  // namespace aff
