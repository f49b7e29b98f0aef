#include "pipeline/engine/runner.h"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <map>
#include <sstream>

#include "pipeline/engine/log.h"
#include "pipeline/engine/run_lock.h"
#include "pipeline/engine/shards.h"
#include "pipeline/io/atomic_file.h"

namespace aff {
namespace fs = std::filesystem;
using nlohmann::json;

const PlannedStage* Plan::find(const std::string& tag) const {
  for (const auto& s : stages)
    if (s.stage->tag() == tag) return &s;
  return nullptr;
}

Plan makePlan(PipelineConfig config, const StageRegistry& registry) {
  Diagnostics diag;
  diag.append(config.problems);
  std::map<std::string, std::string> typeOf;
  for (const auto& e : config.stages) typeOf[e.tag] = e.type;
  std::vector<PlannedStage> planned;
  for (const auto& entry : config.stages) {
    if (entry.tag.empty() || entry.type.empty()) continue;  // already reported
    const StageInfo* info = registry.find(entry.type);
    if (!info) {
      const std::string near = closestMatch(entry.type, registry.names());
      diag.error(entry.typeLoc, "stage '" + entry.tag + "': type: '" + entry.type +
                                    "' is not a stage type (allowed: " + joinList(registry.names()) + ")" +
                                    (near.empty() ? "" : "; did you mean '" + near + "'?"));
      continue;
    }
    PlannedStage p;
    p.info = info;
    p.inputs = entry.inputs;
    p.stage = info->create();
    p.stage->bind(entry.tag, entry.type);
    p.stage->declare();
    const std::size_t before = diag.size();
    p.stage->options().apply(entry.options, entry.optionsLoc, p.stage->context(), diag);
    const bool inputsKnown = std::all_of(entry.inputs.begin(), entry.inputs.end(),
                                         [&](const std::string& t) { return typeOf.count(t) > 0; });
    // Cross-option checks only make sense once the options and inputs themselves are valid.
    if (diag.size() == before && inputsKnown) {
      std::vector<std::string> inputTypes;
      for (const auto& t : entry.inputs) inputTypes.push_back(typeOf[t]);
      const std::string context = p.stage->context();
      StageCheck check(context, p.stage->options(), entry.loc, inputTypes, diag);
      p.stage->check(check);
    }
    p.stageKey = Hasher()
                     .text(info->type)
                     .u64(std::uint64_t(info->version))
                     .text(p.stage->options().keyJson())
                     .u64(config.run.seed)
                     .hex();
    planned.push_back(std::move(p));
  }
  diag.throwIfAny();

  // Kahn's algorithm; among ready stages the earliest in the config goes first.
  Plan plan;
  std::vector<bool> placed(planned.size(), false);
  std::set<std::string> done;
  while (plan.stages.size() < planned.size()) {
    bool progressed = false;
    for (std::size_t i = 0; i < planned.size(); ++i) {
      if (placed[i]) continue;
      bool ready = true;
      for (const auto& in : planned[i].inputs) ready = ready && done.count(in);
      if (!ready) continue;
      placed[i] = true;
      done.insert(planned[i].stage->tag());
      plan.stages.push_back(std::move(planned[i]));
      progressed = true;
      break;
    }
    if (!progressed) throw Error("internal error: stage graph has a cycle that the config checks missed");
  }
  plan.config = std::move(config);
  return plan;
}

std::string describePlan(const Plan& plan) {
  std::ostringstream out;
  const auto& run = plan.config.run;
  out << "Plan for " << plan.config.file << ": output " << run.output << ", seed " << run.seed << ", threads "
      << run.threads << (run.threads == 0 ? " (all cores)" : "") << "\n";
  int n = 0;
  for (const auto& p : plan.stages) {
    out << "  " << ++n << ". " << p.stage->tag() << " (" << p.stage->type() << ")";
    if (!p.inputs.empty()) out << " <- " << joinList(p.inputs);
    out << "\n";
    for (const auto& spec : p.stage->options().specs())
      out << "       " << spec.name() << " = " << spec.valueJson()
          << (p.stage->options().given(spec.name()) ? "" : "  (default)") << "\n";
  }
  return out.str();
}

void checkRunOptions(const Plan& plan, const RunOptions& options) {
  Diagnostics diag;
  std::vector<std::string> tags;
  for (const auto& s : plan.stages) tags.push_back(s.stage->tag());
  auto check = [&](const std::set<std::string>& set, const std::string& flag) {
    for (const auto& t : set)
      if (!plan.find(t)) {
        const std::string near = closestMatch(t, tags);
        diag.error({flag, 0, 0}, "'" + t + "' is not a stage tag (allowed: " + joinList(tags) + ")" +
                                     (near.empty() ? "" : "; did you mean '" + near + "'?"));
      }
  };
  check(options.only, "--only");
  check(options.force, "--force");
  if (options.shard.count < 1 || options.shard.index < 0 || options.shard.index >= options.shard.count)
    diag.error({"--shard", 0, 0}, std::to_string(options.shard.index) + "/" + std::to_string(options.shard.count) +
                                      " is not allowed (allowed: I/N with N >= 1 and 0 <= I < N)");
  if (options.merge != 0 && options.merge < 2)
    diag.error({"--merge", 0, 0},
               std::to_string(options.merge) + " is not allowed (allowed: N >= 2, the N of the shards' --shard I/N)");
  if (options.merge != 0 && options.shard.count > 1)
    diag.error({"--merge", 0, 0},
               "cannot be combined with --shard " + options.shard.str() + " (the merge runs once, after every shard)");
  if (options.merge != 0 && !options.only.empty())
    diag.error({"--merge", 0, 0}, "cannot be combined with --only (the merge runs every stage)");
  diag.throwIfAny();
}

namespace {

std::string isoNow() {
  const std::time_t t = std::time(nullptr);
  char out[32];
  std::strftime(out, sizeof out, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return out;
}

std::string hostName() {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  return host;
}

json resolvedConfig(const Plan& plan) {
  json stages = json::array();
  for (const auto& p : plan.stages)
    stages.push_back({{"tag", p.stage->tag()},
                      {"type", p.stage->type()},
                      {"inputs", p.inputs},
                      {"options", json::parse(p.stage->options().resolvedJson())}});
  const auto& run = plan.config.run;
  return {{"version", 1},
          {"run", {{"output", run.output}, {"seed", run.seed}, {"threads", run.threads}}},
          {"stages", stages}};
}

struct StageOutcome {
  std::string status = "not run";  // ok, partial, failed, skipped, deferred, not run, from manifest
  double seconds = 0;
  std::size_t done = 0, reused = 0, failed = 0;
  std::string error;
  std::vector<FailedItem> failedItems;
};

// What the run carries from stage to stage.
struct RunState {
  fs::path runDir;
  std::set<fs::path> heldLocks;  // by this process: never probed (run_lock.h)
  int workers = 1;
  std::map<std::string, StageResult> results;  // of the stages that did not fail
  std::map<std::string, StageOutcome> outcomes;
  int exitStatus = kExitOk;
};

// --only: every input outside the selection must already have results, and they must still be the
// bytes that were recorded (a normal run would redo an input that changed; --only would build on
// the change and record it under the input's old hash). An error message, or empty.
std::string onlyInputsProblem(const Plan& plan, const RunOptions& options,
                              const std::function<const Manifest&(const std::string& tag)>& manifestOf) {
  for (const auto& tag : options.only)
    for (const auto& input : plan.find(tag)->inputs) {
      if (options.only.count(input)) continue;
      const Manifest& manifest = manifestOf(input);
      const auto recorded = manifest.stage(input);
      if (!recorded)
        return "--only " + tag + ": its input '" + input + "' has no results in " + manifest.path().string() +
               "; run the pipeline without --only first";
      for (const auto& item : recorded->items) {
        if (!item.ok()) continue;
        const Intactness intact = checkIntact(item, manifest.path().parent_path());
        if (!intact.intact)
          return "--only " + tag + ": its input '" + input + "' is not what was recorded: " + intact.what +
                 "; run without --only (or with --only " + input + ") to redo it";
      }
    }
  return {};
}

// Whether the writer of a temporary may still be writing it: this process; another run while its
// lock is held (a lock this process holds is not probed: nobody else can be writing under it).
bool writerAlive(const RunState& state, const TemporaryOwner& owner) {
  if (owner.token.empty()) return writerProcessRuns(owner);
  const fs::path lock = lockPathOfToken(state.runDir, owner.token);
  if (lock.empty()) return true;  // not a name this program writes: leave it
  if (state.heldLocks.count(lock)) return owner.pid == ::getpid();
  return RunLock::holder(lock).has_value();
}

// Runs one planned stage on its inputs' results, or takes its recorded results under --only, or
// skips it when an input failed; records its outcome and, unless it failed, its result.
void runStage(const Plan& plan, PlannedStage& p, const RunOptions& options, Manifest& manifest, RunState& state) {
  Stage& stage = *p.stage;
  StageOutcome& outcome = state.outcomes[stage.tag()];
  if (!options.only.empty() && !options.only.count(stage.tag())) {
    if (auto old = manifest.stage(stage.tag())) {
      state.results[stage.tag()] = *old;
      outcome.status = "from manifest";
    }
    return;
  }
  std::vector<StageResult> inputs;
  for (const auto& in : p.inputs) {
    auto it = state.results.find(in);
    if (it == state.results.end()) {
      outcome.status = "skipped";
      outcome.error = "input '" + in + "' failed";
      log::warn("[" + stage.tag() + "] skipped: its input '" + in + "' failed");
      return;
    }
    inputs.push_back(it->second);
  }
  StageContext::Settings settings;
  settings.tag = stage.tag();
  settings.type = stage.type();
  settings.runDir = state.runDir;
  settings.seed = plan.config.run.seed;
  settings.threads = state.workers;
  settings.shard = options.shard;
  settings.force = options.forceAll || options.force.count(stage.tag());
  settings.stageKey = p.stageKey;
  settings.inputs = std::move(inputs);
  for (const auto& in : p.inputs) settings.inputsSharded |= plan.find(in)->info->iteratesScenes;
  StageContext ctx(std::move(settings), manifest);
  std::error_code ec;
  fs::create_directories(ctx.dir(), ec);
  if (const int stale =
          removeStaleTemporaries(ctx.dir(), [&](const TemporaryOwner& owner) { return writerAlive(state, owner); }))
    log::info("[" + stage.tag() + "] removed " + std::to_string(stale) +
              (stale == 1 ? " temporary file" : " temporary files") + " left by an interrupted run");
  log::info("[" + stage.tag() + "] " + stage.type() + " starting");
  const auto t0 = std::chrono::steady_clock::now();
  bool ok = true;
  try {
    stage.execute(ctx);
  } catch (const Error& e) {
    ok = false;
    outcome.error = e.what();
  } catch (const std::exception& e) {
    ok = false;
    outcome.error = std::string("stage '") + stage.tag() + "': internal error: " + e.what();
  }
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  outcome.done = ctx.countWith(ItemStatus::Done);
  outcome.reused = ctx.countWith(ItemStatus::Reused);
  outcome.failed = ctx.countWith(ItemStatus::Failed);
  for (const auto& item : ctx.items())
    if (!item.ok()) outcome.failedItems.push_back({stage.tag(), item.name, item.message});
  char summary[200];
  std::snprintf(summary, sizeof summary, "%.2f s: %zu done, %zu unchanged, %zu failed", outcome.seconds, outcome.done,
                outcome.reused, outcome.failed);
  if (!ok) {
    outcome.status = "failed";
    log::error(outcome.error);
    log::error("[" + stage.tag() + "] failed after " + summary);
    state.exitStatus = kExitStageFailed;
    return;
  }
  StageResult result;
  result.tag = stage.tag();
  result.type = stage.type();
  result.dir = ctx.dir();
  result.items = ctx.items();
  std::vector<std::string> names;
  for (const auto& i : result.items) names.push_back(i.name);
  manifest.retainItems(stage.tag(), names);
  outcome.status = outcome.failed ? "partial" : "ok";
  if (outcome.failed && state.exitStatus == kExitOk) state.exitStatus = kExitItemsFailed;
  (outcome.failed ? log::warn : log::info)("[" + stage.tag() + "] finished in " + summary);
  state.results[stage.tag()] = std::move(result);
}

// run.json: the resolved config, the versions, the git revision and every stage's outcome.
json runRecord(const Plan& plan, const RunOptions& options, const RunState& state, const std::string& startedIso,
               double seconds, const std::vector<ShardSummary>& shards) {
  json stages = json::array();
  for (const auto& p : plan.stages) {
    const auto it = state.outcomes.find(p.stage->tag());
    const StageOutcome o = it == state.outcomes.end() ? StageOutcome{} : it->second;
    json failed = json::array();
    for (const auto& f : o.failedItems) failed.push_back({{"item", f.item}, {"error", f.error}});
    json s = {{"tag", p.stage->tag()}, {"type", p.stage->type()},
              {"key", p.stageKey},     {"status", o.status},
              {"seconds", o.seconds},  {"items", {{"done", o.done}, {"unchanged", o.reused}, {"failed", o.failed}}}};
    if (!o.error.empty()) s["error"] = o.error;
    if (!failed.empty()) s["failed_items"] = failed;
    stages.push_back(s);
  }
  json libraries = json::object();
  for (const auto& [name, version] : options.libraries) libraries[name] = version;
  json record = {{"config_file", plan.config.file},
                 {"command", options.commandLine},
                 {"git_revision", options.gitRevision},
                 {"host", hostName()},
                 {"started", startedIso},
                 {"finished", isoNow()},
                 {"seconds", seconds},
                 {"threads", state.workers},
                 {"shard", options.shard.str()},
                 {"resolved_config", resolvedConfig(plan)},
                 {"libraries", libraries},
                 {"stages", stages},
                 {"exit_status", state.exitStatus}};
  if (options.merge > 0) {
    json list = json::array();
    for (const auto& sh : shards) {
      json failed = json::array();
      for (const auto& f : sh.failed) failed.push_back({{"stage", f.stage}, {"item", f.item}, {"error", f.error}});
      list.push_back({{"shard", sh.shard},
                      {"host", sh.host},
                      {"started", sh.started},
                      {"finished", sh.finished},
                      {"seconds", sh.seconds},
                      {"exit_status", sh.exitStatus},
                      {"failed_items", failed}});
    }
    record["merged_shards"] = list;
  }
  return record;
}

}  // namespace

int runPlan(Plan& plan, const RunOptions& options) {
  const auto& run = plan.config.run;
  const int threads = options.threads >= 0 ? options.threads : run.threads;
  RunState state;
  state.workers = threads > 0 ? threads : tbb::info::default_concurrency();
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(state.workers));
  state.runDir = run.output;
  std::error_code ec;
  fs::create_directories(state.runDir, ec);
  if (ec) {
    log::error(state.runDir.string() + ": cannot create the output folder: " + ec.message());
    return kExitStageFailed;
  }
  const bool sharded = options.shard.count > 1;
  const auto roles = stageRoles(plan);
  const std::string suffix = shardSuffix(options.shard);
  // Before anything is written there: a second run on this folder (and shard) stops here.
  std::string busy;
  const fs::path ownLock = lockPathOf(state.runDir, options.shard);
  const auto lock = RunLock::acquire(ownLock, busy);
  if (!lock) {
    log::error(busy);
    return kExitConfigError;
  }
  state.heldLocks.insert(ownLock);
  if (const auto others = conflictingShards(state.runDir, options.shard); !others.empty()) {
    log::error(state.runDir.string() + " is in use by " + joinList(others) +
               (sharded ? ", a split into another number of shards; wait for it to finish, or merge it first"
                        : "; wait for every shard to finish (the merge, --merge N, runs after them)"));
    return kExitConfigError;
  }
  setTemporaryToken(temporaryTokenOf(options.shard));
  try {
    log::openFile((state.runDir / ("run" + suffix + ".log")).string());
  } catch (const Error& e) {
    log::error(e.what());
    return kExitStageFailed;
  }
  // The run folder's own temporaries (a manifest or run.json being written when a run was killed);
  // the stages' folders are cleaned as each stage starts.
  if (const int stale = removeStaleTemporaries(
          state.runDir, [&](const TemporaryOwner& owner) { return writerAlive(state, owner); }, false))
    log::info("removed " + std::to_string(stale) + (stale == 1 ? " temporary file" : " temporary files") + " left in " +
              state.runDir.string() + " by an interrupted run");
  auto tookOver = [](const fs::path& path, const RunLock& taken) {
    if (!taken.previousHolder().empty())
      log::warn(path.string() + ": took the lock over from a run that ended without releasing it (" +
                taken.previousHolder() + ")");
  };
  tookOver(ownLock, *lock);
  Manifest manifest(state.runDir / ("manifest" + suffix + ".json"));
  std::vector<ShardSummary> shards;
  if (options.merge > 0) {
    try {
      shards = importShards(plan, roles, state.runDir, options.merge, manifest);
    } catch (const Error& e) {
      log::error(e.what());
      log::closeFile();
      return kExitConfigError;
    }
    log::info("merging " + std::to_string(options.merge) + " shards: their scene stages' records are in " +
              manifest.path().string());
  }
  // A shard's shared stages are recorded in the folder's one manifest, read once the run lock is held.
  std::optional<Manifest> shared;
  if (sharded) shared.emplace(state.runDir / "manifest.json");
  auto manifestOf = [&](const std::string& tag) -> Manifest& {
    return sharded && roles.at(tag) == StageRole::Shared ? *shared : manifest;
  };
  if (const std::string problem = onlyInputsProblem(plan, options, manifestOf); !problem.empty()) {
    log::error(problem);
    log::closeFile();
    return kExitConfigError;
  }
  const auto started = std::chrono::steady_clock::now();
  const std::string startedIso = isoNow();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };
  auto runOne = [&](PlannedStage& p) {
    // run.json as far as the run has come, so a stage that reports on the run (report.figures) reads
    // its provenance and the stages before it; the final record replaces it at the end.
    json sofar = runRecord(plan, options, state, startedIso, elapsed(), shards);
    sofar["exit_status"] = nullptr;
    sofar["finished"] = nullptr;
    try {
      writeFileAtomic(state.runDir / ("run" + suffix + ".json"),
                      sofar.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
    } catch (const Error& e) {
      log::warn(e.what());
    }
    runStage(plan, p, options, manifestOf(p.stage->tag()), state);
  };
  if (!sharded) {
    for (auto& p : plan.stages) runOne(p);
  } else {
    // The shared stages first, all under the run lock: the first shard there does them, the others
    // wait and then find them done. None of them reads a scene stage, so the order is still valid.
    const bool anyShared = std::any_of(plan.stages.begin(), plan.stages.end(), [&](const PlannedStage& p) {
      return roles.at(p.stage->tag()) == StageRole::Shared;
    });
    if (anyShared) {
      const fs::path sharedLock = lockPathOf(state.runDir, {});
      const auto held = RunLock::await(sharedLock, busy, [&](const std::string& who) {
        log::info("waiting for the shared stages: " + sharedLock.string() + " is held by " + who);
      });
      if (!held) {
        log::error(busy);
        log::closeFile();
        return kExitStageFailed;
      }
      tookOver(sharedLock, *held);
      state.heldLocks.insert(sharedLock);
      shared.emplace(state.runDir / "manifest.json");  // as the last holder left it
      for (auto& p : plan.stages)
        if (roles.at(p.stage->tag()) == StageRole::Shared) runOne(p);
      state.heldLocks.erase(sharedLock);
    }
    for (auto& p : plan.stages) {
      const StageRole role = roles.at(p.stage->tag());
      if (role == StageRole::Scenes) runOne(p);
      if (role != StageRole::AllScenes) continue;
      state.outcomes[p.stage->tag()].status = "deferred";
      log::info("[" + p.stage->tag() + "] deferred to the merge: it needs every scene (run_pipeline " +
                plan.config.file + " --merge " + std::to_string(options.shard.count) + " after the shards)");
    }
  }
  const json record = runRecord(plan, options, state, startedIso, elapsed(), shards);
  int exitStatus = state.exitStatus;
  try {
    manifest.save();  // even with nothing in it (a shard without scenes): the merge reads every shard's
    writeFileAtomic(state.runDir / ("run" + suffix + ".json"),
                    record.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
  } catch (const Error& e) {
    log::error(e.what());
    exitStatus = kExitStageFailed;
  }
  std::vector<FailedItem> failed;
  for (const auto& p : plan.stages)
    for (const auto& f : state.outcomes[p.stage->tag()].failedItems) failed.push_back(f);
  if (!failed.empty()) {
    log::warn(std::to_string(failed.size()) + (failed.size() == 1 ? " item" : " items") + " failed (listed in run" +
              suffix + ".json; the rest completed):");
    for (const auto& f : failed) log::warn("  [" + f.stage + "] " + f.item + ": " + f.error);
  }
  log::closeFile();
  return exitStatus;
}

}  // namespace aff
