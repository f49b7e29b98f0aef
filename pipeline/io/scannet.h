// ScanNet v2 scene folders: finding scenes under a root, the file names of their meshes, and the
// `<scene>.txt` metadata (`key = value` lines, `axisAlignment` a row-major 4x4).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

/// True for ScanNet scene ids, `scene%04d_%02d`.
bool isScanNetId(const std::string& name);

/// The scene folders under `root`, sorted by name. With no patterns: every sub-folder named like a
/// ScanNet id. Otherwise the sub-folders matching any of the shell globs (`scene000*_00`), and plain
/// names as they are (whether or not the folder exists). Throws aff::Error when the root is missing or
/// a glob matches nothing.
std::vector<std::string> findScenes(const std::filesystem::path& root, const std::vector<std::string>& patterns);

enum class ScanNetMesh { Clean2, Clean };

/// `<folder>/<scene>_vh_clean_2.ply` or `<folder>/<scene>_vh_clean.ply`.
std::filesystem::path scanNetMeshPath(const std::filesystem::path& folder, const std::string& scene, ScanNetMesh mesh);

struct SceneMeta {
  std::map<std::string, std::string> values;  // every `key = value` line
  std::optional<Mat4d> axisAlignment;         // absent when the file has no axisAlignment line
  std::string sceneType;                      // empty when absent
};

/// Parses `<scene>.txt`. Throws aff::Error naming the file and line for a malformed axisAlignment
/// (not 16 finite numbers, or a last row other than 0 0 0 1).
SceneMeta parseSceneMeta(const std::string& text, const std::string& name);
SceneMeta readSceneMeta(const std::filesystem::path& path);

/// The `key = value` text ScanNet writes, with axisAlignment's 16 numbers.
std::string formatSceneMeta(const SceneMeta& meta);

}  // namespace aff
