// render.scenes' summary: every field round-trips, the text is the one the stage wrote before it had
// a type (same keys, same order), and a bad file names the key.
#include "pipeline/io/render_summary_json.h"

#include <gtest/gtest.h>

#include "pipeline/core/error.h"

namespace aff {
namespace {

RenderSummary sample() {
  RenderSummary s;
  s.scene = "scene9000_00";
  s.images.push_back({"scene9000_00_overview.png",
                      "overview",
                      "Scene scene9000_00 from above.",
                      {Vec3d(-1.5, -3.25, 6.5), Vec3d(2, 1.5, 1), Vec3d::UnitZ(), 40, 640, 480}});
  s.images.push_back({"scene9000_00_closeup_Place.png",
                      "closeup_Place",
                      "Close-up of a mug.",
                      {Vec3d(1, 2, 3), Vec3d(1, 2, 0), Vec3d::UnitY(), 35.5, 320, 240}});
  return s;
}

std::string errorOf(const std::string& text) {
  try {
    parseRenderSummary(text, "r.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RenderSummaryJson, EveryFieldRoundTrips) {
  const RenderSummary s = sample();
  const std::string text = formatRenderSummary(s);
  const RenderSummary back = parseRenderSummary(text, "r.json");
  EXPECT_EQ(back.scene, s.scene);
  ASSERT_EQ(back.images.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.images[i].file, s.images[i].file);
    EXPECT_EQ(back.images[i].view, s.images[i].view);
    EXPECT_EQ(back.images[i].caption, s.images[i].caption);
    EXPECT_EQ(back.images[i].camera.eye, s.images[i].camera.eye);
    EXPECT_EQ(back.images[i].camera.target, s.images[i].camera.target);
    EXPECT_EQ(back.images[i].camera.up, s.images[i].camera.up);
    EXPECT_EQ(back.images[i].camera.fovDegrees, s.images[i].camera.fovDegrees);
    EXPECT_EQ(back.images[i].camera.width, s.images[i].camera.width);
    EXPECT_EQ(back.images[i].camera.height, s.images[i].camera.height);
  }
  EXPECT_EQ(formatRenderSummary(back), text);
  // Keys sorted, two-space indent: the layout the stage wrote before this type existed.
  EXPECT_EQ(text.rfind("{\n  \"images\": [\n    {\n      \"camera\": {\n        \"eye\": [", 0), 0u) << text;
}

TEST(RenderSummaryJson, BadFilesNameTheKey) {
  const std::string good = formatRenderSummary(sample());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  EXPECT_EQ(errorOf("[]"), "r.json: the top level: expected an object, got a list");
  EXPECT_EQ(errorOf(with("\"view\": \"overview\"", "\"wiew\": \"overview\"")), "r.json: images[0].view: missing");
  EXPECT_EQ(errorOf(with("\"width\": 640", "\"width\": -640")),
            "r.json: images[0].camera.width: expected a count, got a negative or fractional number");
  EXPECT_EQ(errorOf(with("\"scene9000_00_overview.png\"", "\"../x.png\"")),
            "r.json: images[0].file: '../x.png' is not a file name beside the summary");
}

}  // namespace
}  // namespace aff
