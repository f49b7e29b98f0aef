#include "pipeline/engine/manifest.h"

#include <nlohmann/json.hpp>

#include <algorithm>

#include "pipeline/core/error.h"
#include "pipeline/core/hash.h"
#include "pipeline/engine/log.h"
#include "pipeline/io/atomic_file.h"

namespace aff {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
constexpr int kFormat = 1;

json toJson(const ItemRecord& r) {
  json files = json::array();
  for (const auto& f : r.files)
    files.push_back({{"role", f.role}, {"path", f.path}, {"hash", f.hash}, {"bytes", f.bytes}});
  json j = {{"key", r.key}, {"status", r.ok() ? "ok" : "failed"}, {"files", files}};
  if (!r.message.empty()) j["message"] = r.message;
  return j;
}

ItemRecord fromJson(const std::string& name, const json& j) {
  ItemRecord r;
  r.name = name;
  r.key = j.at("key").get<std::string>();
  r.status = j.at("status").get<std::string>() == "ok" ? ItemStatus::Reused : ItemStatus::Failed;
  r.message = j.value("message", "");
  for (const auto& f : j.at("files"))
    r.files.push_back({f.at("role").get<std::string>(), f.at("path").get<std::string>(),
                       f.at("hash").get<std::string>(), f.at("bytes").get<std::uint64_t>()});
  return r;
}
}  // namespace

const FileRecord* ItemRecord::file(const std::string& role) const {
  for (const auto& f : files)
    if (f.role == role) return &f;
  return nullptr;
}

const ItemRecord* StageResult::item(const std::string& name) const {
  for (const auto& i : items)
    if (i.name == name) return &i;
  return nullptr;
}

Manifest::Manifest(fs::path path) : path_(std::move(path)) {
  std::error_code ec;
  if (!fs::exists(path_, ec)) return;
  try {
    const json j = json::parse(readFile(path_));
    if (j.at("format").get<int>() != kFormat) throw Error("unsupported manifest format");
    for (const auto& [tag, stage] : j.at("stages").items()) {
      Entry e;
      e.type = stage.at("type").get<std::string>();
      for (const auto& [name, item] : stage.at("items").items()) e.items[name] = fromJson(name, item);
      stages_[tag] = std::move(e);
    }
  } catch (const std::exception& e) {
    log::warn(path_.string() + ": ignoring an unreadable manifest (" + e.what() + "); everything is redone");
    stages_.clear();
  }
}

std::optional<StageResult> Manifest::stage(const std::string& tag) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = stages_.find(tag);
  if (it == stages_.end()) return std::nullopt;
  StageResult r;
  r.tag = tag;
  r.type = it->second.type;
  r.dir = path_.parent_path() / tag;
  for (const auto& [name, item] : it->second.items) r.items.push_back(item);
  return r;
}

std::optional<ItemRecord> Manifest::item(const std::string& tag, const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = stages_.find(tag);
  if (it == stages_.end()) return std::nullopt;
  auto item = it->second.items.find(name);
  if (item == it->second.items.end()) return std::nullopt;
  return item->second;
}

void Manifest::putStage(const StageResult& result) {
  std::lock_guard<std::mutex> lock(mutex_);
  Entry e;
  e.type = result.type;
  for (const auto& i : result.items) e.items[i.name] = i;
  stages_[result.tag] = std::move(e);
  save();
}

void Manifest::putItem(const std::string& tag, const std::string& type, const ItemRecord& item) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& e = stages_[tag];
  e.type = type;
  e.items[item.name] = item;
  save();
}

void Manifest::importItems(const std::string& tag, const std::string& type, const std::vector<ItemRecord>& items) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& e = stages_[tag];
  e.type = type;
  for (const auto& item : items) e.items[item.name] = item;
  save();
}

void Manifest::retainItems(const std::string& tag, const std::vector<std::string>& keep) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = stages_.find(tag);
  if (it == stages_.end()) return;
  for (auto i = it->second.items.begin(); i != it->second.items.end();) {
    if (std::find(keep.begin(), keep.end(), i->first) == keep.end())
      i = it->second.items.erase(i);
    else
      ++i;
  }
  save();
}

void Manifest::save() const {
  json stages = json::object();
  for (const auto& [tag, e] : stages_) {
    json items = json::object();
    for (const auto& [name, item] : e.items) items[name] = toJson(item);
    stages[tag] = {{"type", e.type}, {"items", items}};
  }
  const json j = {{"format", kFormat}, {"stages", stages}};
  writeFileAtomic(path_, j.dump(1, ' ', false, json::error_handler_t::replace) + "\n");
}

Intactness checkIntact(const ItemRecord& item, const fs::path& runDir) {
  Intactness out;
  for (const auto& f : item.files) {
    std::error_code ec;
    const fs::path path = runDir / f.path;
    const auto size = fs::file_size(path, ec);
    if (ec) return {false, false, f.path + " is missing or unreadable (" + ec.message() + ")"};
    if (size != f.bytes)
      return {false, false, f.path + " is " + std::to_string(size) + " bytes, recorded " + std::to_string(f.bytes)};
    std::string hash;
    try {
      hash = hashFile(path);
    } catch (const Error& e) {
      return {false, false, e.what()};
    }
    if (hash != f.hash) return {false, true, f.path + " changed since it was written (content hash)"};
  }
  return out;
}

}  // namespace aff
