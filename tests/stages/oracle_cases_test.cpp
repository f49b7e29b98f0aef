// The oracle against a person's verdicts: 60 hand-made predictions in small scanned rooms (only the
// faces a scanner sees: the floor and walls from inside, furniture as closed boxes, bars), each with
// the verdict a person gives and the oracle's reason, in every category and for every failure
// reason, including the false "valid"s an earlier oracle gave on unseen furniture: a handbag hung
// from a wall's foot with its body under the floor, a cap through a wall's top, a mug inside a sofa.
// The query objects are the library's procedural models.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "stages/assets/csg.h"
#include "stages/assets/object_library.h"
#include "stages/evaluate/oracle.h"
#include "tests/csg_util.h"

namespace aff {
namespace {

// A scan: the faces a scanner sees, tessellated at 1 cm; its vertices are the scene's points. The
// floor is seen only where nothing stands on it.
struct Scan {
  Mesh mesh;
  std::vector<Aabb> footprints;  // of what stands on the floor
  // The rectangle spanned by `u` and `v` from `origin`, its normal u x v, a vertex every step.
  void plane(const Vec3d& origin, const Vec3d& u, const Vec3d& v, double step = 0.01) {
    const int nu = std::max(1, int(std::lround(u.norm() / step))), nv = std::max(1, int(std::lround(v.norm() / step)));
    const auto base = std::uint32_t(mesh.positions.size());
    for (int j = 0; j <= nv; ++j)
      for (int i = 0; i <= nu; ++i)
        mesh.positions.push_back((origin + u * (double(i) / nu) + v * (double(j) / nv)).cast<float>());
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        const auto a = base + std::uint32_t(j * (nu + 1) + i), b = a + 1, c = a + std::uint32_t(nu + 1), d = c + 1;
        mesh.faces.push_back({a, b, d});
        mesh.faces.push_back({a, d, c});
      }
  }
  // The floor over [x0, x1] x [y0, y1], 1 cm squares, less the footprints added so far.
  void floor(double x0, double x1, double y0, double y1) {
    for (double x = x0; x < x1 - 1e-9; x += 0.01)
      for (double y = y0; y < y1 - 1e-9; y += 0.01) {
        const Vec3d c(x + 0.005, y + 0.005, 0);
        if (std::any_of(footprints.begin(), footprints.end(), [&](const Aabb& f) {
              return c.x() > f.min.x() && c.x() < f.max.x() && c.y() > f.min.y() && c.y() < f.max.y();
            }))
          continue;
        plane(Vec3d(x, y, 0), Vec3d(0.01, 0, 0), Vec3d(0, 0.01, 0));
      }
  }
  // A wall's face at x = `x` seen from the room at x < `x` (its normal -x), from the floor to `top`.
  void wallFacingMinusX(double x, double y0, double y1, double top) {
    plane(Vec3d(x, y0, 0), Vec3d(0, 0, top), Vec3d(0, y1 - y0, 0));
  }
  // A closed box with outward faces; its bottom is left out where it stands on the floor.
  void box(const Vec3d& lo, const Vec3d& hi) {
    const Vec3d s = hi - lo;
    plane(Vec3d(lo.x(), lo.y(), hi.z()), Vec3d(s.x(), 0, 0), Vec3d(0, s.y(), 0));                  // top
    if (lo.z() > 0) plane(Vec3d(lo.x(), lo.y(), lo.z()), Vec3d(0, s.y(), 0), Vec3d(s.x(), 0, 0));  // bottom
    if (lo.z() <= 0) footprints.push_back(Aabb{lo, hi});
    plane(Vec3d(lo.x(), lo.y(), lo.z()), Vec3d(s.x(), 0, 0), Vec3d(0, 0, s.z()));  // -y
    plane(Vec3d(lo.x(), hi.y(), lo.z()), Vec3d(0, 0, s.z()), Vec3d(s.x(), 0, 0));  // +y
    plane(Vec3d(lo.x(), lo.y(), lo.z()), Vec3d(0, 0, s.z()), Vec3d(0, s.y(), 0));  // -x
    plane(Vec3d(hi.x(), lo.y(), lo.z()), Vec3d(0, s.y(), 0), Vec3d(0, 0, s.z()));  // +x
  }
  // A table: a 4 cm top at `top` over [x0, x1] x [y0, y1] on four 5 cm legs.
  void table(double x0, double x1, double y0, double y1, double top) {
    box(Vec3d(x0, y0, top - 0.04), Vec3d(x1, y1, top));
    for (double x : {x0, x1 - 0.05})
      for (double y : {y0, y1 - 0.05}) box(Vec3d(x, y, 0), Vec3d(x + 0.05, y + 0.05, top - 0.04));
  }
};

// An oracle over a scan, with the floor at z = 0 and the scan's oriented faces.
struct Judge {
  explicit Judge(const Scan& scan)
      : points(scan.mesh.positions), surface(orientedSurfaceOf(scan.mesh)), oracle(points, options, 0.0, &surface) {}
  OracleOptions options;
  std::vector<Vec3f> points;
  OrientedSurface surface;
  SceneOracle oracle;
};

const OracleObject& library(const std::string& name) {
  static std::map<std::string, std::unique_ptr<OracleObject>> built;
  auto& o = built[name];
  if (!o)
    o = std::make_unique<OracleObject>(
        buildProcedural(loadObjectSpec(std::string(AFF_SOURCE_DIR) + "/configs/objects/" + name + ".yaml")),
        OracleOptions{});
  return *o;
}

Mat4d at(double x, double y, double z, double yawDegrees = 0) {
  return (Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(yawDegrees * M_PI / 180, Vec3d::UnitZ())).matrix();
}

// One hand-made case: what a person says of it, and why the oracle agrees.
struct Case {
  const char* what;
  bool personSaysValid;
  const char* reason;  // the oracle's reason ("valid" where the person says valid)
};

void expectVerdict(const Judge& judge, const OracleObject& object, const Mat4d& pose, const std::string& category,
                   const Case& c, const NearField* near = nullptr) {
  const Verdict v = judge.oracle.judge(object, pose, category, near);
  EXPECT_EQ(v.valid(), c.personSaysValid) << c.what << ": " << v.reason;
  EXPECT_STREQ(v.reason, c.reason) << c.what << " (inside " << v.inside << ", behind " << v.behind << ", lowest "
                                   << v.lowest << ", support " << v.support << ", above " << v.above << ", bar "
                                   << v.bar << ", under " << v.under << ")";
}

// A living room: floor 4 x 4 m, a wall at x = 4 up to 2.5 m, a table (top 0.75 m over
// [0.5, 1.5] x [0.5, 1.3]), a sofa body [2, 3.8] x [3, 3.9] up to 0.45 m with a back to 0.85 m,
// a shelf unit with boards at 0.4 and 0.7 m, a cabinet closed all round, a chair, a coffee table
// (top 0.4 m), a low bench (top 0.325 m), an armchair's arm (the rest of the armchair out of the
// picture) and a 40 cm hole in the scan of the floor.
Scan livingRoom() {
  Scan s;
  s.wallFacingMinusX(4, 0, 4, 2.5);
  s.table(0.5, 1.5, 0.5, 1.3, 0.75);
  s.box(Vec3d(2, 3, 0), Vec3d(3.8, 3.7, 0.45));         // the sofa's seat
  s.box(Vec3d(2, 3.7, 0), Vec3d(3.8, 3.9, 0.85));       // its back
  s.box(Vec3d(0.3, 3.0, 0.38), Vec3d(1.2, 3.35, 0.4));  // a shelf board at 0.4
  s.box(Vec3d(0.3, 3.0, 0.68), Vec3d(1.2, 3.35, 0.7));  // and one at 0.7
  s.box(Vec3d(2.5, 0.3, 0), Vec3d(3.1, 0.9, 0.8));      // a closed cabinet
  s.box(Vec3d(2.0, 1.8, 0.42), Vec3d(2.4, 2.2, 0.45));  // a chair's seat ...
  for (double x : {2.0, 2.35})
    for (double y : {1.8, 2.15}) s.box(Vec3d(x, y, 0), Vec3d(x + 0.05, y + 0.05, 0.42));
  s.box(Vec3d(2.0, 2.17, 0.5), Vec3d(2.4, 2.2, 0.9));                    // ... and its back
  s.table(0.3, 1.2, 1.8, 2.4, 0.40);                                     // a coffee table, its underside at 0.36
  s.table(0.3, 1.2, 2.5, 2.9, 0.325);                                    // a low bench, its underside at 0.285
  s.footprints.push_back(Aabb{Vec3d(3.0, 1.0, 0), Vec3d(3.4, 1.4, 0)});  // a hole in the floor's scan
  s.box(Vec3d(3.46, 1.9, 0.47), Vec3d(3.8, 2.1, 0.52));                  // an armchair's arm, 47 cm up
  s.floor(0, 4, 0, 4);
  return s;
}

TEST(OracleCases, PlaceAMug) {
  const Judge judge(livingRoom());
  const OracleObject& mug = library("mug");
  const double onTable = 0.751, onFloor = 0.001;
  expectVerdict(judge, mug, at(1.0, 0.9, onTable), "Place", {"on the table top", true, "valid"});
  expectVerdict(judge, mug, at(1.8, 2.8, onFloor), "Place", {"on the floor in the open", true, "valid"});
  expectVerdict(judge, mug, at(1.0, 0.9, onFloor), "Place", {"on the floor under the table", true, "valid"});
  expectVerdict(judge, mug, at(3.2, 1.2, onFloor), "Place", {"on the floor where its scan has a hole", true, "valid"});
  expectVerdict(judge, mug, at(2.9, 3.3, 0.451), "Place", {"on the sofa's seat", true, "valid"});
  expectVerdict(judge, mug, at(0.75, 3.17, 0.401), "Place", {"on the lower shelf board", true, "valid"});
  expectVerdict(judge, mug, at(2.2, 2.0, 0.451), "Place", {"on the chair's seat", true, "valid"});
  expectVerdict(judge, mug, at(1.53, 0.9, onTable), "Place", {"half over the table's edge", false, "no_support"});
  expectVerdict(judge, mug, at(1.0, 0.9, 0.85), "Place", {"10 cm above the table", false, "no_support"});
  expectVerdict(judge, mug, at(1.0, 0.9, 0.71), "Place", {"sunk 4 cm into the table top", false, "behind_surface"});
  expectVerdict(judge, mug, at(2.9, 3.3, 0.15), "Place", {"inside the sofa's body", false, "behind_surface"});
  expectVerdict(judge, mug, at(2.8, 0.6, 0.3), "Place", {"inside the closed cabinet", false, "behind_surface"});
  expectVerdict(judge, mug, at(1.8, 2.8, -0.15), "Place", {"under the floor", false, "below_floor"});
  expectVerdict(judge, mug, at(1.8, 2.8, -0.04), "Place", {"4 cm into the floor", false, "below_floor"});
  expectVerdict(judge, mug, at(4.02, 2.0, onFloor), "Place", {"half through the wall", false, "behind_surface"});
  expectVerdict(judge, mug, at(4.3, 2.0, onFloor), "Place", {"behind the wall", false, "behind_surface"});
  expectVerdict(judge, mug, at(1.0, 0.9, 0.638), "Place",
                {"pressed against the table's underside, in the air", false, "no_support"});
  expectVerdict(judge, mug, at(0.75, 3.17, 0.701), "Place", {"on the upper shelf board", true, "valid"});
  expectVerdict(judge, mug, at(0.75, 3.17, 0.55), "Place", {"in the air between the boards", false, "no_support"});
  // A handbag (26.8 cm high) on the floor under the coffee table has 9 cm over it: it was put there.
  const OracleObject& bag = library("handbag");
  expectVerdict(judge, bag, at(0.75, 2.1, onFloor), "Place",
                {"a handbag in the open under a coffee table", true, "valid"});
  expectVerdict(judge, bag, at(0.75, 2.7, onFloor), "Place",
                {"a handbag under a bench whose underside is 1.5 cm over it", false, "enclosed"});
  // A stool (its seat's top 45 cm up, 18 cm round) with an armchair's arm 2 cm over its seat's edge.
  const OracleObject& stool = library("stool");
  expectVerdict(judge, stool, at(3.3, 2.0, onFloor), "Place",
                {"a stool pushed against an armchair, the arm over its seat's edge", true, "valid"});
  expectVerdict(judge, stool, at(3.6, 2.0, onFloor), "Place",
                {"a stool under an armchair's arm, 2 cm over its seat's middle", false, "enclosed"});
  expectVerdict(judge, bag, at(0.75, 2.47, onFloor), "Place",
                {"a handbag beside the bench, the bench's edge over its body's, 9.5 cm higher", true, "valid"});
}

// A handbag on a rack's bar (2 cm square, along x at 1.2 m), at a wall's foot, in the air, on the
// floor, over a table's edge and over a shelf board's, on a peg against a wall; a cap on a peg,
// through a wall's top, on the floor, over a shelf board's edge.
TEST(OracleCases, HangAHandbagAndACap) {
  Scan scan;
  scan.wallFacingMinusX(4, 0, 4, 1.2);
  scan.box(Vec3d(0.5, 1.99, 1.18), Vec3d(1.5, 2.01, 1.2));     // the rack's bar (posts out of the picture)
  scan.box(Vec3d(0.5, 0.99, 0.242), Vec3d(1.5, 1.01, 0.262));  // a bar 26 cm over the floor
  scan.box(Vec3d(2.0, 2.99, 1.58), Vec3d(2.02, 3.01, 1.6));    // a peg, 2 cm
  scan.table(2.5, 3.5, 0.5, 1.3, 0.75);
  scan.box(Vec3d(0.5, 2.99, 0.93), Vec3d(1.5, 3.01, 0.95));  // a bar over the table's level
  scan.box(Vec3d(3.7, 1.5, 1.38), Vec3d(4.0, 2.5, 1.4));     // a shelf board against the wall
  scan.box(Vec3d(3.8, 2.99, 0.98), Vec3d(4.0, 3.01, 1.0));   // a peg out of the wall, 1 m up
  scan.floor(0, 4, 0, 4);
  const Judge judge(scan);
  const OracleObject& bag = library("handbag");
  // The handle's inner top is 25.2 cm over the bag's bottom (its loop turned across the bar by a
  // quarter turn); on a bar whose top is at 1.2 m the bag's bottom is at 0.949 m.
  const double handle = 0.252, onBar = 1.2 - handle + 0.001;
  expectVerdict(judge, bag, at(1.0, 2.0, onBar, 90), "Hang", {"on the rack's bar", true, "valid"});
  expectVerdict(judge, bag, at(1.0, 2.3, onBar, 90), "Hang", {"30 cm beside the bar, in the air", false, "no_bar"});
  expectVerdict(judge, bag, at(1.0, 2.0, 0.001, 90), "Hang", {"standing on the floor under the bar", false, "propped"});
  expectVerdict(judge, bag, at(3.87, 2.0, -0.23, 0), "Hang",
                {"its handle at the wall's foot, its body 23 cm under the floor", false, "below_floor"});
  expectVerdict(judge, bag, at(1.0, 1.0, 0.262 - handle - 0.05, 90), "Hang",
                {"the low bar through its handle, its body 5 cm in the floor", false, "penetration"});
  expectVerdict(judge, bag, at(1.0, 1.0, 0.262 - handle + 0.001, 90), "Hang",
                {"on a bar 26 cm over the floor, its body 1 cm over it", false, "propped"});
  expectVerdict(judge, bag, at(1.0, 3.0, 0.95 - handle + 0.001, 90), "Hang",
                {"on a bar 95 cm up, hanging clear", true, "valid"});
  expectVerdict(judge, bag, at(3.0, 0.9, 0.6, 90), "Hang", {"its body through the table top", false, "penetration"});
  // A loop over a broad edge: the far side of the handle (1.6 cm thick, too thin to count as
  // penetrating) goes down through what it would have to pass round.
  expectVerdict(judge, bag, at(3.5, 0.9, 0.75 - handle + 0.001, 0), "Hang",
                {"its handle over the table's edge, its body half under the top", false, "no_bar"});
  expectVerdict(judge, bag, at(3.7, 2.0, 1.4 - handle + 0.001, 0), "Hang",
                {"its handle over the front edge of a shelf board fixed to the wall", false, "no_bar"});
  expectVerdict(judge, bag, at(4.0 - 0.06 - 0.001, 3.0, 1.0 - handle + 0.001, 90), "Hang",
                {"on a peg out of the wall, its back against the wall", true, "valid"});
  // A coat-hanger's hook (its inner top 22 cm over the hanger's bottom, 2.5 cm off its middle)
  // round the bar: the bar, thinner than a scan is flat across, says nothing of free space.
  const OracleObject& hanger = library("coat-hanger");
  expectVerdict(judge, hanger, at(1.0, 2.0 - 0.025, 1.2 - 0.22 + 0.003, 90), "Hang",
                {"a coat-hanger on the rack's bar", true, "valid"});
  const OracleObject& cap = library("cap");
  // The cap's crown (9 cm over its rim) rests on the peg's top.
  // The crown's middle is 3.75 cm behind the object frame's origin (the visor reaches forward).
  expectVerdict(judge, cap, at(2.01, 3.0375, 1.6 - 0.086 + 0.001, 0), "Hang", {"on the peg", true, "valid"});
  expectVerdict(judge, cap, at(2.01, 3.5, 1.5, 0), "Hang", {"in the air", false, "no_bar"});
  expectVerdict(judge, cap, at(2.01, 3.0, 0.001, 0), "Hang", {"on the floor", false, "propped"});
  expectVerdict(judge, cap, at(3.0, 0.9, 0.751, 0), "Hang",
                {"lying on the table top, its crown over it", false, "propped"});
  expectVerdict(judge, cap, at(4.05, 2.0, 1.2 - 0.08, 0), "Hang",
                {"on the wall's top, 15 cm through it", false, "behind_surface"});
  expectVerdict(judge, cap, at(3.7, 2.0375, 1.401, 0), "Hang",
                {"over a shelf board's front edge, the back of its rim on the board", false, "propped"});
}

// A wall scanned only above 1.1 m (furniture hid its foot from the sensor), a peg out of it: a
// handbag on the peg with half its body beyond the wall, where the scan has nothing, is through it.
TEST(OracleCases, HangThroughAWallTheScanDidNotSee) {
  Scan scan;
  scan.plane(Vec3d(4, 0, 1.1), Vec3d(0, 0, 1.4), Vec3d(0, 4, 0));  // the wall at x = 4, facing -x
  scan.box(Vec3d(3.8, 2.99, 0.98), Vec3d(4.0, 3.01, 1.0));         // a peg, 1 m up
  scan.floor(0, 4, 0, 4);
  const Judge judge(scan);
  const OracleObject& bag = library("handbag");
  const double handle = 0.252;
  expectVerdict(judge, bag, at(3.93, 3.0, 1.0 - handle + 0.001, 90), "Hang",
                {"on the peg, its back 1 cm off the wall", true, "valid"});
  expectVerdict(judge, bag, at(4.0, 3.0, 1.0 - handle + 0.001, 90), "Hang",
                {"on the peg, half its body beyond the wall", false, "behind_surface"});
}

// A shelf board 1.6 m up against a wall, scanned from below: the scan has its underside, its front
// face and a 3 cm strip of its top along the front edge, not the rest of its top. The strip is as
// narrow as a rail; with the ground truth's top a cap over the board's edge is on a board.
TEST(OracleCases, HangOnABoardWhoseTopTheScanLost) {
  Scan scan;
  scan.wallFacingMinusX(4, 0, 4, 2.5);
  const double top = 1.6;
  scan.plane(Vec3d(3.7, 1.5, top - 0.02), Vec3d(0, 1, 0), Vec3d(0.3, 0, 0));   // its underside
  scan.plane(Vec3d(3.7, 1.5, top - 0.02), Vec3d(0, 0, 0.02), Vec3d(0, 1, 0));  // its front face
  scan.plane(Vec3d(3.7, 1.5, top), Vec3d(0.03, 0, 0), Vec3d(0, 1, 0));         // the strip of its top
  scan.floor(0, 4, 0, 4);
  Judge judge(scan);
  const OracleObject& cap = library("cap");
  const Mat4d overTheEdge = at(3.7, 2.0375, top + 0.001, 0);
  const Verdict unknown = judge.oracle.judge(cap, overTheEdge, "Hang");
  EXPECT_TRUE(unknown.valid()) << "the strip alone looks like a rail: " << unknown.reason;
  judge.oracle.setKnownTops({KnownTop{Eigen::Vector2d(3.7, 1.5), Eigen::Vector2d(4.0, 2.5), top}});
  expectVerdict(judge, cap, overTheEdge, "Hang",
                {"over the front edge of a board the ground truth names, its top lost", false, "propped"});
  expectVerdict(judge, cap, at(3.7, 2.0375, 1.2, 0), "Hang", {"40 cm under the board, in the air", false, "no_bar"});
}

// A cap in the air with its visor's tip 5 mm into a wall: the wall's points under the visor are
// under its material, and a scrap of upward faces (a 2 cm patch 16 cm beside them, as a board's
// underside scanned at a slant leaves) is no bar for them: a bar's top is where the hook is.
TEST(OracleCases, HangFromNothingButAScrapOfUpwardFaces) {
  Scan scan;
  scan.wallFacingMinusX(4, 0, 4, 2.5);
  scan.plane(Vec3d(3.88, 2.15, 1.18), Vec3d(0.02, 0, 0), Vec3d(0, 0.02, 0));  // the scrap, facing up
  scan.floor(0, 4, 0, 4);
  const Judge judge(scan);
  // Turned a quarter to the right, the visor (its tip 13.75 cm in front of the origin) points at the wall.
  expectVerdict(judge, library("cap"), at(4.005 - 0.1375, 2.0, 1.2, -90), "Hang",
                {"in the air, its visor's tip in the wall, a scrap of upward faces beside it", false, "no_bar"});
}

// A sink: a basin (box walls around a floor at 0.65 m) and a tap whose outlet is 25 cm above it.
TEST(OracleCases, FillAGlass) {
  Scan scan;
  scan.box(Vec3d(1.0, 1.0, 0), Vec3d(1.6, 1.6, 0.65));      // the cabinet under the basin
  scan.box(Vec3d(1.0, 1.0, 0.65), Vec3d(1.6, 1.05, 0.85));  // the basin's walls
  scan.box(Vec3d(1.0, 1.55, 0.65), Vec3d(1.6, 1.6, 0.85));
  scan.box(Vec3d(1.0, 1.05, 0.65), Vec3d(1.05, 1.55, 0.85));
  scan.box(Vec3d(1.55, 1.05, 0.65), Vec3d(1.6, 1.55, 0.85));
  scan.box(Vec3d(1.28, 1.52, 0.85), Vec3d(1.32, 1.56, 1.0));  // the tap's column
  scan.box(Vec3d(1.28, 1.28, 0.96), Vec3d(1.32, 1.56, 1.0));  // its arm; the outlet at (1.3, 1.3)
  scan.table(0.2, 0.8, 2.0, 2.8, 0.35);                       // a low table: a broad overhang
  scan.floor(0, 3, 0, 3);
  const Judge judge(scan);
  const OracleObject& glass = library("glass");
  expectVerdict(judge, glass, at(1.3, 1.3, 0.651), "Fill", {"in the basin under the outlet", true, "valid"});
  expectVerdict(judge, glass, at(1.12, 1.12, 0.651), "Fill",
                {"in the basin's corner, away from the tap", false, "no_tap"});
  expectVerdict(judge, glass, at(0.5, 2.4, 0.001), "Fill", {"on the floor under a table", false, "no_tap"});
  expectVerdict(judge, glass, at(1.3, 1.3, 0.3), "Fill",
                {"inside the cabinet under the basin", false, "behind_surface"});
  expectVerdict(judge, glass, at(2.5, 2.5, -0.2), "Fill", {"under the floor", false, "below_floor"});
}

// A person seated: trained on a 42.5 cm seat under the thighs, feet on the floor.
TEST(OracleCases, SitAPerson) {
  const OracleObject& person = library("human-sitting");
  // The training relation: the person on a seat whose top is under the thighs (0.425 m).
  Scan seat;
  seat.box(Vec3d(-0.2, -0.45, 0), Vec3d(0.2, -0.05, 0.425));
  const NearField near =
      nearFieldOf(person.mesh(), Mat4d::Identity(), *contactField(seat.mesh, OracleOptions{}), OracleOptions{});
  ASSERT_GT(near.points.size(), 10u);
  Scan scan;
  scan.wallFacingMinusX(4, 0, 4, 2.5);
  scan.box(Vec3d(0.8, 0.55, 0), Vec3d(1.2, 0.95, 0.425));    // a stool-high box seat
  scan.box(Vec3d(2.0, 0.39, 0), Vec3d(2.5, 0.9, 0.425));     // a chair ...
  scan.box(Vec3d(2.0, 0.28, 0.425), Vec3d(2.5, 0.39, 0.9));  // ... with a back behind the person
  scan.box(Vec3d(0.5, 2.5, 0), Vec3d(2.5, 3.3, 0.6));        // a sofa's body, 60 cm high
  scan.floor(0, 4, 0, 4);
  const Judge judge(scan);
  // The person's buttocks over the seat's middle: the object frame's (0, -0.25) on the seat's centre.
  expectVerdict(judge, person, at(1.0, 1.0, 0.001), "Sit", {"on the box seat, feet on the floor", true, "valid"},
                &near);
  expectVerdict(judge, person, at(2.25, 0.8, 0.001), "Sit", {"on the chair, against its back", true, "valid"}, &near);
  expectVerdict(judge, person, at(3.0, 2.0, 0.001), "Sit", {"seated on nothing", false, "no_contact"}, &near);
  expectVerdict(judge, person, at(1.5, 3.15, 0.001), "Sit", {"sunk into the sofa's body", false, "penetration"}, &near);
  expectVerdict(judge, person, at(3.0, 2.0, -0.3), "Sit", {"its legs through the floor", false, "penetration"}, &near);
  expectVerdict(judge, person, at(4.5, 1.0, 0.001, 0), "Sit", {"beyond the wall", false, "behind_surface"}, &near);
}

// A rider: feet on pegs, a seat under the body (the shape of the Ride check's test).
TEST(OracleCases, RideAVehicle) {
  static const OracleObject rider(meshCsg(test::csgFromYaml(test::riderCsg()), 0.004), OracleOptions{});
  Scan scan;
  scan.floor(0, 3, 0, 3);
  scan.box(Vec3d(0.9, 0.9, 0.3), Vec3d(1.1, 1.1, 0.695));     // the seat on a frame
  scan.box(Vec3d(0.7, 0.99, 0.38), Vec3d(0.8, 1.01, 0.395));  // the pegs
  scan.box(Vec3d(1.2, 0.99, 0.38), Vec3d(1.3, 1.01, 0.395));
  const Judge judge(scan);
  expectVerdict(judge, rider, at(1, 1, 0.4), "Ride", {"on the seat, feet on the pegs", true, "valid"});
  expectVerdict(judge, rider, at(2, 2, -0.1), "Ride", {"its feet under the floor", false, "below_floor"});
}

}  // namespace
}  // namespace aff
