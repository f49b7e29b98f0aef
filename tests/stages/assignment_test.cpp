// The assignment on hand-built cases: of two overlapping placements the higher-scored is kept, one
// beside them is kept too, one sunk into the floor is rejected by the scene test, the caps hold,
// ties are broken by test point, and touching objects (face to face) do not count as overlapping.
#include "stages/scene/assignment.h"

#include <gtest/gtest.h>

#include "pipeline/spatial/point_box_index.h"
#include "pipeline/spatial/surface_sampling.h"
#include "tests/mesh_util.h"

namespace aff {
namespace {

Mesh box(float h) { return test::standingBox(h); }

Prediction at(double x, double y, double z, double score, std::uint64_t testPoint,
              const std::string& pair = "Place-box", const std::string& category = "Place") {
  Prediction p;
  p.scene = "s";
  p.testPoint = testPoint;
  p.pair = pair;
  p.category = category;
  p.score = score;
  p.pose(0, 3) = x;
  p.pose(1, 3) = y;
  p.pose(2, 3) = z;
  p.position = Vec3d(x, y, z);
  return p;
}

struct Fixture {
  Mesh mesh = box(0.05f);  // a 10 cm cube standing on z = 0
  CollisionObject object{mesh, 0.004, 0.01};
  std::vector<Vec3d> surface;
  std::vector<Vec3f> floor;
  std::unique_ptr<PointBoxIndex> index;
  Fixture() {
    for (const auto& p : sampleSurface(mesh, 2000, 1).positions) surface.push_back(p.cast<double>());
    for (int i = 0; i < 100; ++i)
      for (int j = 0; j < 100; ++j) floor.emplace_back(-0.4975f + 0.01f * i, -0.4975f + 0.01f * j, 0.f);
    index = std::make_unique<PointBoxIndex>(floor, 0.05);
  }
  AssignResult run(const std::vector<Prediction>& rows, const AssignOptions& o = {}) {
    return assignPredictions(
        rows,
        [&](const Prediction&) {
          return AssignObject{&object, &surface};
        },
        *index, floor, o);
  }
};

TEST(Assignment, KeepsTheHigherOfTwoOverlappingPlacements) {
  Fixture f;
  AssignOptions o;
  o.perPair = 10;
  const std::vector<Prediction> rows = {at(0.0, 0, 0.001, 0.80, 1), at(0.03, 0, 0.001, 0.90, 2),
                                        at(0.25, 0, 0.001, 0.75, 3), at(-0.25, 0, -0.05, 0.95, 4)};
  const AssignResult r = f.run(rows, o);
  ASSERT_EQ(r.kept.size(), 2u);
  EXPECT_EQ(r.kept[0], 1u);  // 0.90 first; 0.80 overlaps it by 7 cm
  EXPECT_EQ(r.kept[1], 2u);  // 0.75 stands 22 cm away
  EXPECT_EQ(r.rejectedObject, 1u);
  EXPECT_EQ(r.rejectedScene, 1u);  // 0.95 is sunk 5 cm into the floor
  EXPECT_EQ(r.considered, 4u);
}

TEST(Assignment, TouchingIsNotOverlapping) {
  Fixture f;
  const AssignObject a{&f.object, &f.surface};
  Mat4d p = Mat4d::Identity(), q = Mat4d::Identity();
  q(0, 3) = 0.1005;  // face to face, half a millimetre apart
  EXPECT_FALSE(objectsOverlap(a, p, a, q, 0.002));
  q(0, 3) = 0.09;  // 1 cm into each other
  EXPECT_TRUE(objectsOverlap(a, p, a, q, 0.002));
  // A small box wholly inside a big one: none of the big one's surface is inside the small one.
  Mesh big = box(0.2f);
  CollisionObject bigObject(big, 0.004, 0.01);
  std::vector<Vec3d> bigSurface;
  for (const auto& s : sampleSurface(big, 2000, 1).positions) bigSurface.push_back(s.cast<double>());
  Mat4d lifted = Mat4d::Identity();
  lifted(2, 3) = 0.1;
  EXPECT_TRUE(objectsOverlap(a, lifted, AssignObject{&bigObject, &bigSurface}, Mat4d::Identity(), 0.002));
}

TEST(Assignment, CapsAndTies) {
  Fixture f;
  AssignOptions o;
  o.perPair = 2;
  o.perCategory = 3;
  std::vector<Prediction> rows;
  for (int i = 0; i < 4; ++i) rows.push_back(at(-0.3 + 0.2 * i, 0.3, 0.001, 0.8, std::uint64_t(10 - i)));
  rows.push_back(at(0, -0.3, 0.001, 0.7, 20, "Place-other"));
  rows.push_back(at(0.3, -0.3, 0.001, 0.6, 21, "Place-third"));
  const AssignResult r = f.run(rows, o);
  ASSERT_EQ(r.kept.size(), 3u);
  EXPECT_EQ(r.kept[0], 3u);  // equal scores: the lowest test point (7) first
  EXPECT_EQ(r.kept[1], 2u);
  EXPECT_EQ(r.kept[2], 4u);  // Place-box is full at 2; Place-other fills the category
  EXPECT_EQ(r.rejectedCap, 3u);
  EXPECT_EQ(r.keptPerCategory.at("Place"), 3u);
}

TEST(Assignment, MinScoreAndBadOptions) {
  Fixture f;
  AssignOptions o;
  o.minScore = 0.85;
  EXPECT_EQ(f.run({at(0, 0, 0.001, 0.8, 1), at(0.3, 0, 0.001, 0.9, 2)}, o).considered, 1u);
  o.perPair = 0;
  try {
    f.run({}, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("assign options: per_pair: 0", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace aff
