#include "stages/assets/objects_stage.h"

#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pipeline/core/error.h"
#include "pipeline/core/mesh_measures.h"
#include "pipeline/core/names.h"
#include "pipeline/core/parallel.h"
#include "pipeline/engine/progress.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/furniture_json.h"
#include "pipeline/io/ply.h"
#include "stages/assets/object_library.h"

namespace aff {
namespace fs = std::filesystem;

StageInfo ObjectLibraryStage::registration() {
  return {"assets.objects", "Builds the object library (query and scene objects) as meshes in the object frame", false,
          2, [] { return std::make_unique<ObjectLibraryStage>(); }};
}

void ObjectLibraryStage::declareOptions(OptionTable& o) {
  o.add("library", &library_, "configs/objects", "Folder of object YAMLs, one per object.").nonEmpty();
  o.add("objects", &objects_, {}, "Object names or shell globs (mug, coat-*); empty: every object in the library.")
      .selectsItems();
  o.add("size_tolerance", &sizeTolerance_, 0.05,
        "Largest allowed relative difference between a built object's bounding box and its `dimensions`.")
      .greaterThan(0)
      .atMost(1);
  o.add("source", &source_, "auto",
        "Which model of each object: procedural (the CSG model), real (the CAD model from a Debian package where "
        "the object lists one, procedural otherwise) or auto (real where installed, procedural otherwise).")
      .oneOf({"procedural", "real", "auto"});
  o.add("models", &models_, ".cache/models", "Folder that scripts/fetch-models.sh extracts archived real models into.");
  o.add("repair", &repair_, true,
        "Remesh real models whose faces are open, non-manifold or inside-out into a closed, outward-facing surface "
        "(OpenVDB: the surface thickened by 3/4 voxel, enclosed regions filled, stretched back to the catalogue "
        "size). Off: such models are used as they are.");
  o.add("repair_voxels", &repairVoxels_, 250.0,
        "Resolution of the repair: voxels across the model's bounding-box diagonal (the voxel is also at most a 40th "
        "of the smallest side).")
      .atLeast(20)
      .atMost(2000);
}

struct AttributionRow {
  std::string name, roles, source, size, licence, attribution;
};

namespace {

std::string attributionTable(const std::vector<AttributionRow>& rows) {
  std::string out =
      "# Attribution\n\nThe object library built by this run: source, real size (metres, x y z) and licence.\n\n";
  out += "| object | roles | source | size | licence | attribution |\n|---|---|---|---|---|---|\n";
  for (const auto& r : rows)
    if (!r.name.empty())
      out += "| " + r.name + " | " + r.roles + " | " + r.source + " | " + r.size + " | " + r.licence + " | " +
             (r.attribution.empty() ? "-" : r.attribution) + " |\n";
  return out;
}

}  // namespace

// Which model an object is built from, decided before its key: the real one where asked for and
// available, the procedural one otherwise.
struct ObjectLibraryStage::ModelChoice {
  bool useReal = false;
  bool installed = false;  // the real model's file is there
  fs::path realFile;
  Mesh real;               // the real model as read, before any repair
  std::string repairNote;  // what the repair will do, or empty
  double repairAt = 0;     // the repair's voxel, 0 for none
};

ObjectLibraryStage::ModelChoice ObjectLibraryStage::chooseModel(const ObjectSpec& spec) const {
  ModelChoice c;
  c.realFile = spec.real ? realModelFile(*spec.real, models_) : fs::path();
  std::error_code ec;
  c.installed = spec.real && fs::is_regular_file(c.realFile, ec);
  // Furniture has no procedural model: its real one always (missing, the item fails saying so).
  c.useReal = spec.real && (source_ == "real" || (source_ == "auto" && c.installed) || !spec.hasProcedural);
  if (source_ == "auto" && spec.real && !c.installed)
    info(spec.name + ": real model " + c.realFile.string() + " is not installed; using the procedural model");
  if (!c.useReal) return c;
  // Real models are quick to load and measure; do it now, so that one whose faces enclose no volume
  // (inconsistently oriented, or a bare shell) and is not to be repaired gives way to the procedural
  // model before the licence and the key are chosen. The repair itself waits until the item is
  // known to be out of date.
  c.real = buildReal(spec, models_);
  const MeshMeasures raw = measure(c.real);
  if (repair_ && !(raw.closed() && raw.volume > 0)) {
    c.repairAt = repairVoxel(boundsOf(c.real).size(), repairVoxels_);
    char note[160];
    std::snprintf(note, sizeof note, "repaired (%zu open, %zu non-manifold edges, %.3g l) at %.2g mm",
                  raw.boundaryEdges, raw.nonManifoldEdges, raw.volume * 1000, c.repairAt * 1000);
    c.repairNote = note;
  } else if (!(raw.volume > 0) && !spec.hasProcedural) {
    throw Error(c.realFile.string() + ": the real model of '" + spec.name +
                "' encloses no volume and it has no procedural model; use repair: true");
  } else if (!(raw.volume > 0)) {
    char litres[32];
    std::snprintf(litres, sizeof litres, "%.3g", raw.volume * 1000);
    warn(spec.name + ": real model " + c.realFile.string() + " encloses no volume (" + litres +
         " l); using the procedural model");
    c.useReal = false;
  }
  return c;
}

Mesh ObjectLibraryStage::buildModel(const ObjectSpec& spec, ModelChoice& c) const {
  if (c.repairAt > 0) {
    c.real = repairReal(c.real, c.repairAt);
    // The remeshed surface is closed and faces outwards by construction; a model too thin for the
    // voxel could still come back empty.
    if (!(measure(c.real).volume > 0))
      throw Error(c.realFile.string() + ": the watertight repair of the real model of '" + spec.name +
                  "' left no volume; use source: procedural");
  }
  Mesh mesh = c.useReal ? std::move(c.real) : buildProcedural(spec);
  const Vec3d size = boundsOf(mesh).size();
  const Vec3d target = c.useReal ? realSize(spec) : spec.dimensions;
  const Vec3d deviation = (size - target).cwiseQuotient(target);
  if (deviation.cwiseAbs().maxCoeff() > sizeTolerance_) {
    std::ostringstream s;
    s.precision(4);
    s << spec.file << ": object '" << spec.name << "': built size " << size.x() << " x " << size.y() << " x "
      << size.z() << " m differs from " << (c.useReal ? "its catalogue size " : "dimensions ") << target.x() << " x "
      << target.y() << " x " << target.z() << " m by more than " << sizeTolerance_ * 100 << " %";
    throw Error(s.str());
  }
  return mesh;
}

void ObjectLibraryStage::buildObject(StageContext& ctx, const fs::path& file, AttributionRow& row) const {
  const std::string name = file.stem().string();
  const ObjectSpec spec = loadObjectSpec(file);
  ModelChoice c = chooseModel(spec);
  const std::string licence = c.useReal ? spec.real->licence : spec.licence;
  const std::string credit = c.useReal ? spec.real->creator : spec.attribution;
  // The size the model is built at: the catalogue's for a real model.
  const Vec3d target = c.useReal ? realSize(spec) : spec.dimensions;
  char dims[96];
  std::snprintf(dims, sizeof dims, "%.3f x %.3f x %.3f", target.x(), target.y(), target.z());
  char voxelText[48] = "";
  if (c.repairAt > 0) std::snprintf(voxelText, sizeof voxelText, ", remeshed watertight at %.2g mm", c.repairAt * 1000);
  row = {name,
         joinList(spec.roles),
         c.useReal ? "real (" + spec.real->package + ")" + voxelText : "procedural",
         dims,
         licence,
         credit};
  Hasher key = ctx.keyFor(name);
  key.file(file).text(c.useReal ? "real" : "procedural").text(c.repairNote);
  if (c.useReal && c.installed) key.file(c.realFile);
  if (ctx.reuse(name, key.hex())) return;

  const Mesh mesh = buildModel(spec, c);
  const MeshMeasures m = measure(mesh);
  const Vec3d size = boundsOf(mesh).size();
  const fs::path plyPath = ctx.dir() / (name + ".ply"), jsonPath = ctx.dir() / (name + ".json");
  writePly(plyPath, mesh);
  const nlohmann::json summary = {{"name", name},
                                  {"roles", spec.roles},
                                  {"description", spec.description},
                                  {"source", c.useReal ? "real" : "procedural"},
                                  {"source_file", c.useReal ? c.realFile.generic_string() : file.generic_string()},
                                  {"package", c.useReal ? spec.real->package : ""},
                                  {"licence", licence},
                                  {"attribution", credit},
                                  {"dimensions", {target.x(), target.y(), target.z()}},
                                  {"size", {size.x(), size.y(), size.z()}},
                                  {"voxel", spec.voxel},
                                  {"vertices", mesh.positions.size()},
                                  {"faces", mesh.faces.size()},
                                  {"area", m.area},
                                  {"volume", m.volume},
                                  {"closed", m.closed()},
                                  {"repair", c.repairNote},
                                  {"boundary_edges", m.boundaryEdges}};
  writeFileAtomic(jsonPath, summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  std::vector<std::pair<std::string, fs::path>> files = {{"mesh", plyPath}, {"summary", jsonPath}};
  if (spec.furniture) {
    const FurnitureModel furniture = furnitureOf(name, *spec.furniture, mesh);
    const fs::path furniturePath = ctx.dir() / (name + "_furniture.json");
    writeFurniture(furniturePath, furniture);
    files.emplace_back("furniture", furniturePath);
    std::map<std::string, int> counts;
    for (const auto& r : furniture.regions) ++counts[r.category + " " + r.shape];
    std::string found;
    for (const auto& [what, n] : counts) found += (found.empty() ? "" : ", ") + std::to_string(n) + " " + what;
    if (furniture.regions.empty()) warn(name + ": no afforded region found on the " + spec.furniture->kind);
    info(name + ": " + spec.furniture->kind + ", " + (found.empty() ? "no afforded region" : found));
  }
  ctx.done(name, key.hex(), files);
  char line[480];
  std::snprintf(line, sizeof line, "%s: %s%s, %.3f x %.3f x %.3f m, %.2f l, %s, %s", name.c_str(),
                c.useReal ? "real" : "procedural", c.repairNote.empty() ? "" : (", " + c.repairNote).c_str(), size.x(),
                size.y(), size.z(), m.volume * 1000,
                m.closed() ? "closed" : (std::to_string(m.boundaryEdges) + " open edges").c_str(), licence.c_str());
  info(line);
}

void ObjectLibraryStage::process(StageContext& ctx) {
  std::vector<fs::path> files;
  for (const auto& f : listObjectFiles(library_))
    if (matchesAny(f.stem().string(), objects_)) files.push_back(f);
  for (const auto& p : objects_)
    if (!isGlob(p) && std::none_of(files.begin(), files.end(), [&](const fs::path& f) { return f.stem() == p; }))
      ctx.fail(p, library_ + ": no object file " + p + ".yaml");
  info(std::to_string(files.size()) + " objects from " + library_);
  std::vector<AttributionRow> rows(files.size());
  Progress progress("[" + tag() + "] objects", files.size());
  parallelFor(std::size_t(0), files.size(), [&](std::size_t i) {
    ctx.guard(files[i].stem().string(), [&] { buildObject(ctx, files[i], rows[i]); });
    progress.advance();
  });
  writeFileAtomic(ctx.dir() / "ATTRIBUTION.md", attributionTable(rows));
}

}  // namespace aff
