// A synthetic room as synthesize.scenes builds it before it is meshed and scanned: walls and floor,
// furniture boxes, library objects and furniture models placed by a pose, and the places they
// afford. Shared by the box furnishing (scenes.cpp) and the unseen-furniture one (furnish.h).
#pragma once

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "pipeline/core/groundtruth.h"
#include "pipeline/core/types.h"

namespace aff {

struct RoomBox {
  std::string name;
  Vec3d min, max;
  Rgba8 color;
};

// An afforded place: a box's top (height, min..max in x-y), or a furniture model's region.
struct RoomSurface {
  std::string object;
  std::string affordance;
  double height;
  Vec3d min, max;
  double clearance = std::numeric_limits<double>::infinity();  // free height above it (a shelf's next board)
  std::string shape = "surface";                               // surface, bar or basin (ground truth)
  std::string model;                                           // furniture: the catalogue's id
  Vec3d from = Vec3d::Zero(), to = Vec3d::Zero(), outlet = Vec3d::Zero();
};

// A library object or furniture model placed in the room: on the floor, on a wall or on a surface.
struct RoomPlaced {
  std::string object;
  std::string affordance;  // what it affords as a whole (Fill, Hang, Sit, Ride), or empty
  std::string on;          // the furniture it stands on, "floor" or "wall"
  std::string model;       // furniture: the catalogue's id
  bool furniture = false;  // a furniture model (shaded as one piece in the scan)
  Mat4d pose = Mat4d::Identity();
  Vec3d min, max;  // world bounding box
};

struct Room {
  std::string kind;
  double width = 0, depth = 0, height = 0;
  std::vector<RoomBox> boxes;      // furniture (walls and floor excluded)
  std::vector<RoomBox> structure;  // floor and walls
  std::vector<RoomSurface> surfaces;
  std::vector<RoomPlaced> placed;
};

// Library meshes by object name (object frame: bounding box centred on x = y = 0, bottom at z = 0).
using Library = std::map<std::string, Mesh>;

/// `mesh` posed at `at` turned by `yaw` about +Z, with its world bounding box.
RoomPlaced placeObject(const std::string& object, const Mesh& mesh, const Vec3d& at, double yaw);

/// True if the footprints of `a` and `b` come closer than `gap` (metres).
bool footprintsOverlap(const RoomBox& a, const RoomBox& b, double gap);

}  // namespace aff
