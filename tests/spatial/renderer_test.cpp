// The renderer against what projection says: a unit cube seen straight on covers exactly the square
// its front face projects to, marks show in front of it and not behind it, the cut-away drops the
// near wall of a room seen from outside, and the pixels do not depend on the thread count.
#include "pipeline/spatial/renderer.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>

#include "pipeline/core/error.h"
#include "tests/mesh_util.h"

namespace aff {
namespace {

// The cube [-h, h]^3; `inward`: a room.
Mesh cube(float h, bool inward = false) { return test::boxMesh(Vec3f::Constant(-h), Vec3f::Constant(h), inward); }

Camera straightOn() {
  Camera c;
  c.eye = Vec3d(0, 0, 5);
  c.target = Vec3d::Zero();
  c.up = Vec3d::UnitY();
  c.fovDegrees = 40;
  c.width = c.height = 200;
  return c;
}

bool isBackground(const Image& im, int x, int y) {
  const float* p = im.at(x, y);
  return p[0] == 1.f && p[1] == 1.f && p[2] == 1.f;
}

TEST(Renderer, CubeSilhouetteIsTheProjectedFrontFace) {
  const Camera camera = straightOn();
  // The front face (z = 0.5) is 4.5 from the eye: its half width in pixels is 100 * 0.5 / (4.5 tan 20°).
  const double half = 100 * 0.5 / (4.5 * std::tan(20 * M_PI / 180));
  const auto corner = camera.project(Vec3d(0.5, 0.5, 0.5));
  ASSERT_TRUE(corner);
  EXPECT_NEAR(corner->x(), 100 + half, 1e-9);
  EXPECT_NEAR(corner->y(), 100 - half, 1e-9);  // +Y is up, pixel y runs down
  EXPECT_NEAR(corner->z(), std::sqrt(0.5 + 4.5 * 4.5), 1e-9);
  const Image im = render({{cube(0.5f), Rgb{0.8f, 0.2f, 0.2f}, false}}, camera, {});
  int inside = 0, outside = 0;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      const double dx = std::abs(x + 0.5 - 100), dy = std::abs(y + 0.5 - 100);
      if (dx < half - 1 && dy < half - 1) {
        EXPECT_FALSE(isBackground(im, x, y)) << x << "," << y;
        ++inside;
      } else if (dx > half + 1 || dy > half + 1) {
        EXPECT_TRUE(isBackground(im, x, y)) << x << "," << y;
        ++outside;
      }
    }
  EXPECT_GT(inside, 3000);
  EXPECT_GT(outside, 30000);
  // The face turned to the camera is lit from the front (red dominates, not black).
  EXPECT_GT(im.at(100, 100)[0], 0.3f);
  EXPECT_LT(im.at(100, 100)[1], im.at(100, 100)[0]);
}

TEST(Renderer, MarksShowInFrontAndHideBehind) {
  const Camera camera = straightOn();
  PointMarks front{{Vec3f(0.f, 0.f, 0.6f)}, {Rgb{0, 0, 1}}, 3};
  PointMarks behind{{Vec3f(0.2f, 0.2f, -0.6f)}, {Rgb{0, 1, 0}}, 3};
  PointMarks beside{{Vec3f(0.9f, 0.f, -0.6f)}, {Rgb{0, 1, 0}}, 3};
  const Image im = render({{cube(0.5f), Rgb{0.8f, 0.8f, 0.8f}, false}}, camera, {}, {front, behind, beside});
  const auto f = camera.project(Vec3d(0, 0, 0.6)), b = camera.project(Vec3d(0.2, 0.2, -0.6)),
             s = camera.project(Vec3d(0.9, 0, -0.6));
  const float* pf = im.at(int(f->x()), int(f->y()));
  EXPECT_EQ(pf[2], 1.f);
  EXPECT_EQ(pf[0], 0.f);
  const float* pb = im.at(int(b->x()), int(b->y()));
  EXPECT_NE(pb[1], 1.f) << "a mark behind the cube must stay hidden";
  const float* ps = im.at(int(s->x()), int(s->y()));
  EXPECT_EQ(ps[1], 1.f);  // behind nothing: drawn over the background
  EXPECT_EQ(ps[0], 0.f);
}

TEST(Renderer, MarksJustInFrontOfTheEyeAreDropped) {
  // Projected to ~1e7 pixels off the image: drawn nowhere, and nothing overflows.
  const Camera camera = straightOn();
  PointMarks near{{Vec3f(1.f, 1.f, 4.9999999f)}, {Rgb{1, 0, 0}}, 3};
  LineMarks ray{{{Vec3f(1.f, 1.f, 4.9999999f), Vec3f(0.f, 0.f, 0.5f)}}, {Rgb{1, 0, 0}}, 1};
  const Image im = render({{cube(0.5f), Rgb{0.8f, 0.8f, 0.8f}, false}}, camera, {}, {near}, {ray});
  EXPECT_TRUE(isBackground(im, 0, 0));
  EXPECT_TRUE(isBackground(im, 199, 199));
}

TEST(Renderer, CutAwayDropsTheNearWallOfARoom) {
  // A room (faces inward) with a small red block on its floor; the camera is outside, above a wall.
  Mesh block = cube(0.1f);
  for (auto& p : block.positions) p.z() -= 0.9f;
  Camera c;
  c.eye = Vec3d(0, -4, 3);
  c.target = Vec3d(0, 0, -0.9);
  c.width = c.height = 120;
  const auto at = c.project(Vec3d(0, 0, -0.8));
  for (bool cut : {false, true}) {
    const Image im =
        render({{cube(1.f, true), Rgb{0.2f, 0.2f, 0.9f}, cut}, {block, Rgb{0.9f, 0.1f, 0.1f}, false}}, c, {});
    const float* p = im.at(int(at->x()), int(at->y()));
    if (cut)
      EXPECT_GT(p[0], p[2]) << "with the cut, the block inside shows";
    else
      EXPECT_GT(p[2], p[0]) << "without it, the near wall hides the block";
  }
}

TEST(Renderer, SameImageAtAnyThreadCount) {
  Camera c;
  c.eye = Vec3d(2, -3, 2.5);
  c.width = 96;
  c.height = 64;
  RenderOptions o;
  o.aoSamples = 8;
  Image one, many;
  {
    tbb::global_control g(tbb::global_control::max_allowed_parallelism, 1);
    one = render({{cube(0.5f), std::nullopt, false}}, c, o);
  }
  many = render({{cube(0.5f), std::nullopt, false}}, c, o);
  EXPECT_EQ(one.pixels, many.pixels);
}

TEST(Renderer, FramingCameraSeesTheWholeBox) {
  Aabb box;
  box.extend(Vec3d(-2, -1, 0));
  box.extend(Vec3d(3, 2, 2.5));
  for (double elevation : {35.0, 90.0}) {
    const Camera c = framingCamera(box, -135, elevation, 40, 320, 240);
    for (int k = 0; k < 8; ++k) {
      const Vec3d corner(k & 1 ? 3 : -2, k & 2 ? 2 : -1, k & 4 ? 2.5 : 0);
      const auto p = c.project(corner);
      ASSERT_TRUE(p);
      EXPECT_GE(p->x(), 0);
      EXPECT_LE(p->x(), 320);
      EXPECT_GE(p->y(), 0);
      EXPECT_LE(p->y(), 240);
    }
  }
}

TEST(Renderer, BadOptionsNameTheOption) {
  RenderOptions o;
  o.supersampling = 0;
  try {
    render({{cube(0.5f), std::nullopt, false}}, straightOn(), o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "render: supersampling must be 1 to 8 (got 0)");
  }
}

}  // namespace
}  // namespace aff
