// `<name>_furniture.json`: the JSON form of FurnitureModel (a furniture model's kind, mounting and
// afforded regions in its object frame), as assets.objects writes it for the furniture library and
// synthesize.scenes reads it.
#pragma once

#include <filesystem>
#include <string>

#include "pipeline/core/furniture.h"

namespace aff {

/// The JSON text (with a final newline).
std::string formatFurniture(const FurnitureModel& model);
void writeFurniture(const std::filesystem::path& path, const FurnitureModel& model);
/// Throws aff::Error "<file>: <key path>: ..." for a missing key or a value of the wrong kind, and
/// for a region whose category or shape is unknown or whose box is inverted.
FurnitureModel readFurniture(const std::filesystem::path& path);
/// The same from text; `name` stands for the file in errors.
FurnitureModel parseFurniture(const std::string& text, const std::string& name);

}  // namespace aff
