// The runner on small test stages: skip-if-unchanged per item, redo on changed options or inputs,
// --force, --only, failure isolation (a failed item or stage), exit statuses and run.json.
#include "pipeline/engine/runner.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "pipeline/engine/log.h"
#include "pipeline/io/atomic_file.h"
#include "tests/test_util.h"

namespace aff {
namespace {
namespace fs = std::filesystem;

int producedCount = 0;  // items written by test.produce in this process
int consumedCount = 0;  // items written by test.consume
std::string failItem;   // test.produce fails this item (a fault outside the options, so keys stay)

// Writes one file per item; fails `failItem`, and `explode` fails the whole stage.
class Produce : public Stage {
  void declareOptions(OptionTable& o) override {
    o.add("items", &items_, {"a", "b", "c"}, "item names");
    o.add("value", &value_, 1, "written into each file");
    o.add("explode", &explode_, false, "fail the stage");
    o.add("extra", &extra_, false, "also write <item>.extra");
  }
  void process(StageContext& ctx) override {
    if (explode_) throw Error("exploded on purpose");
    for (const auto& item : items_) {
      const std::string key = ctx.keyFor(item).u64(std::uint64_t(value_)).u64(extra_).hex();
      if (ctx.reuse(item, key)) continue;
      if (item == failItem) {
        ctx.fail(item, "failed on purpose");
        continue;
      }
      const fs::path out = ctx.dir() / (item + ".txt");
      writeFileAtomic(out, item + "=" + std::to_string(value_));
      ++producedCount;
      std::vector<std::pair<std::string, fs::path>> files = {{"data", out}};
      if (extra_) {
        writeFileAtomic(ctx.dir() / (item + ".extra"), "extra");
        files.emplace_back("extra", ctx.dir() / (item + ".extra"));
      }
      ctx.done(item, key, files);
    }
  }
  std::vector<std::string> items_;
  std::int64_t value_ = 1;
  bool explode_ = false;
  bool extra_ = false;
};

// Copies each upstream item's file, upper-cased; its key follows the upstream content hash.
class Consume : public Stage {
  void declareOptions(OptionTable&) override {}
  void process(StageContext& ctx) override {
    for (const auto& input : ctx.inputs())
      for (const auto& item : input.items) {
        if (!item.ok()) continue;
        const std::string key = ctx.keyFor(item.name).text(item.file("data")->hash).hex();
        if (ctx.reuse(item.name, key)) continue;
        std::string text = readFile(ctx.resolve(*item.file("data")));
        for (auto& c : text) c = char(std::toupper(static_cast<unsigned char>(c)));
        const fs::path out = ctx.dir() / (item.name + ".txt");
        writeFileAtomic(out, text);
        ++consumedCount;
        ctx.done(item.name, key, {{"data", out}});
      }
  }
};

class Runner : public ::testing::Test {
 protected:
  Runner() {
    registry_.add({"test.produce", "test", false, 1, [] { return std::make_unique<Produce>(); }});
    registry_.add({"test.consume", "test", false, 1, [] { return std::make_unique<Consume>(); }});
    producedCount = consumedCount = 0;
    failItem.clear();
  }
  int run(const std::vector<ConfigOverride>& overrides = {}, RunOptions options = {}) {
    const std::string text = "version: 1\nrun: {output: '" + dir_.path().string() +
                             "/out'}\nstages:\n  - {tag: p, type: test.produce}\n  - {tag: c, type: test.consume}\n";
    Plan plan = makePlan(parseConfig(text, "t.yaml", overrides), registry_);
    checkRunOptions(plan, options);
    producedCount = consumedCount = 0;
    return runPlan(plan, options);
  }
  nlohmann::json runJson() { return nlohmann::json::parse(readFile(dir_ / "out/run.json")); }
  test::TempDir dir_;
  StageRegistry registry_;
};

TEST_F(Runner, SecondRunSkipsEverythingUnchanged) {
  EXPECT_EQ(run(), kExitOk);
  EXPECT_EQ(producedCount, 3);
  EXPECT_EQ(consumedCount, 3);
  EXPECT_EQ(readFile(dir_ / "out/c/b.txt"), "B=1");
  log::Capture capture;
  EXPECT_EQ(run(), kExitOk);
  EXPECT_EQ(producedCount, 0);
  EXPECT_EQ(consumedCount, 0);
  EXPECT_NE(capture.text().find("[p] a: unchanged, skipped"), std::string::npos) << capture.text();
  EXPECT_NE(capture.text().find("[c] finished in"), std::string::npos);
  const auto j = runJson();
  EXPECT_EQ(j["stages"][0]["items"]["unchanged"], 3);
  EXPECT_EQ(j["stages"][1]["status"], "ok");
  EXPECT_EQ(j["exit_status"], 0);
  EXPECT_EQ(j["resolved_config"]["stages"][0]["options"]["value"], 1);
}

TEST_F(Runner, ChangedOptionRedoesTheStageAndItsDependents) {
  run();
  EXPECT_EQ(run({{"stages.p.options.value", "2"}}), kExitOk);
  EXPECT_EQ(producedCount, 3);
  EXPECT_EQ(consumedCount, 3);
  EXPECT_EQ(readFile(dir_ / "out/c/a.txt"), "A=2");
}

TEST_F(Runner, DeletedOrDamagedOutputIsRedone) {
  run();
  fs::remove(dir_ / "out/p/b.txt");
  test::writeText(dir_ / "out/c/c.txt", "damaged, longer than before");
  EXPECT_EQ(run(), kExitOk);
  EXPECT_EQ(producedCount, 1);  // b
  EXPECT_EQ(consumedCount, 1);  // c (b's content is the same, so c/b.txt is still valid)
  EXPECT_EQ(readFile(dir_ / "out/c/c.txt"), "C=1");
}

// A redone item's result replaces the previous one: a file the new result does not have is removed,
// not left beside it looking current.
TEST_F(Runner, ARedoneItemLeavesNoFileOfItsPreviousResult) {
  EXPECT_EQ(run({{"stages.p.options.extra", "true"}}), kExitOk);
  ASSERT_TRUE(fs::exists(dir_ / "out/p/a.extra"));
  log::Capture capture;
  EXPECT_EQ(run(), kExitOk);
  EXPECT_EQ(producedCount, 3);
  EXPECT_FALSE(fs::exists(dir_ / "out/p/a.extra"));
  EXPECT_TRUE(fs::exists(dir_ / "out/p/a.txt"));
  EXPECT_NE(capture.text().find("[p] a: removed p/a.extra, which its new result does not have"), std::string::npos)
      << capture.text();
}

TEST_F(Runner, ForceRedoesAllOrOneStage) {
  run();
  RunOptions one;
  one.force = {"c"};
  EXPECT_EQ(run({}, one), kExitOk);
  EXPECT_EQ(producedCount, 0);
  EXPECT_EQ(consumedCount, 3);
  RunOptions all;
  all.forceAll = true;
  EXPECT_EQ(run({}, all), kExitOk);
  EXPECT_EQ(producedCount, 3);
}

TEST_F(Runner, OnlyRunsTheSelectedStageOnRecordedInputs) {
  RunOptions only;
  only.only = {"c"};
  EXPECT_EQ(run({}, only), kExitConfigError);  // p has never run
  run();
  fs::remove(dir_ / "out/c/a.txt");
  EXPECT_EQ(run({{"stages.p.options.value", "5"}}, only), kExitOk);
  EXPECT_EQ(producedCount, 0);  // p is not rerun, although its options changed
  EXPECT_EQ(consumedCount, 1);
  RunOptions unknown;
  unknown.only = {"x"};
  EXPECT_THROW(run({}, unknown), ConfigError);
}

TEST_F(Runner, OneFailedItemDoesNotStopTheOthers) {
  failItem = "b";
  EXPECT_EQ(run(), kExitItemsFailed);
  EXPECT_TRUE(fs::exists(dir_ / "out/c/a.txt"));
  EXPECT_TRUE(fs::exists(dir_ / "out/c/c.txt"));
  EXPECT_FALSE(fs::exists(dir_ / "out/c/b.txt"));
  const auto j = runJson();
  EXPECT_EQ(j["stages"][0]["status"], "partial");
  EXPECT_EQ(j["stages"][0]["items"]["failed"], 1);
  EXPECT_EQ(j["exit_status"], kExitItemsFailed);
  // The failure is retried next time; the good items are reused.
  failItem.clear();
  EXPECT_EQ(run(), kExitOk);
  EXPECT_EQ(producedCount, 1);
}

TEST_F(Runner, FailedStageSkipsItsDependents) {
  EXPECT_EQ(run({{"stages.p.options.explode", "true"}}), kExitStageFailed);
  const auto j = runJson();
  EXPECT_EQ(j["stages"][0]["status"], "failed");
  EXPECT_EQ(j["stages"][0]["error"], "stage 'p': exploded on purpose");
  EXPECT_EQ(j["stages"][1]["status"], "skipped");
}

TEST_F(Runner, ShardsKeepTheirOwnRecord) {
  RunOptions shard;
  shard.shard = {1, 2};
  EXPECT_EQ(run({}, shard), kExitOk);
  EXPECT_TRUE(fs::exists(dir_ / "out/run-shard-1-of-2.json"));
  EXPECT_TRUE(fs::exists(dir_ / "out/manifest.json"));  // p and c need no scene: shared, recorded once
  RunOptions bad;
  bad.shard = {2, 2};
  EXPECT_THROW(run({}, bad), ConfigError);
}

TEST_F(Runner, CorruptManifestIsIgnoredWithAWarning) {
  run();
  test::writeText(dir_ / "out/manifest.json", "{ not json");
  log::Capture capture;
  EXPECT_EQ(run(), kExitOk);
  EXPECT_EQ(producedCount, 3);
  EXPECT_NE(capture.text().find("ignoring an unreadable manifest"), std::string::npos);
}

TEST_F(Runner, DryRunPlanListsResolvedOptions) {
  const std::string text =
      "version: 1\nstages:\n  - {tag: p, type: test.produce, options: {value: 4}}\n  - {tag: c, type: test.consume}\n";
  const Plan plan = makePlan(parseConfig(text, "t.yaml"), registry_);
  const std::string d = describePlan(plan);
  EXPECT_NE(d.find("  1. p (test.produce)\n"), std::string::npos) << d;
  EXPECT_NE(d.find("       value = 4\n"), std::string::npos) << d;
  EXPECT_NE(d.find("       explode = false  (default)\n"), std::string::npos) << d;
  EXPECT_NE(d.find("  2. c (test.consume) <- p\n"), std::string::npos) << d;
}

}  // namespace
}  // namespace aff
