// The horizontal surfaces found on a furniture model: a chair's seat less what its back overhangs,
// a shelf's boards with the space between them, a slatted bench as one seat, no sofa arm, the
// largest of a stool's surfaces; against boxes whose surfaces are known exactly.
#include "pipeline/core/furniture.h"

#include <gtest/gtest.h>

#include "pipeline/core/error.h"
#include "tests/mesh_util.h"

namespace aff {
namespace {

void add(Mesh& m, const Vec3f& lo, const Vec3f& hi) {
  const Mesh b = test::boxMesh(lo, hi);
  const auto base = std::uint32_t(m.positions.size());
  m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
  for (auto f : b.faces) m.faces.push_back({base + f[0], base + f[1], base + f[2]});
}

// Four legs, a 40 cm seat whose top is at 0.45 m and a back over the seat's last 5 cm from 0.5 m up.
Mesh chair() {
  Mesh m;
  for (float x : {-0.2f, 0.17f})
    for (float y : {-0.2f, 0.17f}) add(m, Vec3f(x, y, 0), Vec3f(x + 0.03f, y + 0.03f, 0.42f));
  add(m, Vec3f(-0.2f, -0.2f, 0.42f), Vec3f(0.2f, 0.2f, 0.45f));
  add(m, Vec3f(-0.2f, 0.145f, 0.5f), Vec3f(0.2f, 0.2f, 0.9f));
  return m;
}

TEST(FurnitureSurfaces, ChairSeatLessWhatItsBackOverhangs) {
  const std::vector<AffordedRegion> found = findHorizontalSurfaces(chair(), defaultSurfaceSearch("chair"));
  ASSERT_EQ(found.size(), 1u);
  const AffordedRegion& seat = found[0];
  EXPECT_EQ(seat.category, "Sit");
  EXPECT_EQ(seat.shape, "surface");
  EXPECT_NEAR(seat.min.z(), 0.45, 1e-6);
  EXPECT_NEAR(seat.max.z(), 0.45, 1e-6);
  EXPECT_NEAR(seat.min.x(), -0.2, 1e-9);
  EXPECT_NEAR(seat.max.x(), 0.2, 1e-9);
  EXPECT_NEAR(seat.min.y(), -0.2, 1e-9);
  // Cells whose centres lie under the back (y >= 0.145) have 5 cm of free space: no seat.
  EXPECT_NEAR(seat.max.y(), 0.14, 1e-9);
  EXPECT_EQ(seat.clearance, 0);  // nothing over the rest of it
}

TEST(FurnitureSurfaces, ShelfBoardsWithRoomBetweenThemButNotADrawerGap) {
  Mesh m;
  // Boards (tops at 0.05, 0.42, 0.82 and 0.87, 1.2): the one at 0.82 has 3 cm under the next.
  for (float top : {0.05f, 0.42f, 0.82f, 0.87f, 1.2f})
    add(m, Vec3f(-0.4f, -0.15f, top - 0.02f), Vec3f(0.4f, 0.15f, top));
  const std::vector<AffordedRegion> found = findHorizontalSurfaces(m, defaultSurfaceSearch("shelf"));
  ASSERT_EQ(found.size(), 4u);
  const double heights[] = {0.05, 0.42, 0.87, 1.2};
  const double clearance[] = {0.35, 0.38, 0.31, 0};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(found[i].category, "Place");
    EXPECT_NEAR(found[i].min.z(), heights[i], 1e-6) << i;
    EXPECT_NEAR(found[i].clearance, clearance[i], 1e-6) << i;
    EXPECT_NEAR(found[i].min.x(), -0.4, 1e-9);
    EXPECT_NEAR(found[i].max.y(), 0.16, 1e-9);  // the cells round the board's edge up to the grid
  }
}

TEST(FurnitureSurfaces, SlatsAreOneSeatAndArmsAreNone) {
  Mesh m;
  // Five 8 cm slats 2 cm apart at 0.45 m; arms 10 cm wide at 0.58 m.
  for (int k = 0; k < 5; ++k) {
    const float y = -0.25f + 0.1f * float(k);
    add(m, Vec3f(-0.8f, y, 0.42f), Vec3f(0.8f, y + 0.08f, 0.45f));
  }
  add(m, Vec3f(-0.9f, -0.25f, 0.0f), Vec3f(-0.8f, 0.23f, 0.58f));
  add(m, Vec3f(0.8f, -0.25f, 0.0f), Vec3f(0.9f, 0.23f, 0.58f));
  const std::vector<AffordedRegion> found = findHorizontalSurfaces(m, defaultSurfaceSearch("bench"));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].min.z(), 0.45, 1e-6);
  EXPECT_NEAR(found[0].min.y(), -0.26, 1e-9);
  EXPECT_NEAR(found[0].max.y(), 0.24, 1e-9);
  EXPECT_NEAR(found[0].min.x(), -0.8, 1e-9);
  EXPECT_NEAR(found[0].max.x(), 0.8, 1e-9);
}

TEST(FurnitureSurfaces, TheLargestUnlessAllAreAsked) {
  Mesh m;
  add(m, Vec3f(-0.2f, -0.2f, 0.72f), Vec3f(0.2f, 0.2f, 0.75f));     // a bar stool's seat
  add(m, Vec3f(-0.2f, -0.25f, 0.3f), Vec3f(0.2f, -0.21f, 0.32f));   // its foot rest, 4 cm deep
  add(m, Vec3f(-0.12f, -0.12f, 0.5f), Vec3f(0.12f, 0.12f, 0.52f));  // a board under the seat
  SurfaceSearch search = defaultSurfaceSearch("stool");
  std::vector<AffordedRegion> found = findHorizontalSurfaces(m, search);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].min.z(), 0.75, 1e-6);
  search.all = true;
  search.minClearance = 0.2;
  found = findHorizontalSurfaces(m, search);
  ASSERT_EQ(found.size(), 2u);  // the foot rest is too narrow; the board has 20 cm over it
  EXPECT_NEAR(found[0].min.z(), 0.52, 1e-6);
  EXPECT_NEAR(found[0].clearance, 0.2, 1e-6);
  EXPECT_NEAR(found[1].min.z(), 0.75, 1e-6);
}

TEST(FurnitureSurfaces, KindsAndTheirSearches) {
  EXPECT_EQ(furnitureKinds().size(), 13u);
  for (const auto& kind : furnitureKinds()) {
    const SurfaceSearch s = defaultSurfaceSearch(kind);
    EXPECT_EQ(s.category.empty(), kind == "rack" || kind == "sink") << kind;
    if (!s.category.empty()) EXPECT_LT(s.zLo, s.zHi) << kind;
  }
  EXPECT_EQ(defaultSurfaceSearch("vehicle").category, "Ride");
  EXPECT_EQ(defaultSurfaceSearch("bed").category, "Sit");
  EXPECT_TRUE(findHorizontalSurfaces(chair(), defaultSurfaceSearch("rack")).empty());
  try {
    defaultSurfaceSearch("wardrobe");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "unknown furniture kind 'wardrobe'");
  }
}

}  // namespace
}  // namespace aff
