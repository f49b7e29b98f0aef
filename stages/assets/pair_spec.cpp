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

// The focus map: a sphere on the scene object and the share of keypoints drawn from it.
void readFocus(const ConfigNode& node, const std::string& context, Diagnostics& diag, PairFocus& focus) {
  std::vector<double> center;
  OptionTable t;
  t.add("center", &center, {}, "The sphere's centre [x, y, z] in the scene object frame, metres.")
      .required()
      .sizeBetween(3, 3)
      .atLeast(-10)
      .atMost(10);
  t.add("radius", &focus.radius, 0.05, "The sphere's radius, metres.").greaterThan(0).atMost(1);
  t.add("share", &focus.share, 0.3,
        "The share of the keypoints drawn from the IBS points whose provenance vectors "
        "end in the sphere.")
      .greaterThan(0)
      .atMost(0.9);
  ConfigNode stream, probe;
  t.add("probe", &probe,
        "Free space the affordance needs (Hang, an object resting on top of the bar: under the bar; Fill: in "
        "front of the outlet), a vertical cylinder sampled as part of the query at training, with a share of the "
        "keypoints.")
      .describedAs("a map of top, length, radius, share");
  t.add("stream", &stream,
        "Fill: the water stream, a vertical cylinder from its top (below the outlet) down to the query's top, "
        "sampled as part of the query at training.")
      .describedAs("a map of top, radius");
  t.apply(node, node.loc, context, diag, "focus", "key");
  if (center.size() == 3) focus.center = vec(center);
  if (stream.isMap()) {
    std::vector<double> top;
    OptionTable st;
    st.add("top", &top, {}, "The stream's top [x, y, z] in the scene object frame (below the outlet), metres.")
        .required()
        .sizeBetween(3, 3)
        .atLeast(-10)
        .atMost(10);
    st.add("radius", &focus.streamRadius, 0.006, "The stream's radius, metres.").greaterThan(0).atMost(0.05);
    st.apply(stream, stream.loc, context, diag, "focus.stream", "key");
    if (top.size() == 3) focus.streamTop = vec(top);
  } else if (t.given("stream")) {
    diag.error(t.locationOf("stream"), context + ": focus.stream: " + stream.describe() + " is " + stream.kindName() +
                                           ", not a map (allowed: a map of top, radius)");
  }
  if (probe.isMap()) {
    std::vector<double> top;
    OptionTable pt;
    pt.add("top", &top, {},
           "The probe's top [x, y, z] in the scene object frame (below the bar or beside the outlet), metres.")
        .required()
        .sizeBetween(3, 3)
        .atLeast(-10)
        .atMost(10);
    pt.add("length", &focus.probeLength, 0.1, "How far the probe reaches down from its top, metres.")
        .greaterThan(0)
        .atMost(1);
    pt.add("radius", &focus.probeRadius, 0.01, "The probe's radius, metres.").greaterThan(0).atMost(0.05);
    pt.add("share", &focus.probeShare, 0.2, "The share of the keypoints drawn from the IBS points nearest the probe.")
        .greaterThan(0)
        .atMost(0.5);
    pt.apply(probe, probe.loc, context, diag, "focus.probe", "key");
    if (top.size() == 3) focus.probeTop = vec(top);
    if (pt.valid("share") && t.valid("share") && focus.share + focus.probeShare > 0.9)
      diag.error(pt.locationOf("share"), context + ": focus.probe.share: " + std::to_string(focus.probeShare) +
                                             " and focus.share " + std::to_string(focus.share) +
                                             " leave too few keypoints to the rest (allowed: together <= 0.9)");
  } else if (t.given("probe")) {
    diag.error(t.locationOf("probe"), context + ": focus.probe: " + probe.describe() + " is " + probe.kindName() +
                                          ", not a map (allowed: a map of top, length, radius, share)");
  }
}

}  // namespace

PairSpec loadPairSpec(const fs::path& file) {
  const ConfigNode root = loadYamlMap(file, "pair");
  Diagnostics diag;
  PairSpec spec;
  spec.file = file.string();
  const std::string stem = file.stem().string();
  const std::string context = "pair '" + stem + "'";
  ConfigNode pose, focus;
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
  t.add("focus", &focus,
        "The part of the scene object that makes the affordance (Fill: the tap's outlet, Hang: the bar) and the "
        "share of keypoints drawn from it (not in the paper).")
      .describedAs("a map of center, radius, share");
  t.add("floor", &spec.floor, false,
        "The scene object stands on a floor that the query rests on too (Sit: the feet); training adds the floor "
        "to the scene object (not in the paper).");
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
  if (focus.isMap()) {
    PairFocus f;
    readFocus(focus, context, diag, f);
    spec.focus = f;
  } else if (t.given("focus")) {
    diag.error(t.locationOf("focus"), context + ": focus: " + focus.describe() + " is " + focus.kindName() +
                                          ", not a map (allowed: a map of center, radius, share)");
  }
  diag.throwIfAny();
  return spec;
}

std::vector<fs::path> listPairFiles(const fs::path& folder) { return listFiles(folder, ".yaml", "pair"); }

}  // namespace aff
