#include "stages/assets/object_library.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "pipeline/core/error.h"
#include "pipeline/engine/config.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/obj.h"
#include "pipeline/spatial/watertight.h"

namespace aff {
namespace fs = std::filesystem;

ObjectSpec loadObjectSpec(const fs::path& file) {
  const ConfigNode root = loadYamlMap(file, "object");
  Diagnostics diag;
  ObjectSpec spec;
  spec.file = file.string();
  const std::string stem = file.stem().string();
  const std::string context = "object '" + stem + "'";
  const std::vector<std::string> allowed = {"real",       "name",    "roles",       "description",
                                            "dimensions", "licence", "attribution", "procedural"};
  for (const auto& e : root.entries)
    if (std::find(allowed.begin(), allowed.end(), e.key) == allowed.end()) {
      const std::string near = closestMatch(e.key, allowed);
      diag.error(e.keyLoc, context + ": " + e.key + ": unknown key '" + e.key + "' (allowed: " + joinList(allowed) +
                               ")" + (near.empty() ? "" : "; did you mean '" + near + "'?"));
    }
  auto text_ = [&](const std::string& key, bool required) -> std::string {
    const ConfigEntry* e = root.find(key);
    if (!e) {
      if (required) diag.error(root.loc, context + ": " + key + ": required key is missing");
      return {};
    }
    if (!e->node.isScalar())
      diag.error(e->node.loc, context + ": " + key + ": " + e->node.describe() + " is not a string");
    return e->node.scalar;
  };
  spec.name = text_("name", true);
  if (!spec.name.empty() && spec.name != stem)
    diag.error(root.find("name")->node.loc,
               context + ": name: '" + spec.name + "' does not match the file name (allowed: '" + stem + "')");
  if (const ConfigEntry* r = root.find("roles")) {
    const auto items = r->node.isSequence() ? r->node.items : std::vector<ConfigNode>{r->node};
    for (const auto& item : items) {
      if (item.isScalar() && (item.scalar == "query" || item.scalar == "scene"))
        spec.roles.push_back(item.scalar);
      else
        diag.error(item.loc, context + ": roles: " + item.describe() + " is not allowed (allowed: query, scene)");
    }
  } else {
    diag.error(root.loc, context + ": roles: required key is missing (allowed: a list of query, scene)");
  }
  spec.description = text_("description", false);
  spec.licence = text_("licence", true);
  spec.attribution = text_("attribution", false);
  if (const ConfigEntry* d = root.find("dimensions")) {
    bool ok = d->node.isSequence() && d->node.items.size() == 3;
    for (std::size_t k = 0; ok && k < 3; ++k) {
      const auto v = d->node.items[k].number();
      ok = v && *v > 0;
      if (ok) spec.dimensions[int(k)] = *v;
    }
    if (!ok)
      diag.error(d->node.loc, context + ": dimensions: " + d->node.describe() +
                                  " is not allowed (allowed: [x, y, z] in metres, each > 0)");
  } else {
    diag.error(root.loc, context + ": dimensions: required key is missing (allowed: [x, y, z] in metres)");
  }
  const ConfigEntry* proc = root.find("procedural");
  if (!proc || !proc->node.isMap()) {
    diag.error(proc ? proc->node.loc : root.loc,
               context + ": procedural: required map is missing (allowed: {voxel, color, shape})");
  } else {
    const ConfigNode& p = proc->node;
    for (const auto& e : p.entries)
      if (e.key != "voxel" && e.key != "color" && e.key != "shape")
        diag.error(e.keyLoc,
                   context + ": procedural." + e.key + ": unknown key '" + e.key + "' (allowed: voxel, color, shape)");
    if (const ConfigEntry* v = p.find("voxel")) {
      const auto x = v->node.number();
      if (!x || *x < 0.0001 || *x > 0.05)
        diag.error(v->node.loc, context + ": procedural.voxel: " + v->node.describe() +
                                    " is not allowed (allowed: a number >= 0.0001 and <= 0.05, metres)");
      else
        spec.voxel = *x;
    }
    if (const ConfigEntry* c = p.find("color")) {
      bool ok = c->node.isSequence() && c->node.items.size() == 3;
      std::array<int, 3> rgb{};
      for (std::size_t k = 0; ok && k < 3; ++k) {
        const auto v = c->node.items[k].number();
        ok = v && *v >= 0 && *v <= 255 && *v == std::floor(*v);
        if (ok) rgb[k] = int(*v);
      }
      if (!ok)
        diag.error(c->node.loc, context + ": procedural.color: " + c->node.describe() +
                                    " is not allowed (allowed: [r, g, b], integers 0 to 255)");
      else
        spec.color = {std::uint8_t(rgb[0]), std::uint8_t(rgb[1]), std::uint8_t(rgb[2]), 255};
    }
    if (const ConfigEntry* s = p.find("shape"))
      spec.shape = parseCsg(s->node, context + ": procedural", diag);
    else
      diag.error(p.loc, context + ": procedural.shape: required key is missing (allowed: a CSG node)");
  }
  if (const ConfigEntry* real = root.find("real")) {
    const ConfigNode& r = real->node;
    const std::vector<std::string> keys = {"package", "archive", "path",    "up",       "rotation",
                                           "size",    "licence", "creator", "materials"};
    if (!r.isMap()) {
      diag.error(r.loc, context + ": real: " + r.describe() + " is not a map (allowed: {" + joinList(keys) + "})");
    } else {
      RealModel m;
      for (const auto& e : r.entries) {
        if (std::find(keys.begin(), keys.end(), e.key) == keys.end()) {
          diag.error(e.keyLoc,
                     context + ": real." + e.key + ": unknown key '" + e.key + "' (allowed: " + joinList(keys) + ")");
          continue;
        }
        if (e.key == "size") {
          bool ok = e.node.isSequence() && e.node.items.size() == 3;
          Vec3d size = Vec3d::Zero();
          for (std::size_t k = 0; ok && k < 3; ++k) {
            const auto v = e.node.items[k].number();
            ok = v && *v > 0 && *v < 20;
            if (ok) size[int(k)] = *v;
          }
          if (ok)
            m.size = size;
          else
            diag.error(e.node.loc, context + ": real.size: " + e.node.describe() +
                                       " is not allowed (allowed: [x, y, z] in metres, each > 0)");
          continue;
        }
        if (e.key == "rotation") {
          bool ok = e.node.isSequence() && e.node.items.size() == 9;
          for (std::size_t k = 0; ok && k < 9; ++k) {
            const auto v = e.node.items[k].number();
            ok = v.has_value();
            if (ok) m.rotation(int(k / 3), int(k % 3)) = *v;
          }
          if (!ok)
            diag.error(e.node.loc, context + ": real.rotation: " + e.node.describe() +
                                       " is not allowed (allowed: 9 numbers, a row-major 3x3 rotation)");
          continue;
        }
        if (e.key == "materials") {
          const auto items = e.node.isSequence() ? e.node.items : std::vector<ConfigNode>{e.node};
          for (const auto& item : items) {
            if (item.isScalar() && !item.scalar.empty())
              m.materials.push_back(item.scalar);
            else
              diag.error(item.loc, context + ": real.materials: " + item.describe() +
                                       " is not allowed (allowed: a list of the OBJ's material names)");
          }
          continue;
        }
        if (!e.node.isScalar()) {
          diag.error(e.node.loc, context + ": real." + e.key + ": " + e.node.describe() + " is not a string");
          continue;
        }
        std::string* field = e.key == "package"   ? &m.package
                             : e.key == "archive" ? &m.archive
                             : e.key == "path"    ? &m.path
                             : e.key == "up"      ? &m.up
                             : e.key == "licence" ? &m.licence
                                                  : &m.creator;
        *field = e.node.scalar;
      }
      if (m.path.empty()) diag.error(r.loc, context + ": real.path: required key is missing");
      if (m.licence.empty()) diag.error(r.loc, context + ": real.licence: required key is missing");
      if (m.up != "y" && m.up != "z")
        diag.error(r.find("up")->node.loc, context + ": real.up: '" + m.up + "' is not allowed (allowed: y, z)");
      spec.real = m;
    }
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
