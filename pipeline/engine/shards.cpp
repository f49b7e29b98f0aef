#include "pipeline/engine/shards.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <regex>

#include "pipeline/core/error.h"
#include "pipeline/engine/run_lock.h"
#include "pipeline/io/atomic_file.h"

namespace aff {
namespace fs = std::filesystem;
using nlohmann::json;

std::map<std::string, StageRole> stageRoles(const Plan& plan) {
  std::map<std::string, StageRole> roles;
  for (const auto& p : plan.stages) {  // dependency order: every input's role is known
    bool allScenesInput = false, scenesInput = false;
    for (const auto& in : p.inputs) {
      allScenesInput |= roles.at(in) == StageRole::AllScenes;
      scenesInput |= roles.at(in) == StageRole::Scenes;
    }
    roles[p.stage->tag()] = allScenesInput           ? StageRole::AllScenes
                            : p.info->iteratesScenes ? StageRole::Scenes
                            : scenesInput            ? StageRole::AllScenes
                                                     : StageRole::Shared;
  }
  return roles;
}

std::string shardSuffix(const Shard& shard) {
  return shard.count > 1 ? "-shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) : "";
}

fs::path lockPathOf(const fs::path& runDir, const Shard& shard) {
  return runDir / (".run" + shardSuffix(shard) + ".lock");
}

std::string temporaryTokenOf(const Shard& shard) {
  return shard.count > 1 ? "s" + std::to_string(shard.index) + "of" + std::to_string(shard.count) : "run";
}

fs::path lockPathOfToken(const fs::path& runDir, const std::string& token) {
  if (token == "run") return lockPathOf(runDir, {});
  static const std::regex shardToken("s([0-9]{1,6})of([0-9]{1,6})");
  std::smatch m;
  if (!std::regex_match(token, m, shardToken)) return {};
  return lockPathOf(runDir, {std::stoi(m[1]), std::stoi(m[2])});
}

std::vector<std::string> conflictingShards(const fs::path& runDir, const Shard& self) {
  static const std::regex lockName(R"(\.run-shard-([0-9]+)-of-([0-9]+)\.lock)");
  std::vector<std::string> running;
  std::error_code ec;
  std::vector<fs::path> locks;
  for (const auto& e : fs::directory_iterator(runDir, ec))
    if (std::regex_match(e.path().filename().string(), lockName)) locks.push_back(e.path());
  std::sort(locks.begin(), locks.end());
  const fs::path own = lockPathOf(runDir, self);
  for (const auto& path : locks) {
    if (path == own) continue;
    std::smatch m;
    const std::string name = path.filename().string();
    std::regex_match(name, m, lockName);
    if (self.count > 1 && std::stoi(m[2]) == self.count) continue;  // a sibling shard
    if (const auto who = RunLock::holder(path))
      running.push_back("shard " + m[1].str() + "/" + m[2].str() + " (" + *who + ")");
  }
  return running;
}

namespace {

// The stages of a run record as (tag, key), in order.
std::vector<std::pair<std::string, std::string>> stageKeys(const json& record) {
  std::vector<std::pair<std::string, std::string>> keys;
  for (const auto& s : record.at("stages")) keys.emplace_back(s.at("tag").get<std::string>(), s.value("key", ""));
  return keys;
}

}  // namespace

std::vector<ShardSummary> importShards(const Plan& plan, const std::map<std::string, StageRole>& roles,
                                       const fs::path& runDir, int count, Manifest& manifest) {
  std::vector<std::pair<std::string, std::string>> expected;
  for (const auto& p : plan.stages) expected.emplace_back(p.stage->tag(), p.stageKey);
  std::vector<std::string> problems;
  std::vector<ShardSummary> summaries;
  std::map<std::string, std::vector<ItemRecord>> items;  // per Scenes stage, from every shard
  for (int i = 0; i < count; ++i) {
    const Shard shard{i, count};
    const fs::path recordPath = runDir / ("run" + shardSuffix(shard) + ".json");
    const std::string name = "shard " + shard.str();
    std::error_code ec;
    if (!fs::exists(recordPath, ec)) {
      problems.push_back(name + " has not run (no " + recordPath.string() + ")");
      continue;
    }
    json record;
    try {
      record = json::parse(readFile(recordPath));
      if (record.at("exit_status").is_null()) {
        problems.push_back(name + " has not finished (" + recordPath.string() + " has no exit status: it is running, " +
                           "or was killed; run it again)");
        continue;
      }
      if (stageKeys(record) != expected) {
        problems.push_back(name + " ran with other stages or options than " + plan.config.file + " (" +
                           recordPath.string() + "); run it again with this config");
        continue;
      }
      ShardSummary s;
      s.shard = shard.str();
      s.host = record.value("host", "");
      s.started = record.value("started", "");
      s.finished = record.value("finished", "");
      s.seconds = record.value("seconds", 0.0);
      s.exitStatus = record.at("exit_status").get<int>();
      for (const auto& st : record.at("stages"))
        for (const auto& f : st.value("failed_items", json::array()))
          s.failed.push_back(
              {st.at("tag").get<std::string>(), f.at("item").get<std::string>(), f.at("error").get<std::string>()});
      summaries.push_back(std::move(s));
    } catch (const std::exception& e) {
      problems.push_back(recordPath.string() + ": unreadable shard record (" + e.what() + "); run " + name + " again");
      continue;
    }
    const fs::path manifestPath = runDir / ("manifest" + shardSuffix(shard) + ".json");
    if (!fs::exists(manifestPath, ec)) {
      problems.push_back(name + " has no manifest (" + manifestPath.string() + "); run it again");
      continue;
    }
    const Manifest shardManifest(manifestPath);
    for (const auto& [tag, role] : roles) {
      if (role != StageRole::Scenes) continue;
      if (const auto result = shardManifest.stage(tag))
        for (const auto& item : result->items)
          if (item.ok()) items[tag].push_back(item);
    }
  }
  if (!problems.empty()) {
    std::string message = "--merge " + std::to_string(count) + ": not every shard is ready:";
    for (const auto& p : problems) message += "\n  " + p;
    throw Error(message);
  }
  for (const auto& p : plan.stages)
    if (roles.at(p.stage->tag()) == StageRole::Scenes)
      manifest.importItems(p.stage->tag(), p.stage->type(), items[p.stage->tag()]);
  return summaries;
}

}  // namespace aff
