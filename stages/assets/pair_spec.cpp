#include "stages/assets/pair_spec.h"

#include <algorithm>
#include <cmath>

#include "pipeline/core/error.h"
#include "pipeline/engine/config.h"
#include "pipeline/engine/options.h"
#include "pipeline/io/atomic_file.h"

namespace aff {
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kCategories = {"Fill", "Hang", "Place", "Ride", "Sit"};

Vec3d vec(const std::vector<double>& v) { return Vec3d(v[0], v[1], v.size() > 2 ? v[2] : 0.0); }

// The pose recipe's map, read by the same option tables as stage options.
void readPose(const ConfigNode& node, const std::string& context, Diagnostics& diag, PoseRecipe& recipe) {
  std::vector<double> rotate, anchor, target;
  OptionTable t;
  t.add("rotate", &rotate, {0, 0, 0}, "Rotation about X, then Y, then Z, degrees.")
      .sizeBetween(3, 3)
      .atLeast(-360)
      .atMost(360);
  t.add("anchor", &anchor, {0, 0}, "The query's point placed over the target: [x, y] or [x, y, z], metres.")
      .sizeBetween(2, 3)
      .atLeast(-10)
      .atMost(10);
  t.add("target", &target, {0, 0}, "Where on the scene object: [x, y] or [x, y, z], metres.")
      .sizeBetween(2, 3)
      .atLeast(-10)
      .atMost(10);
  t.add("drop", &recipe.drop, true, "Lower the query along -Z until it comes within gap of the scene object.");
  t.add("gap", &recipe.gap, 0.001, "Clearance left by the drop, metres.").atLeast(0).atMost(0.01);
  t.apply(node, node.loc, context, diag, "pose", "key");
  recipe.rotateDegrees = vec(rotate);
  recipe.anchor = vec(anchor);
  recipe.target = vec(target);
  recipe.heightGiven = anchor.size() == 3 && target.size() == 3;
  if (t.valid("anchor") && t.valid("target") && (anchor.size() == 3) != (target.size() == 3))
    diag.error(node.loc, context + ": pose: anchor and target must both give a height or neither (got " +
                             std::to_string(anchor.size()) + " and " + std::to_string(target.size()) + " coordinates)");
  if (t.valid("anchor") && t.valid("target") && t.valid("drop") && !recipe.drop && !recipe.heightGiven)
    diag.error(node.loc,
               context + ": pose: without drop, anchor and target must give heights (allowed: [x, y, z] for both)");
}

}  // namespace

PairSpec loadPairSpec(const fs::path& file) {
  const ConfigNode root = loadYamlMap(file, "pair");
  Diagnostics diag;
  PairSpec spec;
  spec.file = file.string();
  const std::string stem = file.stem().string();
  const std::string context = "pair '" + stem + "'";
  ConfigNode pose;
  std::vector<double> reference, contact;
  OptionTable t;
  t.add("pair", &spec.pair, "", "The pair's name: <category>-<query>, the file's name.").required().nonEmpty();
  t.add("category", &spec.category, "", "The affordance.").required().oneOf(kCategories);
  t.add("query", &spec.query, "", "The query object's name in the library.").required().nonEmpty();
  t.add("scene", &spec.scene, "", "The training scene object's name in the library.").required().nonEmpty();
  t.add("pose", &pose, "How the query is posed against the scene object.")
      .required()
      .describedAs("a map of rotate, anchor, target, drop, gap");
  t.add("tolerance", &spec.tolerance, 0.005, "The posed objects must come within this distance, metres.")
      .greaterThan(0)
      .atMost(0.02);
  t.add("max_penetration", &spec.maxPenetration, 0.002, "How deep the posed objects may interpenetrate, metres.")
      .greaterThan(0)
      .atMost(0.01);
  t.add("reference", &reference, {}, "The reference point [x, y, z] in the scene object frame, metres.")
      .sizeBetween(3, 3)
      .atLeast(-10)
      .atMost(10);
  t.add("contact_heights", &contact, {},
        "Where the query may touch the scene object, [lowest, highest] as fractions of its height, in place of "
        "the category's rule (say why in the YAML).")
      .sizeBetween(2, 2)
      .atLeast(0)
      .atMost(1);
  t.apply(root, root.loc, context, diag, "", "key");
  if (!spec.pair.empty() && spec.pair != stem)
    diag.error(t.locationOf("pair"),
               context + ": pair: '" + spec.pair + "' does not match the file name (allowed: '" + stem + "')");
  if (!spec.category.empty() && !spec.query.empty() && spec.pair != spec.category + "-" + spec.query)
    diag.error(t.locationOf("pair"), context + ": pair: '" + spec.pair +
                                         "' is not named after its category and query object (allowed: '" +
                                         spec.category + "-" + spec.query + "')");
  if (reference.size() == 3) spec.reference = vec(reference);
  if (contact.size() == 2) {
    if (contact[0] > contact[1])
      diag.error(t.locationOf("contact_heights"), context + ": contact_heights: [" + std::to_string(contact[0]) + ", " +
                                                      std::to_string(contact[1]) +
                                                      "] is not [lowest, highest] (allowed: lowest <= highest)");
    spec.contactHeights = std::make_pair(contact[0], contact[1]);
  }
  if (pose.isMap())
    readPose(pose, context, diag, spec.pose);
  else if (t.given("pose"))
    diag.error(t.locationOf("pose"), context + ": pose: " + pose.describe() + " is " + pose.kindName() +
                                         ", not a map (allowed: a map of rotate, anchor, target, drop, gap)");
  diag.throwIfAny();
  return spec;
}

std::vector<fs::path> listPairFiles(const fs::path& folder) { return listFiles(folder, ".yaml", "pair"); }

}  // namespace aff
