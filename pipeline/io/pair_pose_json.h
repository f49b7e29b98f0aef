// `<pair>.json` of assets.pairs: the PairPose of one pair (keys sorted, two-space indent).
#pragma once

#include <filesystem>
#include <string>

#include "pipeline/core/pair_pose.h"

namespace aff {

/// The JSON text (with a final newline).
std::string formatPairPose(const PairPose& p);
void writePairPose(const std::filesystem::path& path, const PairPose& p);
/// Throws aff::Error "<file>: <key>: ..." for text that is not JSON, a missing key, a value of the
/// wrong kind or a pose that is not 16 finite numbers.
PairPose readPairPose(const std::filesystem::path& path);

}  // namespace aff
