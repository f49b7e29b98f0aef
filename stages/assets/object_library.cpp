#include "stages/assets/object_library.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "pipeline/core/error.h"
#include "pipeline/engine/config.h"
#include "pipeline/engine/options.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/obj.h"
#include "pipeline/spatial/watertight.h"

namespace aff {
namespace fs = std::filesystem;

namespace {

// The `procedural` map: meshing voxel, colour and the CSG tree.
void readProcedural(const ConfigNode& node, const std::string& context, Diagnostics& diag, ObjectSpec& spec) {
  std::vector<double> color = {200, 200, 200};
  ConfigNode shape;
  OptionTable t;
  t.add("voxel", &spec.voxel, 0.0,
        "Meshing resolution, metres; 0: about 150 voxels across the largest side, at most 1 cm.")
      .atLeast(0.0001)
      .atMost(0.05);
  t.add("color", &color, color, "[r, g, b]").sizeBetween(3, 3).wholeNumbers().atLeast(0).atMost(255);
  t.add("shape", &shape, "The model, a CSG tree.").required().describedAs("a CSG node");
  t.apply(node, node.loc, context, diag, "procedural", "key");
  spec.color = {std::uint8_t(color[0]), std::uint8_t(color[1]), std::uint8_t(color[2]), 255};
  if (t.given("shape")) spec.shape = parseCsg(shape, context + ": procedural", diag);
}

// The `real` map: where the CAD model is and how it is turned and scaled.
void readReal(const ConfigNode& node, const std::string& context, Diagnostics& diag, ObjectSpec& spec) {
  RealModel m;
  std::vector<double> size, rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  OptionTable t;
  t.add("package", &m.package, "", "The Debian package that ships the model.");
  t.add("archive", &m.archive, "", "The .sh3f archive holding the OBJ, or empty for a plain file.");
  t.add("path", &m.path, "", "The OBJ inside the archive, or its absolute path.").required().nonEmpty();
  t.add("up", &m.up, "y", "The model's up axis.").oneOf({"y", "z"});
  t.add("rotation", &rotation, rotation, "The catalogue's modelRotation, a row-major 3x3 rotation.").sizeBetween(9, 9);
  t.add("size", &size, {}, "The catalogue's real size [x, y, z], metres.")
      .sizeBetween(3, 3)
      .greaterThan(0)
      .lessThan(20);
  t.add("licence", &m.licence, "", "The model's licence.").required().nonEmpty();
  t.add("creator", &m.creator, "", "Who made the model.");
  t.add("materials", &m.materials, {}, "Only the faces of these OBJ materials (one object of a set).");
  t.apply(node, node.loc, context, diag, "real", "key");
  for (std::size_t k = 0; k < 9; ++k) m.rotation(int(k / 3), int(k % 3)) = rotation[k];
  if (size.size() == 3) m.size = Vec3d(size[0], size[1], size[2]);
  if (std::any_of(m.materials.begin(), m.materials.end(), [](const std::string& x) { return x.empty(); }))
    diag.error(t.locationOf("materials"), context +
                                              ": real.materials: an empty name is not allowed (allowed: a "
                                              "list of the OBJ's material names)");
  spec.real = m;
}

}  // namespace

ObjectSpec loadObjectSpec(const fs::path& file) {
  const ConfigNode root = loadYamlMap(file, "object");
  Diagnostics diag;
  ObjectSpec spec;
  spec.file = file.string();
  const std::string stem = file.stem().string();
  const std::string context = "object '" + stem + "'";
  std::vector<double> dimensions;
  ConfigNode procedural, real, furniture;
  OptionTable t;
  t.add("name", &spec.name, "", "The object's name, as in affordances.csv: the file's name.").required().nonEmpty();
  t.add("roles", &spec.roles, {},
        "query (placed against a scene object), scene (a training scene object), furniture (a room's furniture).")
      .required()
      .nonEmpty()
      .oneOf({"query", "scene", "furniture"});
  t.add("description", &spec.description, "", "What the object is.");
  t.add("dimensions", &dimensions, {}, "The real bounding box [x, y, z], metres.")
      .required()
      .sizeBetween(3, 3)
      .greaterThan(0);
  t.add("licence", &spec.licence, "", "The procedural model's licence.").required().nonEmpty();
  t.add("attribution", &spec.attribution, "", "Who made the procedural model.");
  t.add("procedural", &procedural, "The procedural model (furniture: none, the real model only).")
      .describedAs("a map of voxel, color, shape");
  t.add("real", &real, "A real CAD model from a Debian package.")
      .describedAs("a map of package, archive, path, up, rotation, size, licence, creator, materials");
  t.add("furniture", &furniture, "Furniture: its kind, model, mounting and afforded regions (furniture_spec.h).")
      .describedAs("a map of kind, model, mount, mount_height, against_wall, band, min_area, bars, basin");
  t.apply(root, root.loc, context, diag, "", "key");
  if (!spec.name.empty() && spec.name != stem)
    diag.error(t.locationOf("name"),
               context + ": name: '" + spec.name + "' does not match the file name (allowed: '" + stem + "')");
  if (dimensions.size() == 3) spec.dimensions = Vec3d(dimensions[0], dimensions[1], dimensions[2]);
  auto section = [&](const char* key, const ConfigNode& node, auto read) {
    if (node.isMap())
      read(node, context, diag, spec);
    else if (t.given(key))
      diag.error(t.locationOf(key), context + ": " + key + ": " + node.describe() + " is " + node.kindName() +
                                        ", not a map (allowed: " + t.find(key)->allowed() + ")");
  };
  section("procedural", procedural, readProcedural);
  section("real", real, readReal);
  spec.hasProcedural = t.given("procedural");
  const bool isFurniture = std::find(spec.roles.begin(), spec.roles.end(), "furniture") != spec.roles.end();
  if (isFurniture) {
    if (furniture.isMap())
      spec.furniture = readFurnitureSpec(furniture, context, diag);
    else
      diag.error(root.loc, context + ": roles has furniture but there is no furniture map");
    if (!t.given("real")) diag.error(root.loc, context + ": furniture needs a real model (real:)");
    if (spec.roles.size() > 1)
      diag.error(t.locationOf("roles"), context + ": roles: furniture is a role of its own (allowed: [furniture])");
  } else {
    if (!spec.hasProcedural) diag.error(root.loc, context + ": missing key 'procedural' (the procedural model)");
    if (t.given("furniture"))
      diag.error(t.locationOf("furniture"), context + ": furniture: only for roles [furniture]");
  }
  // Default resolution: about 150 voxels across the largest side, at most 1 cm.
  if (spec.voxel == 0 && spec.dimensions.maxCoeff() > 0)
    spec.voxel = std::min(0.01, spec.dimensions.maxCoeff() / 150.0);
  diag.throwIfAny();
  return spec;
}

std::vector<fs::path> listObjectFiles(const fs::path& folder) { return listFiles(folder, ".yaml", "object library"); }

void toObjectFrame(Mesh& mesh) {
  const Aabb box = boundsOf(mesh);
  if (box.empty()) return;
  const Vec3f shift(float(-(box.min.x() + box.max.x()) / 2), float(-(box.min.y() + box.max.y()) / 2),
                    float(-box.min.z()));
  for (auto& p : mesh.positions) p += shift;
}

fs::path realModelFile(const RealModel& real, const fs::path& cache) {
  if (real.archive.empty()) return real.path;
  return cache / fs::path(real.archive).stem() / real.path;
}

Vec3d realSize(const ObjectSpec& spec) { return spec.real && spec.real->size ? *spec.real->size : spec.dimensions; }

Mesh buildReal(const ObjectSpec& spec, const fs::path& cache) {
  if (!spec.real) throw Error(spec.file + ": object '" + spec.name + "' has no real model");
  const RealModel& real = *spec.real;
  const fs::path file = realModelFile(real, cache);
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw Error(file.string() + ": real model of '" + spec.name + "' is not installed (from package " +
                (real.package.empty() ? std::string("?") : real.package) + "; run scripts/fetch-models.sh)");
  Mesh mesh = readObj(file, real.materials);
  // Y-up models face +Z; turning them +Z up is a rotation of +90 degrees about X.
  const Eigen::Matrix3d up = real.up == "y" ? rotationFromDegrees(Vec3d(90, 0, 0)) : Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d r = up * real.rotation;
  for (auto& p : mesh.positions) p = (r * p.cast<double>()).cast<float>();
  const Vec3d size = boundsOf(mesh).size();
  if ((size.array() <= 0).any()) throw Error(file.string() + ": the model is flat along an axis; cannot scale it");
  const Vec3d scale = realSize(spec).cwiseQuotient(size);
  for (auto& p : mesh.positions) p = p.cast<double>().cwiseProduct(scale).cast<float>();
  toObjectFrame(mesh);
  mesh.colors.assign(mesh.positions.size(), spec.color);
  return mesh;
}

double repairVoxel(const Vec3d& size, double voxelsAcross) {
  return std::min(size.norm() / voxelsAcross, size.minCoeff() / 40);
}

Mesh repairReal(const Mesh& mesh, double voxel) {
  const Aabb before = boundsOf(mesh);
  Mesh out = makeWatertight(mesh, {voxel, 0, 0.5});
  if (out.faces.empty()) throw Error("watertight remeshing left no faces");
  const Aabb after = boundsOf(out);
  const Vec3d scale = before.size().cwiseQuotient(after.size());
  for (auto& p : out.positions) p = (before.min + (p.cast<double>() - after.min).cwiseProduct(scale)).cast<float>();
  toObjectFrame(out);  // makeWatertight has given every vertex the model's colour
  return out;
}

Mesh buildProcedural(const ObjectSpec& spec) {
  if (!spec.hasProcedural)
    throw Error(spec.file + ": object '" + spec.name + "' has no procedural model; its real model is needed (" +
                (spec.real ? spec.real->package : std::string("no real: section")) + ", scripts/fetch-models.sh)");
  Mesh mesh;
  try {
    mesh = meshCsg(spec.shape, spec.voxel);
  } catch (const Error& e) {
    throw Error(spec.file + ": object '" + spec.name + "': " + e.what());
  }
  toObjectFrame(mesh);
  mesh.colors.assign(mesh.positions.size(), spec.color);
  return mesh;
}

}  // namespace aff
