// Planning and running a pipeline. plan() turns a loaded config into stage instances in dependency
// order, with every option parsed and checked (all errors at once, before any stage runs). run()
// executes the plan: per stage its folder, skip-if-unchanged through the manifest, failure isolation
// (a failed stage skips only its dependents), and `run.json` with the resolved config, library
// versions, git revision and timings.
#pragma once

#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/engine/config.h"
#include "pipeline/engine/registry.h"

namespace aff {

struct PlannedStage {
  std::unique_ptr<Stage> stage;
  const StageInfo* info = nullptr;
  std::vector<std::string> inputs;  // upstream tags
  std::string stageKey;             // hash of type, resolved options and seed
};

struct Plan {
  PipelineConfig config;
  std::vector<PlannedStage> stages;  // dependency order, ties in config order
  const PlannedStage* find(const std::string& tag) const;
};

/// Checks stage types and options against the registry. Throws ConfigError with every problem,
/// those found while loading (config.problems) first.
Plan makePlan(PipelineConfig config, const StageRegistry& registry);

/// The plan as text for --dry-run: order, inputs, resolved options (given ones marked).
std::string describePlan(const Plan& plan);

/// An item that failed, for run.json and the end-of-run summary.
struct FailedItem {
  std::string stage, item, error;
};

struct RunOptions {
  std::set<std::string> only;   // run only these tags (others' results are read from the manifest)
  bool forceAll = false;        // redo everything
  std::set<std::string> force;  // redo these tags
  int threads = -1;             // -1: from the config
  Shard shard;
  int merge = 0;            // --merge N (N >= 2): take the N shards' records of the scene stages, then run unsharded
  std::string commandLine;  // recorded in run.json
  std::vector<std::pair<std::string, std::string>> libraries;  // name, version; recorded in run.json
  std::string gitRevision = "unknown";
};

/// Exit statuses of run_pipeline.
enum ExitStatus : int {
  kExitOk = 0,
  kExitConfigError = 1,  // nothing ran
  kExitItemsFailed = 2,  // some items (scenes) failed, the rest completed
  kExitStageFailed = 3,  // a stage failed; its dependents were skipped
};

/// Checks `options` against the plan (unknown tags in --only / --force). Throws ConfigError.
void checkRunOptions(const Plan& plan, const RunOptions& options);

/// Runs the plan; returns an ExitStatus.
int runPlan(Plan& plan, const RunOptions& options);

}  // namespace aff
