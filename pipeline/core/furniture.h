// A piece of furniture from a real catalogue model and what it affords, in its object frame
// (metres, +Z up, bounding box centred on x = y = 0, bottom at z = 0). assets.objects derives it
// from a furniture YAML (configs/furniture/) and the built mesh and writes it as
// `<name>_furniture.json` (pipeline/io/furniture_json.h); synthesize.scenes furnishes rooms with it
// (`furniture: unseen`) and turns its regions into the scene's ground truth.
#pragma once

#include <string>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

/// One afforded region of a piece of furniture.
struct AffordedRegion {
  std::string category;  // Sit, Place, Hang, Fill, Ride
  /// What the region is: `surface` (a horizontal top: a seat, a table top, a shelf board, a
  /// vehicle's seat), `bar` (what a thing hangs from, along `from`..`to`) or `basin` (a sink's
  /// basin, with the `outlet` of its tap above it).
  std::string shape = "surface";
  Vec3d min = Vec3d::Zero(), max = Vec3d::Zero();  // its box; a surface's min.z = max.z = its height
  Vec3d from = Vec3d::Zero(), to = Vec3d::Zero();  // bar: its axis
  Vec3d outlet = Vec3d::Zero();                    // basin: where the water comes out
  double clearance = 0;                            // surface: free height above it; 0: unbounded
};

/// A furniture model: its kind, how it stands in a room and its afforded regions.
struct FurnitureModel {
  std::string name;   // the object's name (its YAML's)
  std::string model;  // the catalogue's id of the CAD model ("Blend Swap CC-0#thonet")
  std::string kind;   // chair, armchair, stool, bench, sofa, bed, table, desk, counter, shelf, rack, sink, vehicle
  std::string mount = "floor";  // floor, or wall (hung on a wall, its back, +y, against it)
  double mountHeight = 0;       // wall: the height of its bottom, metres
  bool againstWall = false;     // floor: stands with its back (+y) to a wall
  Vec3d size = Vec3d::Zero();   // its bounding box
  std::vector<AffordedRegion> regions;
};

/// The kinds of furniture synthesize.scenes knows, in the order it documents them.
const std::vector<std::string>& furnitureKinds();

/// Where a kind's horizontal afforded surfaces are looked for on its model, and what they afford.
struct SurfaceSearch {
  std::string category;       // what they afford (Sit, Place, Ride); empty: the kind has none (rack, sink)
  double zLo = 0, zHi = 0;    // heights, metres, in the object frame
  double minArea = 0.04;      // m^2: smaller patches are not a place (a chair's stretcher, an armrest's end)
  double minWidth = 0.15;     // metres: the narrower side of a place's box (a sofa's arm is no seat)
  double minClearance = 0.1;  // metres of free height above a surface (a cabinet's board under the next)
  bool all = false;           // every surface found (shelf boards, a sofa's cushions), else the largest
  double cell = 0.02;         // metres: the footprint grid the surfaces are traced on
};

/// The search a furniture kind uses by default. Throws aff::Error for an unknown kind.
SurfaceSearch defaultSurfaceSearch(const std::string& kind);

/// The horizontal surfaces of an outward-facing mesh (object frame) that `search` describes: faces
/// whose normal is within about 25 degrees of up, grouped into layers of contiguous centimetre
/// heights; of each layer's footprint on a grid of `cell`, the cells with no downward face of the
/// mesh less than minClearance above them, joined into parts across gaps of up to two cells (a
/// slatted seat is one place); a part covering minArea, its box minWidth across, is a surface. Each comes back as a
/// `surface` region of `search.category` (its box the part's cells, its height the mean of its faces' heights weighted
/// by area, its clearance the least over its cells, 0 for none), ordered by height, then x, then y. Deterministic.
std::vector<AffordedRegion> findHorizontalSurfaces(const Mesh& mesh, const SurfaceSearch& search);

}  // namespace aff
