// `<scene>.json` of predict.affordances: the PredictionSummary of one scene (keys sorted, two-space
// indent), read by the evaluation to know each prediction run's mode, cell size and threshold.
#pragma once

#include <filesystem>
#include <string>

#include "pipeline/core/prediction.h"

namespace aff {

/// The JSON text (with a final newline).
std::string formatPredictionSummary(const PredictionSummary& s);
void writePredictionSummary(const std::filesystem::path& path, const PredictionSummary& s);
/// Throws aff::Error "<file>: ..." for text that is not JSON, a missing key or a value of the wrong kind.
PredictionSummary readPredictionSummary(const std::filesystem::path& path);

}  // namespace aff
