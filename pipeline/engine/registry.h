// The stage registry: every stage type by its registered name. Filled from one explicit list
// (stages/builtin.h) rather than static initialisers, so what is linked is what is registered.
#pragma once

#include <string>
#include <vector>

#include "pipeline/engine/stage.h"

namespace aff {

class StageRegistry {
 public:
  /// Adds a stage type; throws aff::Error if the name is taken.
  void add(StageInfo info);
  /// The type registered under `type`, or nullptr.
  const StageInfo* find(const std::string& type) const;
  /// Every registered type, sorted by name.
  std::vector<const StageInfo*> all() const;
  std::vector<std::string> names() const;

 private:
  std::vector<StageInfo> infos_;
};

/// The reference printed by `run_pipeline --help-stage TYPE`.
std::string stageHelp(const StageInfo& info);

/// Every stage type's options as Markdown (docs/stages.md), from the same declarations.
std::string stageReferenceMarkdown(const StageRegistry& registry);

}  // namespace aff
