// The `furniture:` section of a furniture YAML (configs/furniture/, roles [furniture]): the kind,
// the catalogue model, how it stands in a room, and the afforded regions a person marked on it
// (a rack's bars, a sink's basin and outlet). The horizontal surfaces (seats, tops, boards, a
// saddle) are found on the built mesh by furnitureOf(), with the kind's search or the YAML's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pipeline/core/furniture.h"
#include "pipeline/engine/config_node.h"

namespace aff {

struct FurnitureSpec {
  std::string kind;                           // one of furnitureKinds()
  std::string model;                          // the catalogue's id of the CAD model
  std::string mount = "floor";                // floor or wall
  double mountHeight = 0;                     // wall: the height of its bottom, metres
  bool againstWall = false;                   // floor: its back (+y) to a wall
  std::vector<double> band;                   // [lo, hi]: heights to look for surfaces between (empty: the kind's)
  double minArea = 0;                         // m^2 (0: the kind's)
  std::vector<AffordedRegion> surfaces;       // marked by hand: they replace the search (a bicycle's saddle)
  std::vector<std::pair<Vec3d, Vec3d>> bars;  // Hang: each bar's axis, object frame
  std::optional<AffordedRegion> basin;        // Fill: the basin (min, max) and the outlet
};

/// Reads the section; problems go to `diag` with file:line:col, under `context` ("object 'x'").
FurnitureSpec readFurnitureSpec(const ConfigNode& node, const std::string& context, Diagnostics& diag);

/// The furniture model of an object built as `mesh` (object frame): the YAML's regions and the
/// surfaces found on the mesh. `name` is the object's name.
FurnitureModel furnitureOf(const std::string& name, const FurnitureSpec& spec, const Mesh& mesh);

}  // namespace aff
