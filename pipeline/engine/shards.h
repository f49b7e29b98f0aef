// Sharded runs on one output folder. A shard (--shard I/N) does the shared stages (those that need no
// scene: assets, training, agglomeration) once for all, under the folder's run lock, which the other
// shards wait for and then find everything done; it does its own share of the scene stages; it
// defers the stages that need every scene (evaluation, report) to the merge (--merge N), which checks
// that every shard finished with this config, takes their records into the one manifest and runs as
// an unsharded run would, reusing what the shards wrote.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "pipeline/engine/runner.h"

namespace aff {

/// What a stage is to a sharded run.
enum class StageRole {
  Shared,     // needs no scene: done once, by the first shard to reach it, under the run lock
  Scenes,     // iterates scenes: each shard does its own share
  AllScenes,  // needs every scene's results: deferred to the merge
};

/// The role of every stage of `plan`, by tag: AllScenes if an input is; else Scenes if it iterates
/// scenes; else AllScenes if an input is Scenes; else Shared.
std::map<std::string, StageRole> stageRoles(const Plan& plan);

/// "-shard-I-of-N", or "" for an unsharded run (and the merge): the suffix of a run's manifest,
/// record, log and lock file names.
std::string shardSuffix(const Shard& shard);
/// `<runDir>/.run<suffix>.lock`.
std::filesystem::path lockPathOf(const std::filesystem::path& runDir, const Shard& shard);
/// The token of its temporaries' names: "run", or "s<I>of<N>".
std::string temporaryTokenOf(const Shard& shard);
/// The lock file of the run whose temporaries carry `token`; empty for a token that names no run.
std::filesystem::path lockPathOfToken(const std::filesystem::path& runDir, const std::string& token);

/// The shard runs on `runDir` that hold their lock now and must not run beside `self`: any shard when
/// `self` is unsharded (a run or a merge), shards of another split when it is a shard (they would
/// write the same scenes). Each as "shard I/N (host h, pid p, started t)". `self`'s own lock is never
/// probed (see run_lock.h).
std::vector<std::string> conflictingShards(const std::filesystem::path& runDir, const Shard& self);

/// One shard's run, as its record (`run-shard-I-of-N.json`) tells it, for the merged run.json.
struct ShardSummary {
  std::string shard;  // "I/N"
  std::string host, started, finished;
  double seconds = 0;
  int exitStatus = 0;
  std::vector<FailedItem> failed;
};

/// --merge N: checks that each of the N shards has finished (its record has an exit status) with the
/// stages of `plan` (same tags and keys), then copies every shard's records of the Scenes stages
/// into `manifest`, one save. Throws aff::Error listing every shard that is not ready.
std::vector<ShardSummary> importShards(const Plan& plan, const std::map<std::string, StageRole>& roles,
                                       const std::filesystem::path& runDir, int count, Manifest& manifest);

}  // namespace aff
