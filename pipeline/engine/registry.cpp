#include "pipeline/engine/registry.h"

#include <algorithm>

namespace aff {

void StageRegistry::add(StageInfo info) {
  if (find(info.type)) throw Error("stage type '" + info.type + "' is registered twice");
  infos_.push_back(std::move(info));
}

const StageInfo* StageRegistry::find(const std::string& type) const {
  for (const auto& i : infos_)
    if (i.type == type) return &i;
  return nullptr;
}

std::vector<const StageInfo*> StageRegistry::all() const {
  std::vector<const StageInfo*> out;
  for (const auto& i : infos_) out.push_back(&i);
  std::sort(out.begin(), out.end(), [](auto* a, auto* b) { return a->type < b->type; });
  return out;
}

std::vector<std::string> StageRegistry::names() const {
  std::vector<std::string> out;
  for (const auto* i : all()) out.push_back(i->type);
  return out;
}

std::string stageHelp(const StageInfo& info) {
  auto stage = info.create();
  stage->declare();
  std::string out = info.type + ": " + info.summary + "\n";
  if (info.iteratesScenes) out += "Iterates scenes (takes part in --shard I/N).\n";
  out += "\nOptions:\n" + stage->options().helpText();
  return out;
}

}  // namespace aff
