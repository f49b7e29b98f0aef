// A furniture model's JSON: every field round-trips, the text is stable, and bad files name the key.
#include "pipeline/io/furniture_json.h"

#include <gtest/gtest.h>

#include "pipeline/core/error.h"
#include "pipeline/io/atomic_file.h"
#include "tests/test_util.h"

namespace aff {
namespace {

FurnitureModel sample() {
  FurnitureModel m;
  m.name = "sink-washbasin";
  m.model = "Blend Swap CC-0#washbasin";
  m.kind = "sink";
  m.mount = "wall";
  m.mountHeight = 0.35;
  m.againstWall = true;
  m.size = Vec3d(0.564, 0.457, 0.931);
  AffordedRegion basin;
  basin.category = "Fill";
  basin.shape = "basin";
  basin.min = Vec3d(-0.2, -0.15, 0.65);
  basin.max = Vec3d(0.2, 0.12, 0.76);
  basin.outlet = Vec3d(0, 0.087, 0.86);
  AffordedRegion top;
  top.category = "Place";
  top.min = Vec3d(-0.28, -0.22, 0.76);
  top.max = Vec3d(0.28, 0.22, 0.76);
  top.clearance = 0.1;
  AffordedRegion bar;
  bar.category = "Hang";
  bar.shape = "bar";
  bar.from = Vec3d(-0.2, 0.2, 0.8);
  bar.to = Vec3d(0.2, 0.2, 0.8);
  bar.min = bar.from;
  bar.max = bar.to;
  m.regions = {basin, top, bar};
  return m;
}

std::string errorOf(const std::string& text) {
  try {
    parseFurniture(text, "f.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(FurnitureJson, EveryFieldRoundTrips) {
  test::TempDir dir;
  const FurnitureModel m = sample();
  writeFurniture(dir / "f.json", m);
  const FurnitureModel back = readFurniture(dir / "f.json");
  EXPECT_EQ(back.name, m.name);
  EXPECT_EQ(back.model, m.model);
  EXPECT_EQ(back.kind, m.kind);
  EXPECT_EQ(back.mount, m.mount);
  EXPECT_EQ(back.mountHeight, m.mountHeight);
  EXPECT_EQ(back.againstWall, m.againstWall);
  EXPECT_EQ(back.size, m.size);
  ASSERT_EQ(back.regions.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.regions[i].category, m.regions[i].category);
    EXPECT_EQ(back.regions[i].shape, m.regions[i].shape);
    EXPECT_EQ(back.regions[i].min, m.regions[i].min);
    EXPECT_EQ(back.regions[i].max, m.regions[i].max);
  }
  EXPECT_EQ(back.regions[0].outlet, m.regions[0].outlet);
  EXPECT_EQ(back.regions[1].clearance, 0.1);
  EXPECT_EQ(back.regions[2].from, m.regions[2].from);
  EXPECT_EQ(back.regions[2].to, m.regions[2].to);
  EXPECT_EQ(formatFurniture(back), readFile(dir / "f.json"));
}

TEST(FurnitureJson, BadFilesNameTheKey) {
  const std::string good = formatFurniture(sample());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  EXPECT_EQ(errorOf(with("\"kind\": \"sink\"", "\"kind\": \"wardrobe\"")), "f.json: kind: unknown kind 'wardrobe'");
  EXPECT_EQ(errorOf(with("\"mount\": \"wall\"", "\"mount\": \"ceiling\"")),
            "f.json: mount: expected floor or wall, got 'ceiling'");
  EXPECT_EQ(errorOf(with("\"category\": \"Fill\"", "\"category\": \"fill\"")),
            "f.json: regions[0].category: unknown category 'fill'");
  EXPECT_EQ(errorOf(with("\"shape\": \"basin\"", "\"shape\": \"hook\"")),
            "f.json: regions[0].shape: unknown shape 'hook' (allowed: surface, bar, basin)");
  EXPECT_EQ(errorOf(with("\"outlet\"", "\"spout\"")), "f.json: regions[0].outlet: missing");
  EXPECT_EQ(errorOf(with("\"against_wall\": true", "\"against_wall\": 1")),
            "f.json: against_wall: expected true or false, got a number");
  FurnitureModel inverted = sample();
  inverted.regions[0].max.x() = -0.3;  // formatting takes it as it is; reading checks it
  EXPECT_EQ(errorOf(formatFurniture(inverted)), "f.json: regions[0]: min is above max on some axis");
}

}  // namespace
}  // namespace aff
