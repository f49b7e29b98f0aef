#include "stages/train/train_stage.h"

#include <tbb/parallel_for.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "pipeline/core/error.h"
#include "pipeline/core/names.h"
#include "pipeline/engine/progress.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/descriptor_io.h"
#include "pipeline/io/ply.h"
#include "stages/train/interaction_tensor.h"

namespace aff {
namespace fs = std::filesystem;

StageInfo TrainStage::registration() {
  return {"train.interaction",
          "Computes each pair's Interaction Tensor (IBS, provenance vectors, weights, keypoints, orientations)", false,
          2, [] { return std::make_unique<TrainStage>(); }};
}

void TrainStage::declareOptions(OptionTable& o) {
  train_.declare(o);
  o.add("pairs", &pairs_, {}, "Pair names or shell globs; empty: every pair of the input.").selectsItems();
}

void TrainStage::checkOptions(StageCheck& check) {
  auto types = check.inputTypes();
  std::sort(types.begin(), types.end());
  if (types != std::vector<std::string>{"assets.objects", "assets.pairs"})
    check.inputError("needs two inputs, an assets.objects stage and an assets.pairs stage (got " +
                     (types.empty() ? std::string("none") : joinList(check.inputTypes())) + ")");
}

void TrainStage::process(StageContext& ctx) {
  const StageResult* objects = nullptr;
  const StageResult* pairs = nullptr;
  for (const auto& in : ctx.inputs()) (in.type == "assets.objects" ? objects : pairs) = &in;
  std::vector<const ItemRecord*> todo;
  for (const auto& item : pairs->items)
    if (item.ok() && matchesAny(item.name, pairs_)) todo.push_back(&item);
  info(std::to_string(todo.size()) + " pairs");
  Progress progress("[" + tag() + "] pairs", todo.size());
  // Per-pair timings go to timings.json beside the outputs, not into them, which stay byte-identical.
  std::vector<double> timings(todo.size(), -1.0);
  tbb::parallel_for(std::size_t(0), todo.size(), [&](std::size_t i) {
    const ItemRecord& item = *todo[i];
    ctx.guard(item.name, [&] {
      const auto t0 = std::chrono::steady_clock::now();
      const nlohmann::json pose = nlohmann::json::parse(readFile(ctx.resolve(*item.file("pose"))));
      const std::string query = pose.at("query"), scene = pose.at("scene"), category = pose.at("category");
      auto meshOf = [&](const std::string& name) -> const FileRecord& {
        const ItemRecord* o = objects->item(name);
        if (!o || !o->ok() || !o->file("mesh"))
          throw Error("object '" + name + "' is not in the output of stage '" + objects->tag + "'");
        return *o->file("mesh");
      };
      const FileRecord &queryMesh = meshOf(query), &sceneMesh = meshOf(scene);
      const std::string key =
          ctx.keyFor(item.name).text(item.file("pose")->hash).text(queryMesh.hash).text(sceneMesh.hash).hex();
      if (ctx.reuse(item.name, key)) return;

      Mat4d training;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) training(r, c) = pose.at("pose").at(std::size_t(r * 4 + c)).get<double>();
      Mesh q = readPly(ctx.resolve(queryMesh));
      transform(q, training);
      const Mesh s = readPly(ctx.resolve(sceneMesh));
      TrainOptions options = train_;
      options.seed = deriveSeed(ctx.seed(), item.name);
      Vec3f reference;
      const bool given = pose.contains("reference");
      if (given)
        reference = Vec3f(pose["reference"][0].get<float>(), pose["reference"][1].get<float>(),
                          pose["reference"][2].get<float>());
      const InteractionTensor it = computeInteractionTensor(q, s, options, given ? &reference : nullptr);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      timings[i] = seconds;

      const fs::path desc = ctx.dir() / (item.name + ".desc"), kp = ctx.dir() / (item.name + "_keypoints.ply"),
                     full = ctx.dir() / (item.name + "_it.ply"), meta = ctx.dir() / (item.name + ".json");
      writeDescriptor(desc, descriptorOf(it, item.name, category, query, training));
      // Keypoints in the scene object frame (reference added back), one block per orientation.
      std::vector<Vec3f> positions;
      PlyScalar px{"px", {}}, py{"py", {}}, pz{"pz", {}}, weight{"weight", {}}, orientation{"orientation", {}};
      const std::size_t n = it.selected.size();
      for (std::size_t k = 0; k < it.keypoints.size(); ++k) {
        const Keypoint& p = it.keypoints[k];
        positions.push_back(p.position + it.reference);
        px.values.push_back(p.provenance.x());
        py.values.push_back(p.provenance.y());
        pz.values.push_back(p.provenance.z());
        weight.values.push_back(p.weight);
        orientation.values.push_back(float(k / n));
      }
      writePointsPly(kp, positions, {px, py, pz, weight, orientation});
      PlyScalar fx{"px", {}}, fy{"py", {}}, fz{"pz", {}};
      for (const auto& p : it.provenance) {
        fx.values.push_back(p.x());
        fy.values.push_back(p.y());
        fz.values.push_back(p.z());
      }
      writePointsPly(full, it.ibs, {fx, fy, fz, {"weight", it.weights}});
      const nlohmann::json summary = {{"pair", item.name},
                                      {"category", category},
                                      {"query", query},
                                      {"scene", scene},
                                      {"query_mesh", queryMesh.path},
                                      {"scene_mesh", sceneMesh.path},
                                      {"training_pose", pose.at("pose")},
                                      {"reference", {it.reference.x(), it.reference.y(), it.reference.z()}},
                                      {"reference_given", given},
                                      {"rad", it.radius},
                                      {"query_bbox_diagonal", it.queryDiagonal},
                                      {"provenance_min", it.minProvenance},
                                      {"provenance_max", it.maxProvenance},
                                      {"query_samples", train_.querySamples},
                                      {"scene_samples", train_.sceneSamples},
                                      {"ibs_points", it.ibs.size()},
                                      {"keypoints", n},
                                      {"orientations", it.orientations},
                                      {"sampling", train_.weightedSampling ? "weighted" : "uniform"}};
      writeFileAtomic(meta, summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
      ctx.done(item.name, key, {{"descriptor", desc}, {"keypoints", kp}, {"tensor", full}, {"summary", meta}});
      char line[200];
      std::snprintf(line, sizeof line, "%s: %zu IBS points, %zu keypoints x %d, |p| %.4f..%.4f m, %.2f s",
                    item.name.c_str(), it.ibs.size(), n, it.orientations, it.minProvenance, it.maxProvenance, seconds);
      info(line);
    });
    progress.advance();
  });
  nlohmann::json perPair = nlohmann::json::object();
  double total = 0;
  for (std::size_t i = 0; i < todo.size(); ++i)
    if (timings[i] >= 0) perPair[todo[i]->name] = timings[i], total += timings[i];
  const nlohmann::json record = {{"note", "seconds per pair trained by the last run (pairs it skipped are absent)"},
                                 {"pairs", perPair},
                                 {"total_seconds", total}};
  writeFileAtomic(ctx.dir() / "timings.json", record.dump(2) + "\n");
}

}  // namespace aff
