#include "stages/scene/assign_stage.h"

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>

#include "pipeline/core/error.h"
#include "pipeline/core/names.h"
#include "pipeline/core/parallel.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/ply.h"
#include "pipeline/io/prediction_summary_json.h"
#include "pipeline/io/predictions_csv.h"
#include "pipeline/io/vdb_store.h"
#include "pipeline/spatial/point_box_index.h"
#include "pipeline/spatial/surface_sampling.h"

namespace aff {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* kSceneStage = "readers.scannet";
const char* kPredictStage = "predict.affordances";
const char* kObjectStage = "assets.objects";

// The query objects the scenes need, built once per stage run (in parallel) and shared by them.
class ObjectCache {
 public:
  ObjectCache(const StageContext& ctx, const StageResult& objects, const AssignOptions& options)
      : ctx_(ctx), objects_(objects), options_(options) {}

  void prepare(const std::vector<Prediction>& rows) {
    std::vector<std::string> missing;
    for (const auto& p : rows) {
      const std::string q = queryObjectOf(p.pair, p.category);
      if (!built_.count(q) && std::find(missing.begin(), missing.end(), q) == missing.end()) missing.push_back(q);
    }
    std::vector<Built> made(missing.size());
    parallelFor(std::size_t(0), missing.size(), [&](std::size_t i) {
      made[i].mesh = readPly(ctx_.resolve(meshFile(missing[i])));
      made[i].collision = std::make_unique<CollisionObject>(made[i].mesh, options_.voxel,
                                                            std::max(options_.penetrationDepth, options_.overlapDepth));
      for (const auto& p : sampleSurface(made[i].mesh, options_.surfaceSamples, 1).positions)
        made[i].surface.push_back(p.cast<double>());
    });
    for (std::size_t i = 0; i < missing.size(); ++i) built_[missing[i]] = std::move(made[i]);
  }
  AssignObject objectOf(const Prediction& p) const {
    const Built& b = built_.at(queryObjectOf(p.pair, p.category));
    return {b.collision.get(), &b.surface};
  }
  const Mesh& meshOf(const Prediction& p) const { return built_.at(queryObjectOf(p.pair, p.category)).mesh; }
  const FileRecord& meshFile(const std::string& name) const {
    const ItemRecord* item = objects_.item(name);
    if (!item || !item->ok() || !item->file("mesh"))
      throw Error("query object '" + name + "' is not in the output of stage '" + objects_.tag + "'");
    return *item->file("mesh");
  }

 private:
  struct Built {
    Mesh mesh;
    std::unique_ptr<CollisionObject> collision;
    std::vector<Vec3d> surface;
  };
  const StageContext& ctx_;
  const StageResult& objects_;
  const AssignOptions& options_;
  std::map<std::string, Built> built_;
};

// The scene mesh with every kept object at its pose in its category's colour.
Mesh assignedMesh(const Mesh& scene, const std::vector<Prediction>& kept, const ObjectCache& objects) {
  Mesh out = scene;
  if (out.colors.size() != out.positions.size()) out.colors.assign(out.positions.size(), Rgba8{200, 200, 200, 255});
  out.normals.clear();
  for (const auto& p : kept) {
    Mesh m = objects.meshOf(p);
    transform(m, p.pose);
    const auto base = std::uint32_t(out.positions.size());
    out.positions.insert(out.positions.end(), m.positions.begin(), m.positions.end());
    out.colors.insert(out.colors.end(), m.positions.size(), categoryColour(p.category));
    for (const auto& f : m.faces) out.faces.push_back({base + f[0], base + f[1], base + f[2]});
  }
  return out;
}

}  // namespace

StageInfo AssignStage::registration() {
  return {"scene.assign",
          "Chooses, per scene, the predictions that can all happen at once (best first, no collision with the "
          "scene or with each other, caps per pair and category) and places their objects",
          true, 1, [] { return std::make_unique<AssignStage>(); }};
}

void AssignStage::declareOptions(OptionTable& o) {
  assign_.declare(o);
  o.add("scenes", &scenes_, {}, "Scene names or shell globs; empty: every scene of the predictions.");
}

void AssignStage::checkOptions(StageCheck& check) {
  check.requireInputs("scene.assign", {kSceneStage, kPredictStage, kObjectStage});
}

void AssignStage::process(StageContext& ctx) {
  const StageResult& scenes = ctx.inputOfType(kSceneStage);
  const StageResult& predictions = ctx.inputOfType(kPredictStage);
  const StageResult& objects = ctx.inputOfType(kObjectStage);
  Hasher objectsKey = ctx.keyFor("objects");
  for (const auto& item : objects.items)
    if (item.ok() && item.file("mesh")) objectsKey.text(item.name).text(item.file("mesh")->hash);
  const std::string objectsHash = objectsKey.hex();
  ObjectCache cache(ctx, objects, assign_);
  std::vector<const ItemRecord*> items;
  for (const auto& item : predictions.items)
    if (item.ok() && item.file("predictions") && item.file("summary") && matchesAny(item.name, scenes_))
      items.push_back(&item);
  for (const ItemRecord* item : ctx.shardOf(items)) {
    const std::string& scene = item->name;
    const ItemRecord* read = scenes.item(scene);
    if (!read || !read->ok() || !read->file("points") || !read->file("mesh")) {
      ctx.fail(scene, "stage '" + scenes.tag + "' has no points and mesh for this scene");
      continue;
    }
    Hasher keyed = ctx.keyFor(scene);
    keyed.text(item->file("predictions")->hash)
        .text(item->file("summary")->hash)
        .text(read->file("points")->hash)
        .text(read->file("mesh")->hash)
        .text(objectsHash);
    const FileRecord* refined = item->file("refined");  // predict's refined near misses, if any
    if (refined) keyed.text(refined->hash);
    const std::string key = keyed.hex();
    if (ctx.reuse(scene, key)) continue;
    ctx.guard(scene, [&] {
      const PredictionSummary summary = readPredictionSummary(ctx.resolve(*item->file("summary")));
      // The table's matches: rows at its stage's threshold (lower rows are there for ROC curves).
      const double from = std::max(summary.threshold, assign_.minScore);
      std::vector<Prediction> rows;
      forEachPrediction(ctx.resolve(*item->file("predictions")), [&](const Prediction& p) {
        if (p.score >= from) rows.push_back(p);
      });
      if (refined)
        forEachPrediction(ctx.resolve(*refined), [&](const Prediction& p) {
          if (p.score >= from) rows.push_back(p);
        });
      cache.prepare(rows);
      const std::vector<Vec3f> points = readScenePoints(ctx.resolve(*read->file("points"))).points.positions;
      const PointBoxIndex index(points, 0.05);
      AssignOptions options = assign_;
      options.minScore = from;
      const AssignResult r = assignPredictions(
          rows, [&](const Prediction& p) { return cache.objectOf(p); }, index, points, options);
      std::vector<Prediction> kept;
      json keptJson = json::array();
      for (std::size_t i : r.kept) {
        kept.push_back(rows[i]);
        keptJson.push_back({{"pair", rows[i].pair},
                            {"category", rows[i].category},
                            {"test_point", rows[i].testPoint},
                            {"orientation", rows[i].orientation},
                            {"score", rows[i].score}});
      }
      const fs::path csv = ctx.dir() / (scene + "_assigned.csv"), ply = ctx.dir() / (scene + "_assigned.ply"),
                     meta = ctx.dir() / (scene + ".json");
      writePredictionsCsv(csv, kept);
      writePly(ply, assignedMesh(readPly(ctx.resolve(*read->file("mesh"))), kept, cache));
      const json summaryJson = {
          {"scene", scene},
          {"from_score", from},
          {"considered", r.considered},
          {"kept", kept.size()},
          {"kept_per_category", r.keptPerCategory},
          {"rejected",
           {{"scene_collision", r.rejectedScene}, {"object_overlap", r.rejectedObject}, {"cap", r.rejectedCap}}},
          {"assigned", keptJson}};
      writeFileAtomic(meta, summaryJson.dump(2) + "\n");
      ctx.done(scene, key, {{"assigned", csv}, {"mesh", ply}, {"summary", meta}});
      info(scene + ": " + std::to_string(kept.size()) + " of " + std::to_string(r.considered) +
           " predictions placed (" + std::to_string(r.rejectedScene) + " collide with the scene, " +
           std::to_string(r.rejectedObject) + " with a placed object, " + std::to_string(r.rejectedCap) +
           " over a cap)");
    });
  }
}

}  // namespace aff
