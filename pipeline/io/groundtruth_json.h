// `<scene>_groundtruth.json`: the JSON form of SceneGroundTruth (keys sorted, two-space indent), as
// synthesize.scenes writes it and readers.scannet passes it on.
#pragma once

#include <filesystem>
#include <string>

#include "pipeline/core/groundtruth.h"

namespace aff {

/// The file name of a scene's ground truth in its folder: "<scene>_groundtruth.json".
std::string groundTruthFileName(const std::string& scene);

/// The JSON text (with a final newline).
std::string formatGroundTruth(const SceneGroundTruth& truth);
void writeGroundTruth(const std::filesystem::path& path, const SceneGroundTruth& truth);
/// Throws aff::Error "<file>: ..." for text that is not JSON, or "<file>: <key path>: ..." for a
/// missing key or a value of the wrong kind ("surfaces[2].height: expected a number, got a string").
SceneGroundTruth readGroundTruth(const std::filesystem::path& path);
/// The same from text; `name` stands for the file in errors.
SceneGroundTruth parseGroundTruth(const std::string& text, const std::string& name);

}  // namespace aff
