#include "pipeline/io/pair_pose_json.h"

#include <nlohmann/json.hpp>

#include "pipeline/core/error.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/json_fields.h"

namespace aff {

std::string formatPairPose(const PairPose& p) {
  std::vector<double> rowMajor;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) rowMajor.push_back(p.pose(r, c));
  nlohmann::json j = {{"pair", p.pair},
                      {"category", p.category},
                      {"query", p.query},
                      {"scene", p.scene},
                      {"pose", rowMajor},
                      {"pose_frame", "query object frame -> scene object frame, row-major 4x4"},
                      {"clearance", p.clearance},
                      {"penetration", p.penetration},
                      {"tolerance", p.tolerance},
                      {"contact_heights", {p.contactLow, p.contactHigh}},
                      {"source_file", p.sourceFile}};
  if (p.reference) j["reference"] = {p.reference->x(), p.reference->y(), p.reference->z()};
  if (p.focus)
    j["focus"] = {{"center", {p.focus->center.x(), p.focus->center.y(), p.focus->center.z()}},
                  {"radius", p.focus->radius},
                  {"share", p.focus->share}};
  if (p.focus && p.focus->streamRadius > 0)
    j["focus"]["stream"] = {{"top", {p.focus->streamTop.x(), p.focus->streamTop.y(), p.focus->streamTop.z()}},
                            {"radius", p.focus->streamRadius}};
  if (p.focus && p.focus->probeRadius > 0)
    j["focus"]["probe"] = {{"top", {p.focus->probeTop.x(), p.focus->probeTop.y(), p.focus->probeTop.z()}},
                           {"length", p.focus->probeLength},
                           {"radius", p.focus->probeRadius},
                           {"share", p.focus->probeShare}};
  if (p.floor) j["floor"] = true;
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void writePairPose(const std::filesystem::path& path, const PairPose& p) { writeFileAtomic(path, formatPairPose(p)); }

PairPose readPairPose(const std::filesystem::path& path) {
  const std::string name = path.string();
  const nlohmann::json doc = parseJson(readFile(path), name);
  const JsonField top{doc, "", name};
  PairPose p;
  p.pair = top.at("pair").text();
  p.category = top.at("category").text();
  p.query = top.at("query").text();
  p.scene = top.at("scene").text();
  const JsonField pose = top.at("pose");
  if (pose.size() != 16) pose.fail("expected 16 numbers (a 4x4 matrix, row-major), got " + std::to_string(pose.size()));
  for (int k = 0; k < 16; ++k) p.pose(k / 4, k % 4) = pose.at(std::size_t(k)).number();
  p.clearance = top.at("clearance").number();
  p.penetration = top.at("penetration").number();
  p.tolerance = top.at("tolerance").number();
  const JsonField contact = top.at("contact_heights");
  if (contact.size() != 2) contact.fail("expected 2 numbers (lowest, highest), got " + std::to_string(contact.size()));
  p.contactLow = contact.at(0).number();
  p.contactHigh = contact.at(1).number();
  if (!(p.contactLow >= 0 && p.contactLow <= p.contactHigh && p.contactHigh <= 1))
    contact.fail("expected 0 <= lowest <= highest <= 1, got " + std::to_string(p.contactLow) + ", " +
                 std::to_string(p.contactHigh));
  p.sourceFile = top.at("source_file").text();
  if (top.has("reference")) p.reference = top.at("reference").vector<3>();
  if (top.has("focus")) {
    const JsonField focus = top.at("focus");
    PairFocus f;
    f.center = focus.at("center").vector<3>();
    f.radius = focus.at("radius").number();
    f.share = focus.at("share").number();
    if (!(f.radius > 0)) focus.at("radius").fail("expected a radius > 0, got " + std::to_string(f.radius));
    if (!(f.share > 0 && f.share < 1)) focus.at("share").fail("expected 0 < share < 1, got " + std::to_string(f.share));
    if (focus.has("stream")) {
      const JsonField stream = focus.at("stream");
      f.streamTop = stream.at("top").vector<3>();
      f.streamRadius = stream.at("radius").number();
      if (!(f.streamRadius > 0))
        stream.at("radius").fail("expected a radius > 0, got " + std::to_string(f.streamRadius));
    }
    if (focus.has("probe")) {
      const JsonField probe = focus.at("probe");
      f.probeTop = probe.at("top").vector<3>();
      f.probeLength = probe.at("length").number();
      f.probeRadius = probe.at("radius").number();
      f.probeShare = probe.at("share").number();
      if (!(f.probeLength > 0)) probe.at("length").fail("expected a length > 0, got " + std::to_string(f.probeLength));
      if (!(f.probeRadius > 0)) probe.at("radius").fail("expected a radius > 0, got " + std::to_string(f.probeRadius));
      if (!(f.probeShare > 0 && f.share + f.probeShare < 1))
        probe.at("share").fail("expected 0 < share and share + focus.share < 1, got " + std::to_string(f.probeShare));
    }
    p.focus = f;
  }
  if (top.has("floor")) p.floor = top.at("floor").boolean();
  return p;
}

}  // namespace aff
