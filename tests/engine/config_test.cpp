// Every class of config error, with its exact message: each names the stage tag, the key path, the
// bad value, what is allowed and file:line:col. All errors of a config are reported together.
#include "pipeline/engine/config.h"

#include <gtest/gtest.h>

#include "pipeline/engine/runner.h"
#include "stages/builtin.h"

namespace aff {
namespace {

// Loads and plans `text` as "c.yaml"; returns the error text, or "" if it is valid.
std::string errorsOf(const std::string& text, const std::vector<ConfigOverride>& overrides = {}) {
  StageRegistry registry;
  registerBuiltinStages(registry);
  try {
    makePlan(parseConfig(text, "c.yaml", overrides), registry);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const char* kValid =
    "version: 1\n"
    "run:\n"
    "  output: out/x\n"
    "  seed: 3\n"
    "stages:\n"
    "  - tag: read\n"
    "    type: readers.scannet\n"
    "    options:\n"
    "      root: data/scans\n"
    "      voxel_size: 0.02\n";

TEST(Config, ValidConfigLoads) {
  EXPECT_EQ(errorsOf(kValid), "");
  const PipelineConfig c = parseConfig(kValid, "c.yaml");
  EXPECT_EQ(c.run.output, "out/x");
  EXPECT_EQ(c.run.seed, 3u);
  EXPECT_EQ(c.run.threads, 0);
  ASSERT_EQ(c.stages.size(), 1u);
  EXPECT_EQ(c.stages[0].tag, "read");
  EXPECT_TRUE(c.stages[0].inputs.empty());
}

TEST(Config, UnknownKeysAtEveryLevel) {
  EXPECT_EQ(errorsOf("version: 1\nrunn: {}\nstages:\n  - {tag: a, type: synthesize.scenes}\n"),
            "c.yaml:2:1: error: runn: unknown key 'runn' (allowed: version, run, stages); did you mean 'run'?");
  EXPECT_EQ(errorsOf("version: 1\nrun:\n  sed: 1\nstages:\n  - {tag: a, type: synthesize.scenes}\n"),
            "c.yaml:3:3: error: run.sed: unknown key 'sed' (allowed: output, seed, threads); did you mean 'seed'?");
  EXPECT_EQ(errorsOf("version: 1\nstages:\n  - tag: a\n    type: synthesize.scenes\n    option: {}\n"),
            "c.yaml:5:5: error: stage 'a': option: unknown key 'option' (allowed: tag, type, inputs, options); did you "
            "mean 'options'?");
  EXPECT_EQ(errorsOf("version: 1\nstages:\n  - tag: read\n    type: readers.scannet\n    options:\n      root: r\n"
                     "      voxel: 0.1\n"),
            "c.yaml:7:7: error: stage 'read' (readers.scannet): options.voxel: unknown option 'voxel' (allowed: root, "
            "scenes, mesh, align, voxel_size, max_extent, max_mesh_mb, max_points); did you mean 'voxel_size'?");
}

TEST(Config, WrongTypes) {
  EXPECT_EQ(
      errorsOf("version: 1\nstages:\n  - tag: read\n    type: readers.scannet\n    options:\n      root: r\n"
               "      voxel_size: fine\n"),
      "c.yaml:7:19: error: stage 'read' (readers.scannet): options.voxel_size: 'fine' is not a number (allowed: a "
      "number >= 0.0001 and <= 1)");
  EXPECT_EQ(
      errorsOf("version: 1\nstages:\n  - tag: read\n    type: readers.scannet\n    options:\n      root: r\n"
               "      align: maybe\n"),
      "c.yaml:7:14: error: stage 'read' (readers.scannet): options.align: 'maybe' is not a boolean (allowed: true or "
      "false)");
  EXPECT_EQ(
      errorsOf("version: 1\nstages:\n  - tag: read\n    type: readers.scannet\n    options:\n      root: [a, b]\n"),
      "c.yaml:6:13: error: stage 'read' (readers.scannet): options.root: [a, b] is a list, not a string (allowed: a "
      "string)");
  EXPECT_EQ(errorsOf("version: 1\nstages:\n  - tag: s\n    type: synthesize.scenes\n    options: {count: 2.5}\n"),
            "c.yaml:5:22: error: stage 's' (synthesize.scenes): options.count: '2.5' is not an integer (allowed: an "
            "integer >= 1 and <= 1000)");
  EXPECT_EQ(errorsOf("version: 1\nstages: {tag: a}\n"),
            "c.yaml:2:9: error: stages: {tag: a} is not allowed (allowed: a non-empty list of stages)");
  EXPECT_EQ(
      errorsOf("version: 1\nrun: {threads: many}\nstages:\n  - {tag: a, type: synthesize.scenes}\n"),
      "c.yaml:2:16: error: run.threads: many is not allowed (allowed: an integer >= 0 and <= 4096; 0 = all cores)");
}

TEST(Config, OutOfRangeAndNotAllowedValues) {
  EXPECT_EQ(errorsOf("version: 1\nstages:\n  - tag: read\n    type: readers.scannet\n    options:\n      root: r\n"
                     "      voxel_size: -0.01\n"),
            "c.yaml:7:19: error: stage 'read' (readers.scannet): options.voxel_size: -0.01 is out of range (allowed: a "
            "number >= 0.0001 and <= 1)");
  EXPECT_EQ(
      errorsOf("version: 1\nstages:\n  - tag: read\n    type: readers.scannet\n    options:\n      root: r\n"
               "      mesh: cleen\n"),
      "c.yaml:7:13: error: stage 'read' (readers.scannet): options.mesh: 'cleen' is not allowed (allowed: one of: "
      "clean_2, clean); did you mean 'clean'?");
  EXPECT_EQ(errorsOf("version: 1\nrun: {seed: -4}\nstages:\n  - {tag: a, type: synthesize.scenes}\n"),
            "c.yaml:2:13: error: run.seed: -4 is not allowed (allowed: an integer >= 0)");
  EXPECT_EQ(errorsOf("version: 2\nstages:\n  - {tag: a, type: synthesize.scenes}\n"),
            "c.yaml:1:10: error: version: 2 is not supported (allowed: 1)");
  EXPECT_EQ(errorsOf("stages:\n  - {tag: a, type: synthesize.scenes}\n"),
            "c.yaml:1:1: error: version: required key is missing (allowed: 1)");
}

TEST(Config, StageChecksNameBothValues) {
  EXPECT_EQ(errorsOf("version: 1\nstages:\n  - tag: read\n    type: readers.scannet\n"),
            "c.yaml:3:5: error: stage 'read' (readers.scannet): options.root: required when the stage has no input "
            "(allowed: a folder holding ScanNet scene folders; on the command line: --set "
            "stages.read.options.root=FOLDER)");
  EXPECT_EQ(
      errorsOf("version: 1\nstages:\n  - tag: s\n    type: synthesize.scenes\n    options:\n      first_id: 9990\n"
               "      count: 20\n"),
      "c.yaml:7:14: error: stage 's' (synthesize.scenes): options.count: 20 scenes from first_id 9990 go past "
      "scene9999 (allowed: first_id + count - 1 <= 9999)");
}

// A 30,000-character tag once crashed the check (a regular expression's recursion); it is named by
// its start and its length, as every long value in a message is.
TEST(Config, LongValuesAreNamedByTheirStartAndLength) {
  const std::string tag(30000, 'a');
  EXPECT_EQ(errorsOf("version: 1\nstages:\n  - tag: " + tag + "\n    type: synthesize.scenes\n"),
            "c.yaml:3:10: error: stages[0]: tag: " + std::string(60, 'a') +
                "... (30000 characters) is not allowed (allowed: a name of letters, digits, '_' and '-', at most 100 "
                "characters, used as a folder name)");
  EXPECT_EQ(errorsOf("version: 1\nstages:\n  - tag: " + std::string(100, 'b') + "\n    type: synthesize.scenes\n"), "");
}

TEST(Config, UnknownStageType) {
  // The allowed types are the registry's, so adding a stage type changes no test here.
  StageRegistry registry;
  registerBuiltinStages(registry);
  EXPECT_EQ(errorsOf("version: 1\nstages:\n  - tag: read\n    type: readers.scanet\n    options: {root: r}\n"),
            "c.yaml:4:11: error: stage 'read': type: 'readers.scanet' is not a stage type (allowed: " +
                joinList(registry.names()) + "); did you mean 'readers.scannet'?");
  EXPECT_NE(joinList(registry.names()).find("readers.scannet, render.audit, render.pairs"),
            std::string::npos);  // sorted
}

TEST(Config, DuplicateAndUndefinedTagsAndCycles) {
  EXPECT_EQ(
      errorsOf("version: 1\nstages:\n  - {tag: a, type: synthesize.scenes}\n  - {tag: a, type: synthesize.scenes, "
               "inputs: []}\n"),
      "c.yaml:4:11: error: stage 'a': tag: 'a' is already used by the stage at c.yaml:3:11 (allowed: a tag used once)");
  EXPECT_EQ(errorsOf("version: 1\nstages:\n  - {tag: scenes, type: synthesize.scenes}\n"
                     "  - {tag: read, type: readers.scannet, inputs: [scene]}\n"),
            "c.yaml:4:49: error: stage 'read': inputs: 'scene' is not a stage tag (allowed: scenes); did you mean "
            "'scenes'?");
  EXPECT_EQ(
      errorsOf("version: 1\nstages:\n  - {tag: a, type: synthesize.scenes, inputs: b}\n"
               "  - {tag: b, type: synthesize.scenes, inputs: a}\n"),
      "c.yaml:3:47: error: stage 'a': inputs: the stages form a cycle: a <- b <- a (allowed: inputs that lead back to "
      "no stage itself)\n"
      "c.yaml:3:5: error: stage 'a' (synthesize.scenes): inputs: a synthesize.scenes stage is not an input of "
      "synthesize.scenes (allowed: none, or an assets.objects stage to furnish the rooms with library objects)\n"
      "c.yaml:4:5: error: stage 'b' (synthesize.scenes): inputs: a synthesize.scenes stage is not an input of "
      "synthesize.scenes (allowed: none, or an assets.objects stage to furnish the rooms with library objects)");
}

TEST(Config, ReportsEveryErrorAtOnce) {
  const std::string e = errorsOf(
      "version: 1\nrun: {sed: 1}\nstages:\n  - tag: read\n    type: readers.scannet\n    options: {root: r, "
      "voxel_size: 0,"
      " mesh: high}\n");
  EXPECT_EQ(
      e,
      "c.yaml:2:7: error: run.sed: unknown key 'sed' (allowed: output, seed, threads); did you mean 'seed'?\n"
      "c.yaml:6:36: error: stage 'read' (readers.scannet): options.voxel_size: 0 is out of range (allowed: a number "
      ">= 0.0001 and <= 1)\n"
      "c.yaml:6:45: error: stage 'read' (readers.scannet): options.mesh: 'high' is not allowed (allowed: one of: "
      "clean_2, clean)");
}

TEST(Config, YamlSyntaxAndDuplicateKeys) {
  EXPECT_EQ(errorsOf("version: 1\nstages: [\n"), "c.yaml:3:1: error: invalid YAML: end of sequence flow not found");
  EXPECT_EQ(errorsOf("version: 1\nversion: 1\nstages:\n  - {tag: a, type: synthesize.scenes}\n"),
            "c.yaml:2:1: error: key 'version' appears twice in the same map (first at c.yaml:1:1)");
}

TEST(Config, OverridesReplaceValuesAndNameThemselves) {
  const PipelineConfig c =
      parseConfig(kValid, "c.yaml", {{"stages.read.options.voxel_size", "0.05"}, {"run.seed", "9"}});
  EXPECT_EQ(c.run.seed, 9u);
  EXPECT_EQ(c.stages[0].options.find("voxel_size")->node.scalar, "0.05");
  EXPECT_EQ(
      errorsOf(kValid, {{"stages.read.options.voxel_size", "2"}}),
      "--set stages.read.options.voxel_size: error: stage 'read' (readers.scannet): options.voxel_size: 2 is out of "
      "range (allowed: a number >= 0.0001 and <= 1)");
  EXPECT_EQ(errorsOf(kValid, {{"stages.reed.options.voxel_size", "2"}}),
            "--set stages.reed.options.voxel_size: error: no stage has tag 'reed' (allowed: read)");
  EXPECT_EQ(errorsOf(kValid, {{"stages.read.voxel_size", "2"}}),
            "--set stages.read.voxel_size: error: cannot override 'stages.read.voxel_size' (allowed: "
            "stages.TAG.options.KEY, stages.TAG.inputs or run.KEY)");
  EXPECT_THROW(parseOverride("novalue"), Error);
  EXPECT_EQ(parseOverride("a.b=c=d").value, "c=d");
}

TEST(Config, InputsDefaultToThePreviousStage) {
  const PipelineConfig c = parseConfig(
      "version: 1\nstages:\n  - {tag: s, type: synthesize.scenes}\n  - {tag: r, type: readers.scannet}\n"
      "  - {tag: r2, type: readers.scannet, inputs: [s]}\n  - {tag: r3, type: readers.scannet, options: {root: x}, "
      "inputs: []}\n",
      "c.yaml");
  EXPECT_EQ(c.stages[1].inputs, std::vector<std::string>{"s"});
  EXPECT_EQ(c.stages[2].inputs, std::vector<std::string>{"s"});
  EXPECT_TRUE(c.stages[3].inputs.empty());
}

}  // namespace
}  // namespace aff
