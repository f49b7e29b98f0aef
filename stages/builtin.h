// The one explicit list of the stage types built into run_pipeline.
#pragma once

#include "pipeline/engine/registry.h"

namespace aff {

/// Registers every built-in stage type.
void registerBuiltinStages(StageRegistry& registry);

}  // namespace aff
