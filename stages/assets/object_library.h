// The object library: one YAML per object under configs/objects/ (query objects and training scene
// objects) with its real dimensions, licence and a procedural model (a CSG tree, see csg.h). Built
// meshes sit in the object frame: metres, +Z up, bounding box centred on x = y = 0, bottom at z = 0.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/core/types.h"
#include "stages/assets/csg.h"

namespace aff {

struct ObjectSpec {
  std::string file;                // the YAML it came from
  std::string name;                // as in affordances.csv: "coat-hanger"
  std::vector<std::string> roles;  // "query" (placed against a scene object), "scene" (a training scene object)
  std::string description;
  Vec3d dimensions = Vec3d::Zero();  // real bounding box in metres (x, y, z)
  std::string licence;
  std::string attribution;
  CsgNode shape;     // the procedural model
  double voxel = 0;  // meshing resolution in metres
  Rgba8 color{200, 200, 200, 255};
};

/// Loads and checks one object YAML. Throws ConfigError listing every problem with file:line:col.
ObjectSpec loadObjectSpec(const std::filesystem::path& file);

/// The object YAMLs in `folder`, sorted by name. Throws aff::Error if the folder does not exist.
std::vector<std::filesystem::path> listObjectFiles(const std::filesystem::path& folder);

/// Meshes the procedural model in the object frame, coloured. Throws aff::Error naming the object.
Mesh buildProcedural(const ObjectSpec& spec);

/// Moves a mesh into the object frame: bounding box centred on x = y = 0, bottom at z = 0.
void toObjectFrame(Mesh& mesh);

}  // namespace aff
