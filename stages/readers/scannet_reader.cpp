#include "stages/readers/scannet_reader.h"

#include <tbb/blocked_range.h>

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "pipeline/core/error.h"
#include "pipeline/core/names.h"
#include "pipeline/core/parallel.h"
#include "pipeline/engine/progress.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/groundtruth_json.h"
#include "pipeline/io/ply.h"
#include "pipeline/io/scannet.h"
#include "pipeline/io/vdb_store.h"
#include "pipeline/spatial/voxel_downsample.h"

namespace aff {
namespace fs = std::filesystem;

namespace {
// Upstream stage types whose items are ScanNet scene folders.
const std::vector<std::string> kSceneSources = {"synthesize.scenes"};
}  // namespace

struct ScanNetReader::Source {
  std::string scene;
  fs::path mesh;
  std::optional<fs::path> meta;   // <scene>.txt, when present
  std::optional<fs::path> truth;  // <scene>_groundtruth.json, when present
  std::string key;
};

StageInfo ScanNetReader::registration() {
  return {"readers.scannet",
          "Reads ScanNet scene folders and stores each scene as an OpenVDB points grid plus its mesh", true, 1,
          [] { return std::make_unique<ScanNetReader>(); }};
}

void ScanNetReader::declareOptions(OptionTable& o) {
  o.add("root", &root_, "",
        "Folder holding ScanNet scene folders (sceneXXXX_YY/). Leave empty when the stage reads the scenes of an "
        "input stage such as synthesize.scenes.")
      .selectsItems();
  o.add("scenes", &scenes_, {}, "Scene names or shell globs (scene00*_00); empty: every sceneXXXX_YY folder.")
      .selectsItems();
  o.add("mesh", &mesh_, "clean_2",
        "Which mesh to read: clean_2 (the decimated _vh_clean_2.ply) or clean (_vh_clean.ply).")
      .oneOf({"clean_2", "clean"});
  o.add("align", &align_, true, "Apply axisAlignment from <scene>.txt (scenes without one are read as they are).");
  o.add("voxel_size", &voxelSize_, 0.01,
        "Voxel size in metres of the stored point set: one point per voxel, the points in a voxel merged.")
      .atLeast(0.0001)
      .atMost(1);
  o.add("max_extent", &maxExtent_, 1000.0,
        "Every vertex of a scene (after alignment) must lie within this many metres of the origin: a scene beyond "
        "it (coordinates in millimetres, corrupt values near 1e20) fails with a message instead of being merged "
        "into a few points or taking gigabytes.")
      .greaterThan(0)
      .atMost(1e7);
  o.add("max_mesh_mb", &maxMeshMb_, 2048.0,
        "A scene whose mesh file is larger than this many megabytes fails with a message naming the bound before "
        "it is read (reading takes about three times the file's size in memory; ScanNet's _vh_clean_2 meshes are "
        "5-30 MB, the full _vh_clean up to about 300 MB).")
      .greaterThan(0);
  o.add("max_points", &maxPoints_, std::int64_t(20000000),
        "A scene with more stored points than this (after voxel merging) fails with a message naming the bound: "
        "prediction's indices take about 0.8 KB per point (820 MB for 1M points), so the default keeps a scene "
        "within about 16 GB.")
      .atLeast(1);
}

void ScanNetReader::checkOptions(StageCheck& check) {
  const bool hasInput = !check.inputTypes().empty();
  if (!hasInput && root_.empty())
    check.error("root",
                "required when the stage has no input (allowed: a folder holding ScanNet scene folders; "
                "on the command line: --set stages." +
                    tag() + ".options.root=FOLDER)");
  if (hasInput && !root_.empty())
    check.error("root",
                "'" + root_ + "' is given but the stage also reads its input stage's scenes; give one or the other");
  for (const auto& t : check.inputTypes())
    if (std::find(kSceneSources.begin(), kSceneSources.end(), t) == kSceneSources.end())
      check.inputError("a " + t + " stage does not produce scene folders (allowed: " + joinList(kSceneSources) + ")");
}

void ScanNetReader::process(StageContext& ctx) {
  const ScanNetMesh which = mesh_ == "clean" ? ScanNetMesh::Clean : ScanNetMesh::Clean2;
  std::vector<Source> sources;
  if (ctx.inputs().empty()) {
    for (const auto& scene : findScenes(root_, scenes_)) {
      Source s;
      s.scene = scene;
      const fs::path folder = fs::path(root_) / scene;
      s.mesh = scanNetMeshPath(folder, scene, which);
      // Never throwing here: a folder that cannot be followed (a symlink loop, a name too long, one
      // that cannot be searched) fails as its scene, in readScene, and the others are read.
      std::error_code ec;
      if (fs::exists(folder / (scene + ".txt"), ec)) s.meta = folder / (scene + ".txt");
      if (fs::exists(folder / groundTruthFileName(scene), ec)) s.truth = folder / groundTruthFileName(scene);
      sources.push_back(std::move(s));
    }
  } else {
    const std::string role = mesh_ == "clean" ? "mesh_clean" : "mesh";
    for (const auto& input : ctx.inputs())
      for (const auto& item : input.items) {
        if (!item.ok()) continue;
        if (!matchesAny(item.name, scenes_)) continue;
        const FileRecord* mesh = item.file(role);
        if (!mesh) {
          ctx.fail(item.name, "input '" + input.tag + "' has no " + role + " file for this scene");
          continue;
        }
        Source s;
        s.scene = item.name;
        s.mesh = ctx.resolve(*mesh);
        Hasher h = ctx.keyFor(s.scene);
        h.text(mesh->hash);
        if (const FileRecord* meta = item.file("meta")) {
          s.meta = ctx.resolve(*meta);
          h.text(meta->hash);
        }
        if (const FileRecord* truth = item.file("groundtruth")) {
          s.truth = ctx.resolve(*truth);
          h.text("groundtruth").text(truth->hash);
        }
        s.key = h.hex();
        sources.push_back(std::move(s));
      }
    for (const auto& p : scenes_)
      if (std::none_of(sources.begin(), sources.end(), [&](const Source& s) { return matchesAny(s.scene, {p}); }))
        ctx.fail(p, "scenes: '" + p + "' matches no scene of the input stage");
  }
  const std::vector<Source> mine = ctx.shardOf(std::move(sources));
  info(std::to_string(mine.size()) + " scenes" + (ctx.shard().count > 1 ? " in shard " + ctx.shard().str() : ""));
  Progress progress("[" + tag() + "] scenes", mine.size());
  // Scenes are independent, each written to its own files: read them in parallel.
  parallelFor(tbb::blocked_range<std::size_t>(0, mine.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      ctx.guard(mine[i].scene, [&] { readScene(ctx, mine[i]); });
      progress.advance();
    }
  });
}

std::string ScanNetReader::passOnGroundTruth(const Source& source, const SceneGroundTruth* read, bool inAlignedFrame,
                                             const fs::path& dir,
                                             std::vector<std::pair<std::string, fs::path>>& files) const {
  if (!read) return "none";
  const SceneGroundTruth& truth = *read;
  if (truth.scene != source.scene)
    warn(source.scene + ": " + source.truth->string() + " describes scene '" + truth.scene + "'");
  if (!inAlignedFrame) {
    warn(source.scene +
         ": the ground truth is in the aligned frame but the points are not (align: false); it is "
         "not passed on");
    return "not passed on (align: false)";
  }
  const fs::path copy = dir / groundTruthFileName(source.scene);
  writeFileAtomic(copy, readFile(*source.truth));
  files.emplace_back("groundtruth", copy);
  return std::to_string(truth.surfaces.size()) + " afforded surfaces, " + std::to_string(truth.libraryObjects.size()) +
         " library objects";
}

void ScanNetReader::readScene(StageContext& ctx, const Source& source) {
  std::string key = source.key;
  if (key.empty()) {
    std::error_code ec;
    if (!fs::exists(source.mesh, ec) && !ec) throw Error(source.mesh.string() + ": mesh file does not exist");
    // Hashing asks first whether each is a regular file: a loop, a FIFO or /dev/zero is named.
    Hasher h = ctx.keyFor(source.scene);
    h.file(source.mesh);
    if (source.meta) h.file(*source.meta);
    if (source.truth) h.text("groundtruth").file(*source.truth);
    key = h.hex();
  }
  if (ctx.reuse(source.scene, key)) return;

  // The ground truth is read in full before any work, so that a malformed one fails the scene at once
  // and a later stage never meets it; it is passed on as it is.
  std::optional<SceneGroundTruth> truth;
  if (source.truth) truth = readGroundTruth(*source.truth);
  if (const double mb = double(fs::file_size(source.mesh)) / 1e6; mb > maxMeshMb_) {
    char text[200];
    std::snprintf(text, sizeof text, ": the mesh file is %.1f MB, beyond max_mesh_mb (%g MB)", mb, maxMeshMb_);
    throw Error(source.mesh.string() + text + "; raise it if the machine has about three times that in memory");
  }
  Mesh mesh = readPly(source.mesh);
  if (mesh.positions.empty()) throw Error(source.mesh.string() + ": the mesh has no vertices");
  SceneMeta meta;
  if (source.meta) meta = readSceneMeta(*source.meta);
  const bool aligned = align_ && meta.axisAlignment.has_value();
  if (aligned) transform(mesh, *meta.axisAlignment);
  if (align_ && !meta.axisAlignment)
    warn(source.scene + ": no axisAlignment in " + (source.meta ? source.meta->string() : "(no .txt file)") +
         "; the mesh is used as it is");

  double reach = 0;
  for (const auto& p : mesh.positions) reach = std::max(reach, double(p.cwiseAbs().maxCoeff()));
  if (reach > maxExtent_) {
    char text[160];
    std::snprintf(text, sizeof text, ": a vertex lies %.3g m from the origin%s, beyond max_extent (%g m)", reach,
                  aligned ? " after alignment" : "", maxExtent_);
    throw Error(source.mesh.string() + text + "; is the mesh in metres?");
  }
  const PointCloud points = voxelDownsample(mesh, voxelSize_);
  if (std::int64_t(points.size()) > maxPoints_) {
    char text[240];
    std::snprintf(text, sizeof text,
                  ": %zu points at voxel_size %g m, beyond max_points (%lld); raise voxel_size, or max_points if the "
                  "machine has about 0.8 KB per point for prediction",
                  points.size(), voxelSize_, static_cast<long long>(maxPoints_));
    throw Error(source.mesh.string() + text);
  }
  const Aabb box = boundsOf(mesh);
  const fs::path vdbPath = ctx.dir() / (source.scene + ".vdb");
  const fs::path meshPath = ctx.dir() / (source.scene + "_mesh.ply");
  const fs::path summaryPath = ctx.dir() / (source.scene + ".json");
  writeScenePoints(vdbPath, points, voxelSize_);
  writePly(meshPath, mesh);

  nlohmann::json summary = {{"scene", source.scene},
                            {"source_mesh", source.mesh.filename().string()},
                            {"vertices", mesh.positions.size()},
                            {"faces", mesh.faces.size()},
                            {"stored_points", points.size()},
                            {"voxel_size", voxelSize_},
                            {"bbox_min", {box.min.x(), box.min.y(), box.min.z()}},
                            {"bbox_max", {box.max.x(), box.max.y(), box.max.z()}},
                            {"aligned", aligned},
                            {"scene_type", meta.sceneType}};
  if (meta.axisAlignment) {
    std::vector<double> m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m.push_back((*meta.axisAlignment)(r, c));
    summary["axis_alignment"] = m;
  }
  writeFileAtomic(summaryPath, summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  std::vector<std::pair<std::string, fs::path>> files = {
      {"points", vdbPath}, {"mesh", meshPath}, {"summary", summaryPath}};
  const std::string truthNote =
      passOnGroundTruth(source, truth ? &*truth : nullptr, aligned || !meta.axisAlignment, ctx.dir(), files);
  ctx.done(source.scene, key, files);
  info(source.scene + ": " + std::to_string(mesh.positions.size()) + " vertices, " + std::to_string(mesh.faces.size()) +
       " faces, " + std::to_string(points.size()) + " stored points, bbox " + formatBox(box) +
       ", ground truth: " + truthNote);
}

}  // namespace aff
