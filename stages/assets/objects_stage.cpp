#include "stages/assets/objects_stage.h"

#include <tbb/parallel_for.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "pipeline/core/error.h"
#include "pipeline/core/mesh_measures.h"
#include "pipeline/core/names.h"
#include "pipeline/engine/progress.h"
#include "pipeline/io/atomic_file.h"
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

void ObjectLibraryStage::process(StageContext& ctx) {
  std::vector<fs::path> files;
  for (const auto& f : listObjectFiles(library_)) {
    const std::string name = f.stem().string();
    if (matchesAny(name, objects_)) files.push_back(f);
  }
  for (const auto& p : objects_)
    if (!isGlob(p) && std::none_of(files.begin(), files.end(), [&](const fs::path& f) { return f.stem() == p; }))
      ctx.fail(p, library_ + ": no object file " + p + ".yaml");
  info(std::to_string(files.size()) + " objects from " + library_);

  struct Row {
    std::string name, roles, source, size, licence, attribution;
  };
  std::vector<Row> rows(files.size());
  Progress progress("[" + tag() + "] objects", files.size());
  tbb::parallel_for(std::size_t(0), files.size(), [&](std::size_t i) {
    const std::string name = files[i].stem().string();
    ctx.guard(name, [&] {
      const ObjectSpec spec = loadObjectSpec(files[i]);
      // Which model: the real one where asked for and available, the procedural one otherwise.
      const fs::path realFile = spec.real ? realModelFile(*spec.real, models_) : fs::path();
      std::error_code ec;
      const bool installed = spec.real && fs::is_regular_file(realFile, ec);
      bool useReal = spec.real && (source_ == "real" || (source_ == "auto" && installed));
      if (source_ == "auto" && spec.real && !installed)
        info(name + ": real model " + realFile.string() + " is not installed; using the procedural model");
      // Real models are quick to load and measure; do it now, so that one whose faces enclose no
      // volume (inconsistently oriented, or a bare shell) and is not to be repaired gives way to the
      // procedural model before the licence and the key are chosen. The repair itself waits until
      // the item is known to be out of date.
      Mesh real;
      std::string repairNote;
      double repairAt = 0;
      if (useReal) {
        real = buildReal(spec, models_);
        const MeshMeasures raw = measure(real);
        if (repair_ && !(raw.closed() && raw.volume > 0)) {
          repairAt = repairVoxel(boundsOf(real).size(), repairVoxels_);
          char note[160];
          std::snprintf(note, sizeof note, "repaired (%zu open, %zu non-manifold edges, %.3g l) at %.2g mm",
                        raw.boundaryEdges, raw.nonManifoldEdges, raw.volume * 1000, repairAt * 1000);
          repairNote = note;
        } else if (!(raw.volume > 0)) {
          char litres[32];
          std::snprintf(litres, sizeof litres, "%.3g", raw.volume * 1000);
          warn(name + ": real model " + realFile.string() + " encloses no volume (" + litres +
               " l); using the procedural model");
          useReal = false;
        }
      }
      const std::string licence = useReal ? spec.real->licence : spec.licence;
      const std::string credit = useReal ? spec.real->creator : spec.attribution;
      // The size the model is built at: the catalogue's for a real model.
      const Vec3d built = useReal ? realSize(spec) : spec.dimensions;
      char dims[96];
      std::snprintf(dims, sizeof dims, "%.3f x %.3f x %.3f", built.x(), built.y(), built.z());
      char voxelText[48] = "";
      if (repairAt > 0) std::snprintf(voxelText, sizeof voxelText, ", remeshed watertight at %.2g mm", repairAt * 1000);
      rows[i] = {name,
                 joinList(spec.roles),
                 useReal ? "real (" + spec.real->package + ")" + voxelText : "procedural",
                 dims,
                 licence,
                 credit};
      Hasher key = ctx.keyFor(name);
      key.file(files[i]).text(useReal ? "real" : "procedural").text(repairNote);
      if (useReal && installed) key.file(realFile);
      const fs::path plyPath = ctx.dir() / (name + ".ply"), jsonPath = ctx.dir() / (name + ".json");
      if (ctx.reuse(name, key.hex())) return;
      if (repairAt > 0) {
        real = repairReal(real, repairAt);
        // The remeshed surface is closed and faces outwards by construction; a model too thin for
        // the voxel could still come back empty.
        if (!(measure(real).volume > 0))
          throw Error(realFile.string() + ": the watertight repair of the real model of '" + name +
                      "' left no volume; use source: procedural");
      }
      const Mesh mesh = useReal ? std::move(real) : buildProcedural(spec);
      const MeshMeasures m = measure(mesh);
      const Vec3d size = boundsOf(mesh).size();
      const Vec3d target = useReal ? realSize(spec) : spec.dimensions;
      const Vec3d deviation = (size - target).cwiseQuotient(target);
      if (deviation.cwiseAbs().maxCoeff() > sizeTolerance_) {
        std::ostringstream s;
        s.precision(4);
        s << spec.file << ": object '" << name << "': built size " << size.x() << " x " << size.y() << " x " << size.z()
          << " m differs from " << (useReal ? "its catalogue size " : "dimensions ") << target.x() << " x "
          << target.y() << " x " << target.z() << " m by more than " << sizeTolerance_ * 100 << " %";
        throw Error(s.str());
      }
      writePly(plyPath, mesh);
      const nlohmann::json summary = {{"name", name},
                                      {"roles", spec.roles},
                                      {"description", spec.description},
                                      {"source", useReal ? "real" : "procedural"},
                                      {"source_file", useReal ? realFile.generic_string() : files[i].generic_string()},
                                      {"package", useReal ? spec.real->package : ""},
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
                                      {"repair", repairNote},
                                      {"boundary_edges", m.boundaryEdges}};
      writeFileAtomic(jsonPath, summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
      ctx.done(name, key.hex(), {{"mesh", plyPath}, {"summary", jsonPath}});
      char line[480];
      std::snprintf(line, sizeof line, "%s: %s%s, %.3f x %.3f x %.3f m, %.2f l, %s, %s", name.c_str(),
                    useReal ? "real" : "procedural", repairNote.empty() ? "" : (", " + repairNote).c_str(), size.x(),
                    size.y(), size.z(), m.volume * 1000,
                    m.closed() ? "closed" : (std::to_string(m.boundaryEdges) + " open edges").c_str(), licence.c_str());
      info(line);
    });
    progress.advance();
  });

  std::string attribution =
      "# Attribution\n\nThe object library built by this run: source, real size (metres, x y z) and licence.\n\n";
  attribution += "| object | roles | source | size | licence | attribution |\n|---|---|---|---|---|---|\n";
  for (const auto& r : rows)
    if (!r.name.empty())
      attribution += "| " + r.name + " | " + r.roles + " | " + r.source + " | " + r.size + " | " + r.licence + " | " +
                     (r.attribution.empty() ? "-" : r.attribution) + " |\n";
  const fs::path attributionPath = ctx.dir() / "ATTRIBUTION.md";
  writeFileAtomic(attributionPath, attribution);
}

}  // namespace aff
