// A pair's training pose as assets.pairs finds it (`<pair>.json`): the query object placed against
// its scene object, with how close they came. Read by training, and by the evaluation for the
// training relation; pipeline/io/pair_pose_json.h reads and writes the file.
#pragma once

#include <optional>
#include <string>

#include "pipeline/core/types.h"

namespace aff {

/// The part of the scene object that makes the affordance what it is (Fill: the tap's outlet; Hang:
/// the bar), a sphere in the scene object frame, and the share of the keypoints training draws from
/// the IBS points whose provenance vectors end in it. Not in the paper: see docs/departures.md.
struct PairFocus {
  Vec3d center = Vec3d::Zero();
  double radius = 0;  // metres, > 0
  double share = 0;   // in (0, 1)
  // Fill: the water stream, a vertical cylinder of this radius from `streamTop` (below the
  // outlet; scene object frame) down to the query's top, sampled as part of the query at training;
  // radius 0: none.
  Vec3d streamTop = Vec3d::Zero();
  double streamRadius = 0;
  // Free space the affordance needs (Hang, an object that rests on top of the bar, a cap: under the
  // bar; Fill: in front of the outlet, where a broad overhang would not leave it), a vertical
  // cylinder of this radius from `probeTop` (scene object frame) down `probeLength`, sampled as
  // part of the query at training, with `probeShare` of the keypoints drawn from the IBS points
  // nearest it; radius 0: none.
  Vec3d probeTop = Vec3d::Zero();
  double probeRadius = 0, probeLength = 0, probeShare = 0;
};

struct PairPose {
  std::string pair, category, query, scene;  // the query and scene objects' library names
  Mat4d pose = Mat4d::Identity();            // query object frame -> scene object frame
  double clearance = 0;                      // the objects' smallest distance at the pose, metres
  double penetration = 0;                    // max(0, -clearance)
  double tolerance = 0;                      // the largest clearance the pair allows
  // Where the query touches the scene object, as fractions of the query's height at the pose (0:
  // its lowest point, 1: its highest): the lowest and highest query vertex within the contact band.
  double contactLow = 0, contactHigh = 0;
  std::string sourceFile;          // the pair YAML
  std::optional<Vec3d> reference;  // the pair's reference point, when its YAML sets one
  std::optional<PairFocus> focus;  // the pair's focus, when its YAML sets one
  bool floor = false;              // training adds the floor the scene object stands on (Sit: the feet)
};

}  // namespace aff
