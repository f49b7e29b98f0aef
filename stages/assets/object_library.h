// The object library: one YAML per object under configs/objects/ (query objects and training scene
// objects) with its real dimensions, licence and a procedural model (a CSG tree, see csg.h). Built
// meshes sit in the object frame: metres, +Z up, bounding box centred on x = y = 0, bottom at z = 0.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/core/types.h"
#include "stages/assets/csg.h"
#include "stages/assets/furniture_spec.h"

namespace aff {

/// A real CAD model installed from a Debian package: an OBJ file, either on disk or inside a ZIP
/// archive (Sweet Home 3D's .sh3f) that scripts/fetch-models.sh extracts into the model cache.
struct RealModel {
  std::string package;                                     // the Debian package that ships it
  std::string archive;                                     // the .sh3f archive, or empty for a plain file
  std::string path;                                        // inside the archive, or the absolute path of the OBJ
  std::string up = "y";                                    // the model's up axis: y (Sweet Home 3D, MuJoCo) or z
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // the catalogue's modelRotation, applied first
  std::optional<Vec3d> size;  // the catalogue's real size in metres (x, y, z); default: the object's dimensions
  std::string licence;
  std::string creator;
  std::vector<std::string> materials;  // only the faces of these OBJ materials (one object of a set); empty: all
};

struct ObjectSpec {
  std::string file;                // the YAML it came from
  std::string name;                // as in affordances.csv: "coat-hanger"
  std::vector<std::string> roles;  // "query" (placed against a scene object), "scene" (a training scene object),
                                   // "furniture" (a room's furniture, configs/furniture/)
  std::string description;
  Vec3d dimensions = Vec3d::Zero();  // real bounding box in metres (x, y, z)
  std::string licence;
  std::string attribution;
  CsgNode shape;  // the procedural model (none for furniture: hasProcedural false)
  bool hasProcedural = true;
  double voxel = 0;  // meshing resolution in metres
  Rgba8 color{200, 200, 200, 255};
  std::optional<RealModel> real;           // a real model, when one was found
  std::optional<FurnitureSpec> furniture;  // furniture: its kind, mounting and marked regions
};

/// Loads and checks one object YAML. Throws ConfigError listing every problem with file:line:col.
ObjectSpec loadObjectSpec(const std::filesystem::path& file);

/// The object YAMLs in `folder`, sorted by name. Throws aff::Error if the folder does not exist.
std::vector<std::filesystem::path> listObjectFiles(const std::filesystem::path& folder);

/// Meshes the procedural model in the object frame, coloured. Throws aff::Error naming the object.
Mesh buildProcedural(const ObjectSpec& spec);

/// Where the OBJ of `real` is: `<cache>/<archive name without .sh3f>/<path>` for archived models,
/// `path` itself for plain files.
std::filesystem::path realModelFile(const RealModel& real, const std::filesystem::path& cache);

/// The size the real model is scaled to: its catalogue size, or the object's dimensions.
Vec3d realSize(const ObjectSpec& spec);

/// Reads the real model, turns it +Z up, stretches its bounding box to realSize()
/// (CAD units are arbitrary; the catalogue gives real sizes) and moves it into the object frame.
/// Throws aff::Error naming the file when it is missing or unreadable.
Mesh buildReal(const ObjectSpec& spec, const std::filesystem::path& cache);

/// The voxel that repairReal() remeshes a model of bounding-box `size` with: its diagonal over
/// `voxelsAcross`, and at most a 40th of its smallest side, so that the shell's thickness (three
/// quarters of a voxel on each side) changes no side by more than 4 % before the stretch back.
double repairVoxel(const Vec3d& size, double voxelsAcross);

/// A watertight, outward-facing version of a real model whose faces are open, non-manifold or
/// inside-out (makeWatertight at `voxel`), stretched back to the model's bounding box and kept in
/// the object frame, with the model's colour.
Mesh repairReal(const Mesh& mesh, double voxel);

/// Moves a mesh into the object frame: bounding box centred on x = y = 0, bottom at z = 0.
void toObjectFrame(Mesh& mesh);

}  // namespace aff
