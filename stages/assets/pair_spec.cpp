#include "stages/assets/pair_spec.h"

#include <algorithm>
#include <cmath>

#include "pipeline/core/error.h"
#include "pipeline/engine/config.h"
#include "pipeline/io/atomic_file.h"

namespace aff {
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kCategories = {"Fill", "Hang", "Place", "Ride", "Sit"};

class Reader {
 public:
  Reader(const std::string& context, Diagnostics& diag) : context_(context), diag_(diag) {}

  void keys(const ConfigNode& map, const std::string& path, const std::vector<std::string>& allowed) {
    for (const auto& e : map.entries)
      if (std::find(allowed.begin(), allowed.end(), e.key) == allowed.end()) {
        const std::string near = closestMatch(e.key, allowed);
        error(e.keyLoc, path + e.key,
              "unknown key '" + e.key + "' (allowed: " + joinList(allowed) + ")" +
                  (near.empty() ? "" : "; did you mean '" + near + "'?"));
      }
  }
  std::string text(const ConfigNode& map, const std::string& key, const std::string& path) {
    const ConfigEntry* e = map.find(key);
    if (!e) return error(map.loc, path + key, "required key is missing"), std::string();
    if (!e->node.isScalar() || e->node.scalar.empty())
      return error(e->node.loc, path + key, e->node.describe() + " is not a name"), std::string();
    return e->node.scalar;
  }
  std::optional<double> number(const ConfigNode& n, const std::string& path) {
    const auto v = n.number();
    if (!v) error(n.loc, path, n.describe() + " is not a number");
    return v;
  }
  /// [x, y] or [x, y, z]; returns the number of values read (0 on error).
  int point(const ConfigNode& n, const std::string& path, Vec3d& out, double limit = 10.0) {
    if (!n.isSequence() || n.items.size() < 2 || n.items.size() > 3) {
      error(n.loc, path, n.describe() + " is not allowed (allowed: [x, y] or [x, y, z] in metres)");
      return 0;
    }
    for (std::size_t k = 0; k < n.items.size(); ++k) {
      out[int(k)] = number(n.items[k], path).value_or(0);
      if (std::abs(out[int(k)]) > limit)
        error(n.items[k].loc, path,
              n.items[k].describe() + (limit == 10.0
                                           ? " is out of range (allowed: coordinates within 10 m; metres, not mm)"
                                           : " is out of range (allowed: angles within 360 degrees)"));
    }
    return int(n.items.size());
  }
  void error(const SourceLoc& loc, const std::string& path, const std::string& message) {
    diag_.error(loc, context_ + ": " + path + ": " + message);
  }

 private:
  const std::string& context_;
  Diagnostics& diag_;
};

}  // namespace

PairSpec loadPairSpec(const fs::path& file) {
  const ConfigNode root = loadYamlMap(file, "pair");
  Diagnostics diag;
  PairSpec spec;
  spec.file = file.string();
  const std::string stem = file.stem().string();
  const std::string context = "pair '" + stem + "'";
  Reader r(context, diag);
  r.keys(root, "", {"pair", "category", "query", "scene", "pose", "tolerance", "max_penetration", "reference"});
  spec.pair = r.text(root, "pair", "");
  if (!spec.pair.empty() && spec.pair != stem)
    r.error(root.find("pair")->node.loc, "pair",
            "'" + spec.pair + "' does not match the file name (allowed: '" + stem + "')");
  spec.category = r.text(root, "category", "");
  if (!spec.category.empty() && std::find(kCategories.begin(), kCategories.end(), spec.category) == kCategories.end())
    r.error(root.find("category")->node.loc, "category",
            "'" + spec.category + "' is not allowed (allowed: " + joinList(kCategories) + ")");
  spec.query = r.text(root, "query", "");
  spec.scene = r.text(root, "scene", "");
  if (!spec.category.empty() && !spec.query.empty() && spec.pair != spec.category + "-" + spec.query)
    r.error(root.find("pair")->node.loc, "pair",
            "'" + spec.pair + "' is not named after its category and query object (allowed: '" + spec.category + "-" +
                spec.query + "')");
  auto positive = [&](const char* key, double& target, double max) {
    if (const ConfigEntry* e = root.find(key)) {
      const auto v = r.number(e->node, key);
      if (v && (*v <= 0 || *v > max))
        r.error(e->node.loc, key,
                e->node.describe() +
                    " is out of range (allowed: a number > 0 and <= " + std::to_string(max).substr(0, 4) + ", metres)");
      else if (v)
        target = *v;
    }
  };
  positive("tolerance", spec.tolerance, 0.02);
  positive("max_penetration", spec.maxPenetration, 0.01);
  if (const ConfigEntry* e = root.find("reference")) {
    Vec3d p = Vec3d::Zero();
    if (r.point(e->node, "reference", p) == 3)
      spec.reference = p;
    else if (e->node.isSequence() && e->node.items.size() == 2)
      r.error(e->node.loc, "reference", "needs three coordinates (allowed: [x, y, z] in the scene object frame)");
  }
  const ConfigEntry* pose = root.find("pose");
  if (!pose || !pose->node.isMap()) {
    diag.error(pose ? pose->node.loc : root.loc, context +
                                                     ": pose: required map is missing (allowed: {rotate, anchor, "
                                                     "target, drop, gap})");
  } else {
    const ConfigNode& p = pose->node;
    r.keys(p, "pose.", {"rotate", "anchor", "target", "drop", "gap"});
    PoseRecipe& recipe = spec.pose;
    if (const ConfigEntry* e = p.find("rotate")) {
      if (r.point(e->node, "pose.rotate", recipe.rotateDegrees, 360.0) != 3 && e->node.isSequence() &&
          e->node.items.size() == 2)
        r.error(e->node.loc, "pose.rotate", "needs three angles (allowed: [about X, about Y, about Z] in degrees)");
    }
    int anchorDims = 2, targetDims = 2;
    if (const ConfigEntry* e = p.find("anchor")) anchorDims = r.point(e->node, "pose.anchor", recipe.anchor);
    if (const ConfigEntry* e = p.find("target")) targetDims = r.point(e->node, "pose.target", recipe.target);
    recipe.heightGiven = anchorDims == 3 && targetDims == 3;
    if ((anchorDims == 3) != (targetDims == 3))
      r.error(p.loc, "pose",
              "anchor and target must both give a height or neither (got " + std::to_string(anchorDims) + " and " +
                  std::to_string(targetDims) + " coordinates)");
    if (const ConfigEntry* e = p.find("drop")) {
      if (e->node.isScalar() && (e->node.scalar == "true" || e->node.scalar == "false"))
        recipe.drop = e->node.scalar == "true";
      else
        r.error(e->node.loc, "pose.drop", e->node.describe() + " is not a boolean (allowed: true or false)");
    }
    if (!recipe.drop && !recipe.heightGiven)
      r.error(p.loc, "pose", "without drop, anchor and target must give heights (allowed: [x, y, z] for both)");
    if (const ConfigEntry* e = p.find("gap")) {
      const auto v = r.number(e->node, "pose.gap");
      if (v && (*v < 0 || *v > 0.01))
        r.error(e->node.loc, "pose.gap",
                e->node.describe() + " is out of range (allowed: a number >= 0 and <= 0.01, metres)");
      else if (v)
        recipe.gap = *v;
    }
  }
  diag.throwIfAny();
  return spec;
}

std::vector<fs::path> listPairFiles(const fs::path& folder) { return listFiles(folder, ".yaml", "pair"); }

}  // namespace aff
