// Sharded runs on one output folder, on small test stages: the shared stage is done once and found
// done by the next shard, the scene stage is split, the stage that needs every scene is deferred to
// the merge, and the merge (--merge N) gives what one process gives; it refuses shards that have not
// finished or ran other options, lists failed scenes, and a run without --shard refuses to start
// beside a running shard. Temporaries are judged by their run's lock.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <thread>

#include "pipeline/engine/log.h"
#include "pipeline/engine/run_lock.h"
#include "pipeline/engine/runner.h"
#include "pipeline/engine/shards.h"
#include "pipeline/io/atomic_file.h"
#include "tests/test_util.h"

namespace aff {
namespace {
namespace fs = std::filesystem;

int sourceCount = 0;    // items written by test.source in this process
int scenesCount = 0;    // by test.scenes
int summaryCount = 0;   // by test.summary
std::string failScene;  // test.scenes fails this item

// Shared: one file that every scene reads.
class Source : public Stage {
  void declareOptions(OptionTable& o) override { o.add("value", &value_, 1, "written into the file"); }
  void process(StageContext& ctx) override {
    const std::string key = ctx.keyFor("model").u64(std::uint64_t(value_)).hex();
    if (ctx.reuse("model", key)) return;
    const fs::path out = ctx.dir() / "model.txt";
    writeFileAtomic(out, "model" + std::to_string(value_));
    ++sourceCount;
    ctx.done("model", key, {{"data", out}});
  }
  std::int64_t value_ = 1;
};

// Iterates scenes: each of its share, from the shared model.
class Scenes : public Stage {
  void declareOptions(OptionTable& o) override { o.add("items", &items_, {"a", "b", "c", "d", "e"}, "scenes"); }
  void process(StageContext& ctx) override {
    const ItemRecord& model = ctx.inputs().at(0).items.at(0);
    for (const auto& item : ctx.shardOf(items_))
      ctx.guard(item, [&] {
        const std::string key = ctx.keyFor(item).text(model.file("data")->hash).hex();
        if (ctx.reuse(item, key)) return;
        if (item == failScene) throw Error("scene " + item + " is broken");
        const fs::path out = ctx.dir() / (item + ".txt");
        writeFileAtomic(out, item + ":" + readFile(ctx.resolve(*model.file("data"))));
        ++scenesCount;
        ctx.done(item, key, {{"data", out}});
      });
  }
  std::vector<std::string> items_;
};

// Needs every scene: one file listing them all.
class Summary : public Stage {
  void declareOptions(OptionTable&) override {}
  void process(StageContext& ctx) override {
    Hasher key = ctx.keyFor("summary");
    std::string text;
    for (const auto& item : ctx.inputs().at(0).items)
      if (item.ok()) {
        key.text(item.file("data")->hash);
        text += readFile(ctx.resolve(*item.file("data"))) + "\n";
      }
    if (ctx.reuse("summary", key.hex())) return;
    const fs::path out = ctx.dir() / "summary.txt";
    writeFileAtomic(out, text);
    ++summaryCount;
    ctx.done("summary", key.hex(), {{"data", out}});
  }
};

class Shards : public ::testing::Test {
 protected:
  Shards() {
    registry_.add({"test.source", "test", false, 1, [] { return std::make_unique<Source>(); }});
    registry_.add({"test.scenes", "test", true, 1, [] { return std::make_unique<Scenes>(); }});
    registry_.add({"test.summary", "test", false, 1, [] { return std::make_unique<Summary>(); }});
    failScene.clear();
  }
  Plan plan(const std::string& out, const std::vector<ConfigOverride>& overrides = {}) {
    const std::string text = "version: 1\nrun: {output: '" + (dir_ / out).string() +
                             "'}\nstages:\n  - {tag: src, type: test.source}\n"
                             "  - {tag: scenes, type: test.scenes, inputs: [src]}\n"
                             "  - {tag: sum, type: test.summary, inputs: [scenes]}\n";
    return makePlan(parseConfig(text, "t.yaml", overrides), registry_);
  }
  int run(const std::string& out, RunOptions options, const std::vector<ConfigOverride>& overrides = {}) {
    Plan p = plan(out, overrides);
    checkRunOptions(p, options);
    sourceCount = scenesCount = summaryCount = 0;
    return runPlan(p, options);
  }
  static RunOptions shard(int i, int n) {
    RunOptions o;
    o.shard = {i, n};
    return o;
  }
  static RunOptions merge(int n) {
    RunOptions o;
    o.merge = n;
    return o;
  }
  nlohmann::json json(const std::string& file) { return nlohmann::json::parse(readFile(dir_ / file)); }
  test::TempDir dir_;
  StageRegistry registry_;
};

TEST_F(Shards, RolesFollowTheInputs) {
  const auto roles = stageRoles(plan("out"));
  EXPECT_EQ(roles.at("src"), StageRole::Shared);
  EXPECT_EQ(roles.at("scenes"), StageRole::Scenes);
  EXPECT_EQ(roles.at("sum"), StageRole::AllScenes);
}

TEST_F(Shards, SharedStageRunsOnceSceneStageSplitsAllScenesStageWaitsForTheMerge) {
  EXPECT_EQ(run("out", shard(0, 2)), kExitOk);
  EXPECT_EQ(sourceCount, 1);
  EXPECT_EQ(scenesCount, 3);  // a, c, e
  EXPECT_EQ(summaryCount, 0);
  log::Capture capture;
  EXPECT_EQ(run("out", shard(1, 2)), kExitOk);
  EXPECT_EQ(sourceCount, 0);  // found done by shard 0
  EXPECT_EQ(scenesCount, 2);  // b, d
  EXPECT_NE(capture.text().find("[src] model: unchanged, skipped"), std::string::npos) << capture.text();
  EXPECT_NE(capture.text().find("[sum] deferred to the merge: it needs every scene"), std::string::npos);
  const auto record = json("out/run-shard-1-of-2.json");
  EXPECT_EQ(record["stages"][2]["status"], "deferred");
  EXPECT_EQ(record["shard"], "1/2");
  EXPECT_TRUE(json("out/manifest.json")["stages"].contains("src"));
  EXPECT_FALSE(json("out/manifest.json")["stages"].contains("scenes"));
  EXPECT_EQ(json("out/manifest-shard-1-of-2.json")["stages"]["scenes"]["items"].size(), 2u);
  EXPECT_FALSE(fs::exists(dir_ / "out/sum/summary.txt"));
}

TEST_F(Shards, MergeGivesWhatOneProcessGivesAndRedoesNothing) {
  ASSERT_EQ(run("one", {}), kExitOk);
  for (int i = 0; i < 3; ++i) ASSERT_EQ(run("out", shard(i, 3)), kExitOk);
  EXPECT_EQ(run("out", merge(3)), kExitOk);
  EXPECT_EQ(sourceCount + scenesCount, 0);  // every shard's work is reused
  EXPECT_EQ(summaryCount, 1);
  EXPECT_EQ(readFile(dir_ / "out/sum/summary.txt"), readFile(dir_ / "one/sum/summary.txt"));
  const auto merged = json("out/run.json");
  ASSERT_EQ(merged["merged_shards"].size(), 3u);
  EXPECT_EQ(merged["merged_shards"][2]["shard"], "2/3");
  EXPECT_EQ(merged["merged_shards"][2]["exit_status"], 0);
  EXPECT_EQ(merged["stages"][1]["items"]["unchanged"], 5);
  // The one manifest describes every scene, as an unsharded run's does.
  EXPECT_EQ(json("out/manifest.json")["stages"]["scenes"], json("one/manifest.json")["stages"]["scenes"]);
  // Submitted again, nothing is redone anywhere.
  for (int i = 0; i < 3; ++i) ASSERT_EQ(run("out", shard(i, 3)), kExitOk);
  EXPECT_EQ(run("out", merge(3)), kExitOk);
  EXPECT_EQ(sourceCount + scenesCount + summaryCount, 0);
}

TEST_F(Shards, MergeRefusesShardsThatHaveNotFinishedOrRanOtherOptions) {
  ASSERT_EQ(run("out", shard(0, 3)), kExitOk);
  ASSERT_EQ(run("out", shard(2, 3), {{"stages.src.options.value", "2"}}), kExitOk);
  // A shard killed midway: its record has no exit status yet.
  ASSERT_EQ(run("out", shard(1, 3)), kExitOk);
  auto record = json("out/run-shard-1-of-3.json");
  record["exit_status"] = nullptr;
  test::writeText(dir_ / "out/run-shard-1-of-3.json", record.dump());
  log::Capture capture;
  EXPECT_EQ(run("out", merge(3)), kExitConfigError);
  const std::string out = dir_.path().string() + "/out/";
  EXPECT_NE(capture.text().find("--merge 3: not every shard is ready:\n  shard 1/3 has not finished (" + out +
                                "run-shard-1-of-3.json has no exit status: it is running, or was killed; run it "
                                "again)\n  shard 2/3 ran with other stages or options than t.yaml (" +
                                out + "run-shard-2-of-3.json); run it again with this config"),
            std::string::npos)
      << capture.text();
  EXPECT_EQ(summaryCount, 0);
  fs::remove(dir_ / "out/run-shard-1-of-3.json");
  log::Capture missing;
  EXPECT_EQ(run("out", merge(3)), kExitConfigError);
  EXPECT_NE(missing.text().find("shard 1/3 has not run (no " + out + "run-shard-1-of-3.json)"), std::string::npos);
}

TEST_F(Shards, FailedSceneIsListedAndTheMergeCoversTheRest) {
  failScene = "b";
  EXPECT_EQ(run("out", shard(0, 2)), kExitOk);
  EXPECT_EQ(run("out", shard(1, 2)), kExitItemsFailed);
  const auto shardRecord = json("out/run-shard-1-of-2.json");
  EXPECT_EQ(shardRecord["stages"][1]["failed_items"][0]["item"], "b");
  EXPECT_EQ(shardRecord["stages"][1]["failed_items"][0]["error"], "scene b is broken");
  log::Capture capture;
  EXPECT_EQ(run("out", merge(2)), kExitItemsFailed);
  EXPECT_EQ(summaryCount, 1);
  EXPECT_EQ(readFile(dir_ / "out/sum/summary.txt"), "a:model1\nc:model1\nd:model1\ne:model1\n");
  const auto merged = json("out/run.json");
  EXPECT_EQ(merged["merged_shards"][1]["failed_items"][0]["item"], "b");
  EXPECT_EQ(merged["merged_shards"][1]["exit_status"], kExitItemsFailed);
  EXPECT_EQ(merged["stages"][1]["failed_items"][0]["error"], "scene b is broken");  // tried once more
  EXPECT_NE(capture.text().find("1 item failed (listed in run.json; the rest completed):\n"), std::string::npos)
      << capture.text();
  EXPECT_NE(capture.text().find("  [scenes] b: scene b is broken"), std::string::npos);
}

TEST_F(Shards, RunWithoutShardRefusesToStartBesideARunningShard) {
  fs::create_directories(dir_ / "out");
  std::string why;
  const auto held = RunLock::acquire(dir_ / "out/.run-shard-1-of-2.lock", why);
  ASSERT_TRUE(held) << why;
  log::Capture capture;
  EXPECT_EQ(run("out", {}), kExitConfigError);
  EXPECT_NE(capture.text().find(" is in use by shard 1/2 (host "), std::string::npos) << capture.text();
  EXPECT_NE(capture.text().find("; wait for every shard to finish (the merge, --merge N, runs after them)"),
            std::string::npos);
  EXPECT_EQ(run("out", shard(0, 3)), kExitConfigError);  // another split
  EXPECT_EQ(run("out", shard(0, 2)), kExitOk);           // a sibling
}

TEST_F(Shards, SharedStagesWaitForTheRunLock) {
  fs::create_directories(dir_ / "out");
  std::string why;
  auto held = RunLock::acquire(dir_ / "out/.run.lock", why);
  ASSERT_TRUE(held) << why;
  std::thread release([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    held.reset();
  });
  log::Capture capture;
  EXPECT_EQ(run("out", shard(0, 2)), kExitOk);
  release.join();
  EXPECT_NE(
      capture.text().find("waiting for the shared stages: " + (dir_ / "out/.run.lock").string() + " is held by host "),
      std::string::npos)
      << capture.text();
  EXPECT_EQ(sourceCount, 1);
}

TEST_F(Shards, LockOfAKilledRunIsTakenOverWithAWarning) {
  test::writeText(dir_ / "out/.run.lock", "host elsewhere, pid 4242, started 2026-01-01T00:00:00Z\n");
  log::Capture capture;
  EXPECT_EQ(run("out", {}), kExitOk);
  EXPECT_NE(capture.text().find(".run.lock: took the lock over from a run that ended without releasing it (host "
                                "elsewhere, pid 4242, started 2026-01-01T00:00:00Z)"),
            std::string::npos)
      << capture.text();
}

TEST_F(Shards, TemporariesAreJudgedByTheirRunsLock) {
  ASSERT_EQ(run("out", shard(0, 2)), kExitOk);
  // Another host's shard 1/2 writing now (its lock held, its pid meaningless here), and a dead run.
  const fs::path live = dir_ / "out/scenes/.b.txt.partial-s1of2-1-0";
  const fs::path dead = dir_ / "out/scenes/.c.txt.partial-s0of2-999999-0";
  test::writeText(live, "x");
  test::writeText(dead, "x");
  std::string why;
  {
    const auto other = RunLock::acquire(dir_ / "out/.run-shard-1-of-2.lock", why);
    ASSERT_TRUE(other) << why;
    EXPECT_EQ(run("out", shard(0, 2)), kExitOk);
    EXPECT_TRUE(fs::exists(live));
    EXPECT_FALSE(fs::exists(dead));  // its own token, another pid: a killed run of this shard
  }
  EXPECT_EQ(run("out", shard(0, 2)), kExitOk);
  EXPECT_FALSE(fs::exists(live));  // shard 1/2 is gone
}

TEST_F(Shards, MergeOptionsAreChecked) {
  const Plan p = plan("out");
  RunOptions one = merge(1);
  EXPECT_THROW(checkRunOptions(p, one), ConfigError);
  RunOptions both = merge(2);
  both.shard = {0, 2};
  EXPECT_THROW(checkRunOptions(p, both), ConfigError);
}

}  // namespace
}  // namespace aff
