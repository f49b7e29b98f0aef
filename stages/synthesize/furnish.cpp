#include "stages/synthesize/furnish.h"

#include <Eigen/Geometry>
#include <cmath>

namespace aff {

const std::vector<std::string>& unseenPieces(const std::string& roomKind) {
  // Every room has a seat and a Place surface; racks hang in living rooms, bedrooms and garages.
  static const std::map<std::string, std::vector<std::string>> pieces = {
      {"kitchen", {"counter", "sink", "table", "chair", "stool"}},
      {"office", {"desk", "chair", "shelf", "armchair"}},
      {"living_room", {"sofa", "table", "shelf", "armchair", "rack"}},
      {"bedroom", {"bed", "desk", "chair", "rack", "bench"}},
      {"garage", {"vehicle", "counter", "shelf", "stool", "rack", "bench"}}};
  static const std::vector<std::string> none;
  const auto it = pieces.find(roomKind);
  return it == pieces.end() ? none : it->second;
}

RoomSurface regionInRoom(const AffordedRegion& r, const FurnitureModel& model, const Mat4d& pose) {
  const Eigen::Affine3d a(pose);
  Aabb box;
  for (int corner = 0; corner < 8; ++corner)
    box.extend(a * Vec3d(corner & 1 ? r.max.x() : r.min.x(), corner & 2 ? r.max.y() : r.min.y(),
                         corner & 4 ? r.max.z() : r.min.z()));
  RoomSurface s;
  s.object = model.name;
  s.affordance = r.category;
  s.shape = r.shape;
  s.model = model.model;
  s.min = box.min;
  s.max = box.max;
  s.height = box.min.z();
  if (r.shape == "surface" && r.clearance > 0) s.clearance = r.clearance;
  if (r.shape == "bar") {
    s.from = a * r.from;
    s.to = a * r.to;
    s.height = 0.5 * (s.from.z() + s.to.z());
    // A bar's place is its axis's footprint and a little around it (a thing hangs across it).
    s.min = s.from.cwiseMin(s.to) - Vec3d(0.02, 0.02, 0);
    s.max = s.from.cwiseMax(s.to) + Vec3d(0.02, 0.02, 0);
  }
  if (r.shape == "basin") s.outlet = a * r.outlet;
  s.min.z() = s.max.z() = s.height;
  return s;
}

void furnishUnseen(Room& room, const FurnitureLibrary& library, std::size_t ordinal, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uniform = [&](double a, double b) { return a + (b - a) * unit(rng); };
  struct Taken {
    RoomBox box;
    bool wall;
  };
  std::vector<Taken> taken;
  const std::vector<std::string>& pieces = unseenPieces(room.kind);
  for (std::size_t slot = 0; slot < pieces.size(); ++slot) {
    const auto models = library.find(pieces[slot]);
    if (models == library.end() || models->second.empty()) continue;
    // The slot shifts the turn, so that two chairs of one room, or the chairs of a kitchen and of
    // an office with the same ordinal, are different models where there are enough.
    const FurnitureEntry& e = models->second[(ordinal + slot) % models->second.size()];
    const FurnitureModel& m = e.model;
    const bool onWall = m.mount == "wall";
    const bool backToWall = onWall || m.againstWall;
    const double z0 = onWall ? m.mountHeight : 0.0;
    for (int attempt = 0; attempt < 200; ++attempt) {
      // Quarter turns keep the footprint and the regions axis-aligned.
      const int quarter = int(unit(rng) * 4) % 4;
      const double yaw = quarter * M_PI / 2;
      const bool swap = quarter % 2 == 1;
      const double sx = swap ? m.size.y() : m.size.x(), sy = swap ? m.size.x() : m.size.y();
      if (sx > room.width - 0.4 || sy > room.depth - 0.4) continue;
      Vec3d lo(uniform(0.2, room.width - sx - 0.2), uniform(0.2, room.depth - sy - 0.2), z0);
      if (backToWall) {
        // The back (+y in the object frame) turned by the yaw points north (0), west (1), south
        // (2) or east (3): the piece stands against that wall, 1 cm off it.
        if (quarter == 0) lo.y() = room.depth - sy - 0.01;
        if (quarter == 1) lo.x() = 0.01;
        if (quarter == 2) lo.y() = 0.01;
        if (quarter == 3) lo.x() = room.width - sx - 0.01;
      }
      const RoomBox footprint{m.name, lo, Vec3d(lo.x() + sx, lo.y() + sy, z0 + m.size.z()), {}};
      const bool clash = std::any_of(taken.begin(), taken.end(), [&](const Taken& t) {
        // Pieces on the floor keep 30 cm apart (room to walk and to scan); a wall piece keeps
        // 10 cm from anything at its height.
        const double gap = onWall || t.wall ? 0.1 : 0.3;
        const bool heights = footprint.min.z() < t.box.max.z() + 0.05 && t.box.min.z() < footprint.max.z() + 0.05;
        return heights && footprintsOverlap(t.box, footprint, gap);
      });
      if (clash) continue;
      taken.push_back({footprint, onWall});
      const Vec3d centre(lo.x() + 0.5 * sx, lo.y() + 0.5 * sy, z0);
      RoomPlaced p = placeObject(m.name, e.mesh, centre, yaw);
      p.on = onWall ? "wall" : "floor";
      p.model = m.model;
      p.furniture = true;
      for (const auto& r : m.regions) room.surfaces.push_back(regionInRoom(r, m, p.pose));
      room.placed.push_back(std::move(p));
      break;
    }
  }
}

}  // namespace aff
