#include "stages/train/train_stage.h"

#include <chrono>
#include <cstring>
#include <nlohmann/json.hpp>
#include <optional>

#include "pipeline/core/error.h"
#include "pipeline/core/names.h"
#include "pipeline/core/parallel.h"
#include "pipeline/engine/progress.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/descriptor_io.h"
#include "pipeline/io/pair_pose_json.h"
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

namespace {

// What a pair's training reads: its pose record and the two objects' meshes.
struct PairInputs {
  std::string query, scene, category;
  Mat4d pose = Mat4d::Identity();
  std::optional<Vec3f> reference;
  std::optional<PairFocus> focus;
  bool floor = false;
  const FileRecord* queryMesh = nullptr;
  const FileRecord* sceneMesh = nullptr;
};

PairInputs pairInputs(const StageContext& ctx, const StageResult& objects, const ItemRecord& item) {
  const PairPose pose = readPairPose(ctx.resolve(*item.file("pose")));
  PairInputs in;
  in.query = pose.query;
  in.scene = pose.scene;
  in.category = pose.category;
  in.pose = pose.pose;
  if (pose.reference) in.reference = pose.reference->cast<float>();
  in.focus = pose.focus;
  in.floor = pose.floor;
  auto meshOf = [&](const std::string& name) {
    const ItemRecord* o = objects.item(name);
    if (!o || !o->ok() || !o->file("mesh"))
      throw Error("object '" + name + "' is not in the output of stage '" + objects.tag + "'");
    return o->file("mesh");
  };
  in.queryMesh = meshOf(in.query);
  in.sceneMesh = meshOf(in.scene);
  return in;
}

// `<pair>_keypoints.ply`: the keypoints in the scene object frame (reference added back), one block
// per orientation, with provenance, weight and orientation as scalar fields.
void writeKeypointsPly(const fs::path& path, const InteractionTensor& it) {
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
  writePointsPly(path, positions, {px, py, pz, weight, orientation});
}

// `<pair>_it.ply`: every IBS point with its provenance vector and weight.
void writeTensorPly(const fs::path& path, const InteractionTensor& it) {
  PlyScalar fx{"px", {}}, fy{"py", {}}, fz{"pz", {}};
  for (const auto& p : it.provenance) {
    fx.values.push_back(p.x());
    fy.values.push_back(p.y());
    fz.values.push_back(p.z());
  }
  writePointsPly(path, it.ibs, {fx, fy, fz, {"weight", it.weights}});
}

}  // namespace

double TrainStage::trainPair(StageContext& ctx, const StageResult& objects, const ItemRecord& item) const {
  const auto t0 = std::chrono::steady_clock::now();
  const PairInputs in = pairInputs(ctx, objects, item);
  const std::string key =
      ctx.keyFor(item.name).text(item.file("pose")->hash).text(in.queryMesh->hash).text(in.sceneMesh->hash).hex();
  if (ctx.reuse(item.name, key)) return -1;

  Mesh q = readPly(ctx.resolve(*in.queryMesh));
  transform(q, in.pose);
  const Mesh s = readPly(ctx.resolve(*in.sceneMesh));
  TrainOptions options = train_;
  options.seed = deriveSeed(ctx.seed(), item.name);
  const InteractionTensor it = computeInteractionTensor(q, s, options, in.reference ? &*in.reference : nullptr,
                                                        in.focus ? &*in.focus : nullptr, in.floor);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const fs::path desc = ctx.dir() / (item.name + ".desc"), kp = ctx.dir() / (item.name + "_keypoints.ply"),
                 full = ctx.dir() / (item.name + "_it.ply"), meta = ctx.dir() / (item.name + ".json");
  writeDescriptor(desc, descriptorOf(it, item.name, in.category, in.query, in.pose));
  writeKeypointsPly(kp, it);
  writeTensorPly(full, it);
  std::vector<double> pose;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) pose.push_back(in.pose(r, c));
  nlohmann::json summary = {{"pair", item.name},
                            {"category", in.category},
                            {"query", in.query},
                            {"scene", in.scene},
                            {"query_mesh", in.queryMesh->path},
                            {"scene_mesh", in.sceneMesh->path},
                            {"training_pose", pose},
                            {"reference", {it.reference.x(), it.reference.y(), it.reference.z()}},
                            {"reference_given", in.reference.has_value()},
                            {"rad", it.radius},
                            {"query_bbox_diagonal", it.queryDiagonal},
                            {"provenance_min", it.minProvenance},
                            {"provenance_max", it.maxProvenance},
                            {"query_samples", train_.querySamples},
                            {"scene_samples", train_.sceneSamples},
                            {"ibs_points", it.ibs.size()},
                            {"keypoints", it.selected.size()},
                            {"orientations", it.orientations},
                            {"sampling", train_.weightedSampling ? "weighted" : "uniform"}};
  if (in.focus && train_.focus)
    summary["focus"] = {{"center", {in.focus->center.x(), in.focus->center.y(), in.focus->center.z()}},
                        {"radius", in.focus->radius},
                        {"share", in.focus->share},
                        {"clip_radius", it.focusClip},
                        {"ibs_points", it.focusPoints},
                        {"keypoints", it.focusKeypoints},
                        {"stream_samples", it.streamSamples}};
  if (it.probeSamples > 0)
    summary["focus"]["probe"] = {{"top", {in.focus->probeTop.x(), in.focus->probeTop.y(), in.focus->probeTop.z()}},
                                 {"length", in.focus->probeLength},
                                 {"radius", in.focus->probeRadius},
                                 {"share", in.focus->probeShare},
                                 {"samples", it.probeSamples},
                                 {"ibs_points", it.probePoints},
                                 {"keypoints", it.probeKeypoints}};
  if (it.floorSamples > 0) summary["floor"] = {{"samples", it.floorSamples}, {"keypoints", it.floorKeypoints}};
  writeFileAtomic(meta, summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  ctx.done(item.name, key, {{"descriptor", desc}, {"keypoints", kp}, {"tensor", full}, {"summary", meta}});
  char line[300];
  std::snprintf(line, sizeof line, "%s: %zu IBS points, %zu keypoints x %d, |p| %.4f..%.4f m, %.2f s",
                item.name.c_str(), it.ibs.size(), it.selected.size(), it.orientations, it.minProvenance,
                it.maxProvenance, seconds);
  if (it.focusClip > 0)
    std::snprintf(line + std::strlen(line), sizeof line - std::strlen(line),
                  "; focus: %zu keypoints of %zu IBS points there", it.focusKeypoints, it.focusPoints);
  if (it.probeSamples > 0)
    std::snprintf(line + std::strlen(line), sizeof line - std::strlen(line), "; probe: %zu keypoints of %zu IBS points",
                  it.probeKeypoints, it.probePoints);
  if (it.floorSamples > 0)
    std::snprintf(line + std::strlen(line), sizeof line - std::strlen(line), "; floor: %zu keypoints on it",
                  it.floorKeypoints);
  info(line);
  return seconds;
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
  parallelFor(std::size_t(0), todo.size(), [&](std::size_t i) {
    ctx.guard(todo[i]->name, [&] { timings[i] = trainPair(ctx, *objects, *todo[i]); });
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
