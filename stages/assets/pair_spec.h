// Affordance-object pairs: one YAML per pair under configs/affordances/ (`Place-mug.yaml`) naming the
// query object, the training scene object and how the query is posed against it in real use.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/core/pair_pose.h"
#include "pipeline/core/types.h"

namespace aff {

/// How the training pose is found. The query (in its object frame) is rotated, moved so that its
/// `anchor` lies over the scene object's `target`, then, with `drop`, lowered along -Z until it comes
/// within `gap` of the scene object. When anchor and target both give a height the drop starts there
/// (a loop threaded on a bar, an object inside a basin); otherwise it starts just above the scene.
struct PoseRecipe {
  Vec3d rotateDegrees = Vec3d::Zero();  // about X, then Y, then Z
  Vec3d anchor = Vec3d::Zero();         // in the rotated query frame
  Vec3d target = Vec3d::Zero();         // in the scene object frame
  bool heightGiven = false;             // anchor and target both have z
  bool drop = true;
  double gap = 0.001;
};

struct PairSpec {
  std::string file;
  std::string pair;      // "Place-mug"
  std::string category;  // Place, Fill, Hang, Sit, Ride
  std::string query;     // object name
  std::string scene;     // object name
  PoseRecipe pose;
  double tolerance = 0.005;  // the posed objects must come within this distance of each other
  double maxPenetration = 0.002;
  std::optional<Vec3d> reference;  // optional reference point in the scene object frame
  // Where the query may touch the scene object (fractions of its height), in place of the category's
  // rule (relationProblem); for a pair whose relation the rule does not describe.
  std::optional<std::pair<double, double>> contactHeights;
  // The part of the scene object that defines the affordance and the share of keypoints drawn there.
  std::optional<PairFocus> focus;
  // The scene object stands on a floor that the query rests on too (Sit: the feet); training adds it.
  bool floor = false;
};

/// Loads and checks a pair YAML. Throws ConfigError listing every problem with file:line:col.
PairSpec loadPairSpec(const std::filesystem::path& file);

/// The pair YAMLs in `folder`, sorted. Throws aff::Error if the folder does not exist.
std::vector<std::filesystem::path> listPairFiles(const std::filesystem::path& folder);

}  // namespace aff
