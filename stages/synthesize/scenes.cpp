#include "stages/synthesize/scenes.h"

#include <tbb/blocked_range.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <random>

#include "pipeline/core/error.h"
#include "pipeline/core/parallel.h"
#include "pipeline/engine/progress.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/furniture_json.h"
#include "pipeline/io/groundtruth_json.h"
#include "pipeline/io/ply.h"
#include "pipeline/io/scannet.h"
#include "stages/synthesize/furnish.h"
#include "stages/synthesize/rgbd_scan.h"
#include "stages/synthesize/room.h"

namespace aff {
namespace fs = std::filesystem;

namespace {

// The kinds a config may name; a garage (with the library's sport bike: Ride) only where it is named,
// so that the default rooms of a seed stay what they were.
const std::vector<std::string> kKinds = {"kitchen", "office", "living_room", "bedroom", "garage"};
const std::vector<std::string> kDefaultKinds = {"kitchen", "office", "living_room", "bedroom"};

using Box = RoomBox;
using Surface = RoomSurface;
using Placed = RoomPlaced;

Vec3d extentOf(const Mesh& m) { return boundsOf(m).size(); }

// An open shelf unit on the footprint lo..hi: a plinth, two sides, a back on the side
// nearer a wall, a top and boards about 40 cm apart between; each board's top and the top are
// Place surfaces. A solid box would afford only its top, above the scanner's eye, where no scan
// sees it.
void addShelf(std::vector<Box>& out, std::vector<Surface>& surfaces, const std::string& name, const Vec3d& lo,
              const Vec3d& hi, double roomWidth, double roomDepth, Rgba8 color) {
  const double panel = 0.02, plinth = 0.08, top = hi.z();
  const int along = (hi.x() - lo.x()) >= (hi.y() - lo.y()) ? 0 : 1, across = 1 - along;
  const double roomAcross = across == 0 ? roomWidth : roomDepth;
  const bool backHigh = roomAcross - hi[across] < lo[across];  // the back against the nearer wall
  auto box = [&](Vec3d a, Vec3d b) { out.push_back({name, a, b, color}); };
  Vec3d innerLo = lo, innerHi = hi;  // the space between the sides, in front of the back
  innerLo[along] += panel;
  innerHi[along] -= panel;
  if (backHigh)
    innerHi[across] -= panel;
  else
    innerLo[across] += panel;
  for (int side = 0; side < 2; ++side) {
    Vec3d a = lo, b = hi;
    if (side == 0)
      b[along] = innerLo[along];
    else
      a[along] = innerHi[along];
    box(a, b);
  }
  Vec3d backLo = lo, backHi = hi;
  if (backHigh)
    backLo[across] = innerHi[across];
  else
    backHi[across] = innerLo[across];
  backLo[along] = innerLo[along];
  backHi[along] = innerHi[along];
  box(backLo, backHi);
  const int compartments = std::max(1, int(std::lround((top - plinth) / 0.4)));
  const double spacing = (top - plinth) / compartments;
  // Board k's thickness: the plinth under the lowest, a panel under the others, and a top twice as
  // thick (as a shelf unit's, and so a scan from below its height still finds its front edge).
  auto thickness = [&](int k) { return k == 0 ? plinth : k == compartments ? 2 * panel : panel; };
  for (int k = 0; k <= compartments; ++k) {
    const double z = plinth + k * spacing;
    box(Vec3d(innerLo.x(), innerLo.y(), z - thickness(k)), Vec3d(innerHi.x(), innerHi.y(), z));
    Surface s{name, "Place", z, Vec3d(innerLo.x(), innerLo.y(), z), Vec3d(innerHi.x(), innerHi.y(), z)};
    if (k < compartments) s.clearance = spacing - thickness(k + 1);
    if (k == compartments) s.min = lo, s.max = hi, s.min.z() = s.max.z() = z;  // the sides' and back's tops too
    surfaces.push_back(s);
  }
}

// Four legs and a top; `top` is the height of the top surface.
void addTable(std::vector<Box>& out, const std::string& name, const Vec3d& lo, const Vec3d& size, double top,
              double thickness, Rgba8 color) {
  out.push_back(
      {name, Vec3d(lo.x(), lo.y(), top - thickness), Vec3d(lo.x() + size.x(), lo.y() + size.y(), top), color});
  const double leg = 0.05;
  for (int i = 0; i < 4; ++i) {
    const double x = (i & 1) ? lo.x() + size.x() - leg - 0.02 : lo.x() + 0.02;
    const double y = (i & 2) ? lo.y() + size.y() - leg - 0.02 : lo.y() + 0.02;
    out.push_back({name + "-leg", Vec3d(x, y, 0), Vec3d(x + leg, y + leg, top - thickness), color});
  }
}

// What a room is made of beyond its walls, and how its kind is chosen.
struct RoomRecipe {
  std::vector<std::string> kinds;
  double minSize = 3, maxSize = 8;
  std::vector<std::string> props;
  int propsPerSurface = 2;
  std::optional<std::size_t> cycleIndex;     // kind_order cycle: the scene's number (its kind: kinds[i % n])
  const FurnitureLibrary* unseen = nullptr;  // furniture: unseen
};

// The room's kind, size, floor and walls.
Room makeWalls(std::mt19937_64& rng, const RoomRecipe& recipe) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uniform = [&](double a, double b) { return a + (b - a) * unit(rng); };
  const auto& kinds = recipe.kinds;
  Room room;
  room.kind = kinds[std::size_t(unit(rng) * double(kinds.size())) % kinds.size()];
  if (recipe.cycleIndex) room.kind = kinds[*recipe.cycleIndex % kinds.size()];
  const double minSize = recipe.minSize, maxSize = recipe.maxSize;
  room.width = uniform(minSize, maxSize);
  room.depth = uniform(minSize, maxSize);
  room.height = uniform(2.5, 3.0);
  const Rgba8 floorColor{150, 120, 90, 255}, wallColor{220, 215, 205, 255};
  const double t = 0.1;
  room.structure.push_back({"floor", Vec3d(-t, -t, -0.05), Vec3d(room.width + t, room.depth + t, 0), floorColor});
  room.structure.push_back({"wall", Vec3d(-t, -t, 0), Vec3d(room.width + t, 0, room.height), wallColor});
  room.structure.push_back(
      {"wall", Vec3d(-t, room.depth, 0), Vec3d(room.width + t, room.depth + t, room.height), wallColor});
  room.structure.push_back({"wall", Vec3d(-t, 0, 0), Vec3d(0, room.depth, room.height), wallColor});
  room.structure.push_back(
      {"wall", Vec3d(room.width, 0, 0), Vec3d(room.width + t, room.depth, room.height), wallColor});
  return room;
}

// The project's own furniture: boxes, tables and open shelves, and the library's sink, rack,
// sport bike and stool.
void furnishWithBoxes(Room& room, std::mt19937_64& rng, const Library& library) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uniform = [&](double a, double b) { return a + (b - a) * unit(rng); };
  // Furniture as (name, footprint, top height, affordance of its top); placed by rejection sampling.
  struct Piece {
    std::string name;
    double sx, sy, top;
    std::string affordance;
    bool table;
    Rgba8 color;
    bool library = false;  // a library object standing on the floor (name = the object)
  };
  std::vector<Piece> pieces;
  if (room.kind == "kitchen")
    pieces = {{"counter", 1.8, 0.6, 0.9, "Place", false, {200, 200, 195, 255}},
              {"table", 1.2, 0.8, 0.75, "Place", true, {140, 90, 50, 255}},
              {"stool", 0.35, 0.35, 0.65, "Sit", false, {60, 60, 70, 255}}};
  else if (room.kind == "office")
    pieces = {{"desk", 1.4, 0.7, 0.74, "Place", true, {170, 130, 90, 255}},
              {"chair", 0.5, 0.5, 0.46, "Sit", false, {40, 40, 50, 255}},
              {"shelf", 0.9, 0.35, 1.8, "Place", false, {120, 80, 50, 255}}};
  else if (room.kind == "living_room")
    pieces = {{"sofa", 2.0, 0.9, 0.45, "Sit", false, {90, 110, 150, 255}},
              {"coffee-table", 1.0, 0.6, 0.45, "Place", true, {110, 70, 40, 255}},
              {"shelf", 1.2, 0.35, 1.6, "Place", false, {130, 90, 60, 255}}};
  else if (room.kind == "garage")
    pieces = {{"workbench", 1.5, 0.6, 0.9, "Place", true, {150, 150, 140, 255}},
              {"shelf", 1.0, 0.4, 1.8, "Place", false, {110, 110, 115, 255}},
              {"stool", 0.35, 0.35, 0.65, "Sit", false, {60, 60, 70, 255}}};
  else
    pieces = {{"bed", 1.6, 2.0, 0.5, "Sit", false, {200, 180, 170, 255}},
              {"nightstand", 0.45, 0.4, 0.55, "Place", false, {120, 80, 50, 255}},
              {"desk", 1.2, 0.6, 0.74, "Place", true, {170, 130, 90, 255}}};
  // With a library: a sink with its tap in kitchens, a coat rack in living rooms and bedrooms, a
  // sport bike in garages (placed first: it needs the most floor), and the stools are the library's.
  auto libraryPiece = [&](const std::string& object, const std::string& affordance) {
    const Vec3d e = extentOf(library.at(object));
    return Piece{object, e.x(), e.y(), e.z(), affordance, false, {}, true};
  };
  if (library.count("sink-with-tap") && room.kind == "kitchen") pieces.push_back(libraryPiece("sink-with-tap", "Fill"));
  if (library.count("hanging-rack") && (room.kind == "living_room" || room.kind == "bedroom"))
    pieces.push_back(libraryPiece("hanging-rack", "Hang"));
  if (library.count("sport-bike") && room.kind == "garage")
    pieces.insert(pieces.begin(), libraryPiece("sport-bike", "Ride"));
  if (library.count("stool"))
    for (auto& piece : pieces)
      if (piece.name == "stool") piece = libraryPiece("stool", "Sit");
  std::vector<Box> footprints;
  for (const auto& piece : pieces) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const bool rotate = unit(rng) < 0.5;
      const double sx = rotate ? piece.sy : piece.sx, sy = rotate ? piece.sx : piece.sy;
      if (sx > room.width - 0.4 || sy > room.depth - 0.4) continue;
      const Vec3d lo(uniform(0.2, room.width - sx - 0.2), uniform(0.2, room.depth - sy - 0.2), 0);
      const Box footprint{piece.name, lo, Vec3d(lo.x() + sx, lo.y() + sy, piece.top), piece.color};
      if (std::any_of(footprints.begin(), footprints.end(),
                      [&](const Box& b) { return footprintsOverlap(b, footprint, 0.3); }))
        continue;
      footprints.push_back(footprint);
      if (piece.library) {
        // The footprint was drawn for the unrotated or the quarter-turned object.
        const Vec3d centre(lo.x() + 0.5 * sx, lo.y() + 0.5 * sy, 0);
        Placed p = placeObject(piece.name, library.at(piece.name), centre, rotate ? M_PI / 2 : 0.0);
        p.affordance = piece.affordance;
        p.on = "floor";
        room.placed.push_back(std::move(p));
        break;
      }
      if (piece.name == "shelf") {
        addShelf(room.boxes, room.surfaces, piece.name, lo, footprint.max, room.width, room.depth, piece.color);
        break;
      }
      if (piece.table)
        addTable(room.boxes, piece.name, lo, Vec3d(sx, sy, 0), piece.top, 0.04, piece.color);
      else
        room.boxes.push_back(footprint);
      room.surfaces.push_back({piece.name, piece.affordance, piece.top, Vec3d(lo.x(), lo.y(), piece.top),
                               Vec3d(lo.x() + sx, lo.y() + sy, piece.top)});
      break;
    }
  }
}

// Small library objects on every Place surface, upright, turned at random, apart from each other.
void placeProps(Room& room, std::mt19937_64& rng, const Library& library, const std::vector<std::string>& props,
                int propsPerSurface) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uniform = [&](double a, double b) { return a + (b - a) * unit(rng); };
  std::vector<std::string> available;
  for (const auto& name : props)
    if (library.count(name)) available.push_back(name);
  for (const auto& surface : room.surfaces) {
    if (surface.affordance != "Place" || available.empty()) continue;
    std::vector<std::pair<Vec3d, double>> taken;  // centre, radius
    for (int n = 0; n < propsPerSurface; ++n)
      for (int attempt = 0; attempt < 20; ++attempt) {
        const std::string& name = available[std::size_t(unit(rng) * double(available.size())) % available.size()];
        const Vec3d e = extentOf(library.at(name));
        if (e.z() > surface.clearance - 0.05) continue;  // it would not fit under the next board
        const double radius = 0.5 * std::hypot(e.x(), e.y()) + 0.02;
        const double sx = surface.max.x() - surface.min.x(), sy = surface.max.y() - surface.min.y();
        if (2 * radius > sx || 2 * radius > sy) continue;
        const Vec3d at(uniform(surface.min.x() + radius, surface.max.x() - radius),
                       uniform(surface.min.y() + radius, surface.max.y() - radius), surface.height);
        if (std::any_of(taken.begin(), taken.end(), [&](const std::pair<Vec3d, double>& t) {
              return (t.first - at).head<2>().norm() < t.second + radius;
            }))
          continue;
        taken.emplace_back(at, radius);
        Placed p = placeObject(name, library.at(name), at, 2 * M_PI * unit(rng));
        p.on = surface.object;
        room.placed.push_back(std::move(p));
        break;
      }
  }
}

Room makeRoom(std::mt19937_64& rng, const RoomRecipe& recipe, const Library& library, std::size_t ordinal) {
  Room room = makeWalls(rng, recipe);
  if (recipe.unseen)
    furnishUnseen(room, *recipe.unseen, ordinal, rng);
  else
    furnishWithBoxes(room, rng, library);
  placeProps(room, rng, library, recipe.props, recipe.propsPerSurface);
  return room;
}

// A library mesh posed into the room's CAD mesh, in its own colours or a shade of its own.
void addPlaced(Mesh& mesh, const Mesh& object, const Placed& p) {
  const auto base = std::uint32_t(mesh.positions.size());
  const Eigen::Affine3d a(p.pose);
  const std::uint64_t h = deriveSeed(0, p.object);
  const Rgba8 shade{std::uint8_t(60 + h % 160), std::uint8_t(60 + (h >> 8) % 160), std::uint8_t(60 + (h >> 16) % 160),
                    255};
  for (std::size_t i = 0; i < object.positions.size(); ++i) {
    mesh.positions.push_back((a * object.positions[i].cast<double>()).cast<float>());
    // Furniture models come in one colour each; a shade of their own tells them apart in the scan.
    mesh.colors.push_back(object.colors.empty() || p.furniture ? shade : object.colors[i]);
  }
  for (const auto& f : object.faces) mesh.faces.push_back({base + f[0], base + f[1], base + f[2]});
}

// Adds the six faces of a box, each a grid of quads no larger than `step`, with outward normals.
void tessellateBox(Mesh& mesh, const Box& box, double step, std::mt19937_64& rng, double noise) {
  std::normal_distribution<double> jitter(0.0, 1.0);
  std::uniform_int_distribution<int> shade(-12, 12);
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int nu = std::max(1, int(std::ceil((box.max[u] - box.min[u]) / step)));
      const int nv = std::max(1, int(std::ceil((box.max[v] - box.min[v]) / step)));
      const auto base = std::uint32_t(mesh.positions.size());
      Vec3d normal = Vec3d::Zero();
      normal[axis] = side ? 1.0 : -1.0;
      for (int j = 0; j <= nv; ++j)
        for (int i = 0; i <= nu; ++i) {
          Vec3d p;
          p[axis] = side ? box.max[axis] : box.min[axis];
          p[u] = box.min[u] + (box.max[u] - box.min[u]) * double(i) / nu;
          p[v] = box.min[v] + (box.max[v] - box.min[v]) * double(j) / nv;
          if (noise > 0) p += normal * (noise * jitter(rng));
          mesh.positions.push_back(p.cast<float>());
          const int s = shade(rng);
          auto channel = [&](std::uint8_t c) { return std::uint8_t(std::clamp(int(c) + s, 0, 255)); };
          mesh.colors.push_back({channel(box.color.r), channel(box.color.g), channel(box.color.b), 255});
        }
      // Counter-clockwise seen from outside.
      const bool flip = (side == 0);
      for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
          const std::uint32_t a = base + std::uint32_t(j * (nu + 1) + i), b = a + 1;
          const std::uint32_t c = a + std::uint32_t(nu + 1), d = c + 1;
          if (flip) {
            mesh.faces.push_back({a, c, b});
            mesh.faces.push_back({b, c, d});
          } else {
            mesh.faces.push_back({a, b, c});
            mesh.faces.push_back({b, d, c});
          }
        }
    }
  }
}

// What the scene holds and affords, in the aligned frame, for the evaluation.
SceneGroundTruth groundTruthOf(const std::string& scene, const Room& room, bool unseen, double surfaceNoise) {
  SceneGroundTruth t;
  t.furniture = unseen ? "unseen" : "boxes";
  t.surfaceNoise = surfaceNoise;
  t.scene = scene;
  t.sceneType = room.kind;
  t.width = room.width;
  t.depth = room.depth;
  t.height = room.height;
  for (const auto& b : room.boxes) t.objects.push_back({b.name, b.min, b.max});
  for (const auto& p : room.placed)
    t.libraryObjects.push_back({p.object, p.on, p.affordance, p.model, p.pose, p.min, p.max});
  for (const auto& s : room.surfaces)
    t.surfaces.push_back(
        {s.object, s.affordance, s.height, s.min.head<2>(), s.max.head<2>(), s.shape, s.model, s.from, s.to, s.outlet});
  return t;
}

}  // namespace

RoomPlaced placeObject(const std::string& object, const Mesh& mesh, const Vec3d& at, double yaw) {
  RoomPlaced p;
  p.object = object;
  const Eigen::Affine3d a = Eigen::Translation3d(at) * Eigen::AngleAxisd(yaw, Vec3d::UnitZ());
  p.pose = a.matrix();
  Aabb box;
  for (const auto& v : mesh.positions) box.extend(a * v.cast<double>());
  p.min = box.min;
  p.max = box.max;
  return p;
}

bool footprintsOverlap(const RoomBox& a, const RoomBox& b, double gap) {
  for (int k = 0; k < 2; ++k)
    if (a.max[k] + gap <= b.min[k] || b.max[k] + gap <= a.min[k]) return false;
  return true;
}

StageInfo SyntheticScenes::registration() {
  return {"synthesize.scenes",
          "Writes ScanNet-format scene folders (scene9000_00 up) of furnished rooms scanned like an RGB-D camera, "
          "with ground truth",
          true, 2, [] { return std::make_unique<SyntheticScenes>(); }};
}

void SyntheticScenes::declareOptions(OptionTable& o) {
  o.add("count", &count_, 2, "Number of scenes to write.").atLeast(1).atMost(1000).selectsItems();
  o.add("first_id", &firstId_, 9000,
        "Scene number of the first scene (scene9000_00); 9000 and up never clash with ScanNet.")
      .atLeast(9000)
      .atMost(9999)
      .selectsItems();
  o.add("room_kinds", &kinds_, kDefaultKinds,
        "Room kinds to draw from (garage, with a sport bike for Ride, only when named).")
      .oneOf(kKinds)
      .nonEmpty();
  o.add("room_size", &roomSize_, {3.0, 8.0}, "Smallest and largest room side in metres, [min, max].")
      .atLeast(2.0)
      .atMost(20.0);
  o.add("resolution", &resolution_, 0.05, "Largest edge of the surface tessellation in metres (vertex density).")
      .atLeast(0.005)
      .atMost(0.5);
  o.add("noise", &noise_, 0.002,
        "scan: false only: standard deviation in metres of the vertex jitter along the surface normal; 0 for "
        "exact surfaces.")
      .atLeast(0)
      .atMost(0.05);
  o.add(
      "props", &props_,
      {"mug", "bowl", "cup", "book", "laptop", "plant", "lamp", "pitcher", "tea-pot", "wine-bottle", "apple", "banana"},
      "With an assets.objects input: library objects to stand on tables, desks, counters and shelves (names "
      "the input lacks are skipped).");
  o.add("props_per_surface", &propsPerSurface_, 2, "How many props to try to place on each such surface.")
      .atLeast(0)
      .atMost(20);
  o.add("scan", &scan_, true,
        "Scan the room like an RGB-D camera (Embree ray casting, missing returns, depth noise, TSDF fusion in "
        "OpenVDB, meshing); false: write the CAD tessellation itself.");
  o.add("frames", &frames_, 96, "Depth frames along the camera loop.").atLeast(1).atMost(10000);
  o.add("frame_width", &scanWidth_, 160, "Rays per frame across (the height is 3/4 of it); 640 is the sensor's.")
      .atLeast(8)
      .atMost(1280);
  o.add("tsdf_voxel", &tsdfVoxel_, 0.02,
        "TSDF voxel in metres: the reconstruction's vertex spacing (truncation: 4 voxels); 0.02 gives about the vertex "
        "count of ScanNet's _vh_clean_2 meshes.")
      .atLeast(0.002)
      .atMost(0.1);
  o.add("furniture", &furniture_, "boxes",
        "boxes: the project's own furniture (boxes, tables, open shelves) with the training objects (the sink, "
        "the clothes rack, the stool, the sport bike); unseen: every seat, bed, sofa, rack, sink, table, desk, counter, "
        "shelf and vehicle a real catalogue model that no pair was trained on, from an assets.objects input of "
        "configs/furniture (the measure of generalisation).")
      .oneOf({"boxes", "unseen"});
  o.add("kind_order", &kindOrder_, "random",
        "random: each room's kind drawn from room_kinds; cycle: scene i is room_kinds[i % n] (a benchmark with every "
        "kind equally often).")
      .oneOf({"random", "cycle"});
  o.add("surface_noise", &surfaceNoise_, 0.0,
        "Standard deviation, metres, of noise added to the finished mesh along its vertex normals (beyond the scan's "
        "own), so that fidelity can be measured against a scan's noise (0, 0.002, 0.004); in the ground truth.")
      .atLeast(0)
      .atMost(0.02);
  o.add("depth_noise", &depthNoise_, true,
        "Depth noise sigma(z) = 0.0012 + 0.0019 (z - 0.4)^2 m (a published Kinect model); false: noise-free.");
}

void SyntheticScenes::checkOptions(StageCheck& check) {
  for (const auto& t : check.inputTypes())
    if (t != "assets.objects")
      check.inputError("a " + t +
                       " stage is not an input of synthesize.scenes (allowed: none, or an assets.objects "
                       "stage to furnish the rooms with library objects)");
  if (roomSize_.size() != 2 || roomSize_[0] > roomSize_[1])
    check.error("room_size", "expected [min, max] with min <= max, got " + std::to_string(roomSize_.size()) +
                                 " values" + (roomSize_.size() == 2 ? " with min > max" : "") +
                                 " (allowed: two numbers, each >= 2 and <= 20)");
  if (firstId_ + count_ - 1 > 9999)
    check.error("count", std::to_string(count_) + " scenes from first_id " + std::to_string(firstId_) +
                             " go past scene9999 (allowed: first_id + count - 1 <= 9999)");
}

void SyntheticScenes::process(StageContext& ctx) {
  // The library objects the rooms may use, and their hashes for the scenes' keys.
  Library library;
  Hasher libraryKey = ctx.keyFor("library");
  std::vector<std::string> wanted = props_;
  for (const char* fixed : {"sink-with-tap", "hanging-rack", "stool", "sport-bike"}) wanted.push_back(fixed);
  for (const auto& in : ctx.inputs())
    for (const auto& name : wanted) {
      const ItemRecord* item = in.item(name);
      if (!item || !item->ok() || !item->file("mesh") || library.count(name)) continue;
      library[name] = readPly(ctx.resolve(*item->file("mesh")));
      libraryKey.text(name).text(item->file("mesh")->hash);
    }
  if (!ctx.inputs().empty() && library.empty())
    warn("input '" + ctx.inputs().front().tag + "' has none of the library objects the rooms use; boxes only");
  // Furniture models (items with a furniture file), by kind, each kind's in name order.
  FurnitureLibrary furniture;
  if (furniture_ == "unseen") {
    for (const auto& in : ctx.inputs())
      for (const auto& item : in.items) {
        const FileRecord* f = item.file("furniture");
        if (!item.ok() || !f || !item.file("mesh") || library.count(item.name)) continue;
        FurnitureEntry e{readFurniture(ctx.resolve(*f)), readPly(ctx.resolve(*item.file("mesh")))};
        library[item.name] = e.mesh;
        libraryKey.text(item.name).text(item.file("mesh")->hash).text(f->hash);
        furniture[e.model.kind].push_back(std::move(e));
      }
    for (auto& [kind, models] : furniture)
      std::sort(models.begin(), models.end(),
                [](const FurnitureEntry& a, const FurnitureEntry& b) { return a.model.name < b.model.name; });
    if (furniture.empty())
      throw Error(
          "furniture: unseen needs an assets.objects input of the furniture library (library: configs/furniture); "
          "the inputs hold no furniture model");
    std::string kinds;
    for (const auto& [kind, models] : furniture)
      kinds += (kinds.empty() ? "" : ", ") + kind + " " + std::to_string(models.size());
    info("unseen furniture: " + kinds);
    for (const auto& kind : furnitureKinds())
      if (!furniture.count(kind)) warn("unseen furniture: no " + kind + " model; rooms go without one");
  }
  const std::string libraryHash = libraryKey.hex();
  std::vector<std::size_t> all(static_cast<std::size_t>(count_));
  std::iota(all.begin(), all.end(), std::size_t(0));
  const std::vector<std::size_t> mine = ctx.shardOf(std::move(all));
  Progress progress("[" + tag() + "] scenes", mine.size());
  // Grain 1: a scene takes seconds.
  parallelFor(tbb::blocked_range<std::size_t>(0, mine.size(), 1), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t r = range.begin(); r != range.end(); ++r) {
      char id[32];
      std::snprintf(id, sizeof id, "scene%04d_00", int(firstId_ + std::int64_t(mine[r])));
      const std::string scene = id;
      ctx.guard(scene, [&] {
        const std::string key = ctx.keyFor(scene).text(libraryHash).hex();
        if (!ctx.reuse(scene, key)) writeScene(ctx, library, furniture, scene, mine[r], key);
      });
      progress.advance();
    }
  });
}

void SyntheticScenes::writeScene(StageContext& ctx, const std::map<std::string, Mesh>& library,
                                 const FurnitureLibrary& furniture, const std::string& scene, std::size_t index,
                                 const std::string& key) const {
  // Each scene has its own generator, seeded from the run seed and the scene id only, so the
  // bytes do not depend on the thread count or on which scenes run together.
  std::mt19937_64 rng(deriveSeed(ctx.seed(), scene));
  RoomRecipe recipe;
  recipe.kinds = kinds_;
  recipe.minSize = roomSize_[0];
  recipe.maxSize = roomSize_[1];
  recipe.props = props_;
  recipe.propsPerSurface = int(propsPerSurface_);
  if (kindOrder_ == "cycle") recipe.cycleIndex = index;
  const bool unseen = furniture_ == "unseen";
  if (unseen) recipe.unseen = &furniture;
  // The room's number among the rooms of its kind, so that cycled rooms go through every model.
  const std::size_t ordinal = kindOrder_ == "cycle" ? index / kinds_.size() : std::size_t(deriveSeed(0, scene) % 1000);
  const Room room = makeRoom(rng, recipe, library, ordinal);
  Mesh mesh;
  const double jitter = scan_ ? 0.0 : noise_;
  for (const auto& b : room.structure) tessellateBox(mesh, b, resolution_, rng, jitter);
  for (const auto& b : room.boxes) tessellateBox(mesh, b, resolution_, rng, jitter);
  for (const auto& p : room.placed) addPlaced(mesh, library.at(p.object), p);
  if (scan_) {
    ScanOptions scan;
    scan.frames = int(frames_);
    scan.width = int(scanWidth_);
    scan.height = int(scanWidth_ * 3 / 4);
    scan.voxel = tsdfVoxel_;
    scan.truncation = 4 * tsdfVoxel_;
    scan.noise = depthNoise_;
    mesh = scanRoom(mesh, Vec3d(room.width, room.depth, room.height), scan, deriveSeed(ctx.seed(), scene + "/scan"));
  }
  if (surfaceNoise_ > 0) addSurfaceNoise(mesh, surfaceNoise_, deriveSeed(ctx.seed(), scene + "/surface-noise"));
  // ScanNet's meshes come unaligned; axisAlignment maps them back to the room axes.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double yaw = 2 * M_PI * unit(rng);
  Eigen::Affine3d raw =
      Eigen::Translation3d(4 * unit(rng) - 2, 4 * unit(rng) - 2, 0) * Eigen::AngleAxisd(yaw, Vec3d::UnitZ());
  transform(mesh, raw.matrix());
  SceneMeta meta;
  meta.axisAlignment = raw.inverse().matrix();
  meta.values["sceneType"] = room.kind;
  meta.values["numColorFrames"] = "0";
  meta.values["numDepthFrames"] = scan_ ? std::to_string(frames_) : "0";

  const fs::path folder = ctx.dir() / scene;
  const fs::path meshPath = scanNetMeshPath(folder, scene, ScanNetMesh::Clean2);
  const fs::path metaPath = folder / (scene + ".txt");
  const fs::path truthPath = folder / groundTruthFileName(scene);
  writePly(meshPath, mesh);
  writeFileAtomic(metaPath, formatSceneMeta(meta));
  writeGroundTruth(truthPath, groundTruthOf(scene, room, unseen, surfaceNoise_));
  ctx.done(scene, key, {{"mesh", meshPath}, {"meta", metaPath}, {"groundtruth", truthPath}});
}

}  // namespace aff
