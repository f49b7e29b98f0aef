// The configs of the assignment, render and report stages: wrong or missing inputs and options that
// do not go together are found before anything runs, each message naming the stage and the option.
#include <gtest/gtest.h>

#include "pipeline/engine/config.h"
#include "pipeline/engine/runner.h"
#include "stages/builtin.h"

namespace aff {
namespace {

class RenderStagesConfig : public ::testing::Test {
 protected:
  RenderStagesConfig() { registerBuiltinStages(registry_); }
  std::string errors(const std::string& tail) {
    const std::string text =
        "version: 1\nrun: {output: /tmp/never-written}\nstages:\n"
        "  - tag: objects\n    type: assets.objects\n"
        "  - tag: scenes\n    type: synthesize.scenes\n    inputs: [objects]\n"
        "  - tag: read\n    type: readers.scannet\n"
        "  - tag: pairs\n    type: assets.pairs\n    inputs: [objects]\n"
        "  - tag: train\n    type: train.interaction\n    inputs: [objects, pairs]\n"
        "  - tag: agglomerate\n    type: agglomerate.descriptors\n    inputs: [train]\n"
        "  - tag: predict\n    type: predict.affordances\n    inputs: [read, agglomerate, objects]\n" +
        tail;
    try {
      makePlan(parseConfig(text, "t.yaml"), registry_);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
  StageRegistry registry_;
};

TEST_F(RenderStagesConfig, AssignNeedsItsThreeInputs) {
  EXPECT_NE(errors("  - tag: assign\n    type: scene.assign\n    inputs: [read, predict]\n")
                .find("stage 'assign' (scene.assign): inputs: needs exactly one assets.objects input (got 0)"),
            std::string::npos)
      << errors("  - tag: assign\n    type: scene.assign\n    inputs: [read, predict]\n");
  EXPECT_EQ(errors("  - tag: assign\n    type: scene.assign\n    inputs: [read, predict, objects]\n"), "no error");
}

TEST_F(RenderStagesConfig, RenderCameraNeedsEyeAndTarget) {
  const std::string assign = "  - tag: assign\n    type: scene.assign\n    inputs: [read, predict, objects]\n";
  const std::string render = "  - tag: render\n    type: render.scenes\n    inputs: [read, assign, objects]\n";
  const std::string half = errors(assign + render + "    options: {eye: [0, -3, 2]}\n");
  EXPECT_NE(half.find("stage 'render' (render.scenes): options.target: eye and target go together, 3 numbers each "
                      "(got 3 and 0)"),
            std::string::npos)
      << half;
  const std::string same = errors(assign + render + "    options: {eye: [1, 1, 1], target: [1, 1, 1]}\n");
  EXPECT_NE(same.find("options.target: is the same point as eye"), std::string::npos) << same;
  const std::string format = errors(assign + render + "    options: {format: tiff}\n");
  EXPECT_NE(format.find("options.format"), std::string::npos) << format;
  EXPECT_EQ(errors(assign + render + "    options: {eye: [0, -3, 2], target: [0, 0, 0]}\n"), "no error");
  EXPECT_NE(errors("  - tag: render\n    type: render.scenes\n    inputs: [read, predict, objects]\n")
                .find("a predict.affordances stage is not an input of render.scenes"),
            std::string::npos);
}

TEST_F(RenderStagesConfig, ReportAndPairRendersInputs) {
  EXPECT_NE(errors("  - tag: report\n    type: report.figures\n    inputs: []\n")
                .find("stage 'report' (report.figures): inputs: needs at least one input"),
            std::string::npos);
  EXPECT_NE(errors("  - tag: report\n    type: report.figures\n    inputs: [read]\n")
                .find("a readers.scannet stage is not an input of report.figures"),
            std::string::npos);
  EXPECT_NE(errors("  - tag: rp\n    type: render.pairs\n    inputs: [train]\n")
                .find("stage 'rp' (render.pairs): inputs: needs exactly one assets.pairs input (got 0)"),
            std::string::npos);
  EXPECT_EQ(errors("  - tag: rp\n    type: render.pairs\n    inputs: [pairs, train]\n"
                   "  - tag: report\n    type: report.figures\n    inputs: [predict, rp]\n"),
            "no error");
}

}  // namespace
}  // namespace aff
