#include "stages/render/render_audit_stage.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "pipeline/core/error.h"
#include "pipeline/core/hash.h"
#include "pipeline/core/names.h"
#include "pipeline/core/prediction.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/ply.h"
#include "pipeline/io/predictions_csv.h"
#include "pipeline/io/verdicts_csv.h"

namespace aff {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* kSceneStage = "readers.scannet";
const char* kEvaluateStage = "evaluate.affordances";
const char* kPredictStage = "predict.affordances";
const char* kObjectStage = "assets.objects";

// A judged prediction of the sample, with where its pose is.
struct Pick {
  JudgedRow row;
  bool refined = false;  // from the refined matches' table
};

std::string fixed3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

json readJsonFile(const fs::path& path) {
  try {
    return json::parse(readFile(path));
  } catch (const json::exception& e) {
    throw Error(path.string() + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace

StageInfo RenderAuditStage::registration() {
  return {"render.audit",
          "Renders a seeded sample of the oracle's verdicts, every category and verdict, as close-ups for a person "
          "to check",
          false, 1, [] { return std::make_unique<RenderAuditStage>(); }};
}

void RenderAuditStage::declareOptions(OptionTable& o) {
  settings_.width = 640;
  settings_.height = 480;
  settings_.declare(o);
  o.add("run", &run_, "",
        "The prediction stage whose verdicts are sampled (its tag); empty: the evaluation's first agglomerated run.");
  o.add("per_group", &perGroup_, 4, "Predictions rendered for every category and verdict (valid, each reason).")
      .atLeast(1)
      .atMost(100);
  o.add("scenes", &scenes_, {}, "Scene names or shell globs the sample is drawn from; empty: every scene.");
}

void RenderAuditStage::checkOptions(StageCheck& check) {
  check.requireInputs("render.audit", {kEvaluateStage, kSceneStage, kPredictStage, kObjectStage});
}

void RenderAuditStage::process(StageContext& ctx) {
  const StageResult& evaluation = ctx.inputOfType(kEvaluateStage);
  const StageResult& scenes = ctx.inputOfType(kSceneStage);
  const StageResult& predictions = ctx.inputOfType(kPredictStage);
  const StageResult& objects = ctx.inputOfType(kObjectStage);
  const ItemRecord* judged = evaluation.item("evaluation");
  if (!judged || !judged->ok() || !judged->file("summary"))
    throw Error("stage '" + evaluation.tag + "' has no evaluation to audit");
  const json summary = readJsonFile(ctx.resolve(*judged->file("summary")));
  std::string run = run_;
  if (run.empty())
    for (const auto& [tag, r] : summary.at("runs").items())
      if (run.empty() && r.value("mode", "") == "agglomerated") run = tag;
  if (run.empty() || !summary.at("runs").contains(run))
    throw Error("stage '" + evaluation.tag + "' judged no prediction run '" + run + "' (options.run)");
  if (run != predictions.tag)
    throw Error("the prediction input is '" + predictions.tag + "' but the audited run is '" + run +
                "' (options.run: give the prediction stage whose verdicts are audited)");
  const double threshold = summary.value("threshold", 0.7);

  // Every judged prediction at or above the threshold, by category and verdict, in file order.
  Hasher key = ctx.keyFor("audit");
  key.text(run).text(judged->file("summary")->hash);
  std::map<std::string, std::vector<Pick>> groups;
  // The run's tables by their roles, oracle_<run>_<scene> and ..._refined: named from the scenes,
  // since a run's tag may begin another's (predict, predict_single).
  for (const auto& sceneItem : scenes.items) {
    if (!sceneItem.ok() || !matchesAny(sceneItem.name, scenes_)) continue;
    for (const bool refined : {false, true}) {
      const FileRecord* f = judged->file("oracle_" + run + "_" + sceneItem.name + (refined ? "_refined" : ""));
      if (!f) continue;
      key.text(f->role).text(f->hash);
      for (auto& row : readVerdictsCsv(ctx.resolve(*f)))
        // Those that landed on an afforded place apart: a category's predictions are mostly on
        // the floor, and a sample of all would show few on the furniture.
        if (row.score >= threshold) {
          const std::string group = row.category + "/" + row.reason + (row.landsOn.empty() ? "" : "/landed");
          groups[group].push_back({std::move(row), refined});
        }
    }
  }
  for (const auto& item : objects.items)
    if (item.ok() && item.file("mesh")) key.text(item.name).text(item.file("mesh")->hash);
  const std::string itemKey = key.hex();
  if (ctx.reuse("audit", itemKey)) return;

  // The sample: a seeded shuffle of each group, its first per_group.
  std::mt19937_64 rng(deriveSeed(ctx.seed(), "audit/" + run));
  std::vector<std::pair<std::string, std::vector<Pick>>> sample;
  for (auto& [group, picks] : groups) {
    std::vector<std::size_t> order(picks.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    const std::size_t n = std::min(order.size(), std::size_t(perGroup_));
    for (std::size_t i = 0; i < n; ++i) {
      std::uniform_int_distribution<std::size_t> pick(i, order.size() - 1);
      std::swap(order[i], order[pick(rng)]);
    }
    std::vector<Pick> chosen;
    for (std::size_t i = 0; i < n; ++i) chosen.push_back(picks[order[i]]);
    sample.emplace_back(group, std::move(chosen));
  }

  std::map<std::string, Mesh> sceneMeshes, queryMeshes;
  std::map<std::string, std::vector<Prediction>> tables;  // by scene (+ "_refined")
  auto sceneMesh = [&](const std::string& scene) -> const Mesh& {
    auto it = sceneMeshes.find(scene);
    if (it != sceneMeshes.end()) return it->second;
    const ItemRecord* item = scenes.item(scene);
    if (!item || !item->ok() || !item->file("mesh"))
      throw Error("stage '" + scenes.tag + "' has no mesh for scene " + scene);
    return sceneMeshes.emplace(scene, readPly(ctx.resolve(*item->file("mesh")))).first->second;
  };
  auto queryMesh = [&](const std::string& name) -> const Mesh& {
    auto it = queryMeshes.find(name);
    if (it != queryMeshes.end()) return it->second;
    const ItemRecord* item = objects.item(name);
    if (!item || !item->ok() || !item->file("mesh"))
      throw Error("query object '" + name + "' is not in the output of stage '" + objects.tag + "'");
    return queryMeshes.emplace(name, readPly(ctx.resolve(*item->file("mesh")))).first->second;
  };
  auto poseOf = [&](const Pick& p) -> const Prediction& {
    const std::string table = p.row.scene + (p.refined ? "_refined" : "");
    auto it = tables.find(table);
    if (it == tables.end()) {
      const ItemRecord* item = predictions.item(p.row.scene);
      const FileRecord* f = item && item->ok() ? item->file(p.refined ? "refined" : "predictions") : nullptr;
      if (!f) throw Error("stage '" + predictions.tag + "' has no predictions for scene " + p.row.scene);
      it = tables.emplace(table, readPredictionsCsv(ctx.resolve(*f))).first;
    }
    for (const auto& q : it->second)
      if (q.testPoint == p.row.testPoint && q.pair == p.row.pair && q.orientation == p.row.orientation) return q;
    throw Error("scene " + p.row.scene + ": the oracle judged " + p.row.pair + " at test point " +
                std::to_string(p.row.testPoint) + " but stage '" + predictions.tag + "' has no such prediction");
  };

  const fs::path folder = ctx.dir() / "audit";
  fs::create_directories(folder);
  const std::string ext = "." + settings_.format;
  const RenderOptions options = settings_.renderOptions();
  std::vector<std::pair<std::string, fs::path>> files;
  json entries = json::array();
  std::string markdown =
      "# Oracle audit: " + run + "\n\nA seeded sample of " + std::to_string(perGroup_) +
      " judged predictions (score >= " + fixed3(threshold) +
      ") per category and verdict, those that landed on an afforded place of the ground truth apart. Fill in "
      "the last column: does a person agree?\n\n"
      "| image | category | oracle | pair | scene | test point | score | lands on | person |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [group, picks] : sample) {
    for (std::size_t k = 0; k < picks.size(); ++k) {
      const Pick& p = picks[k];
      const Prediction& q = poseOf(p);
      Mesh object = queryMesh(queryObjectOf(q.pair, q.category));
      transform(object, q.pose);
      const Mesh& scan = sceneMesh(p.row.scene);
      Aabb around = boundsOf(object);
      const double margin = std::max(0.5, around.size().maxCoeff());
      around.extend(around.min - Vec3d::Constant(margin));
      around.extend(around.max + Vec3d::Constant(margin));
      const Rgb colour = p.row.valid ? Rgb{0.15f, 0.8f, 0.25f} : Rgb{0.9f, 0.15f, 0.15f};
      // The scan cropped to the neighbourhood: walls and furniture further off would hide the object.
      Mesh near;
      near.positions = scan.positions;
      near.colors = scan.colors;
      for (const auto& f : scan.faces) {
        const Vec3d c = (scan.positions[f[0]] + scan.positions[f[1]] + scan.positions[f[2]]).cast<double>() / 3;
        if ((c.array() >= around.min.array()).all() && (c.array() <= around.max.array()).all()) near.faces.push_back(f);
      }
      // Cropped, nothing is cut away: the faces turned from the camera are the backs of what is near.
      const std::vector<RenderMesh> layers{{std::move(near), std::nullopt, false}, {object, colour, false}};
      const std::string verdict = p.row.valid ? "valid" : "invalid: " + p.row.reason;
      const std::vector<CaptionLine> caption{
          {{colour},
           p.row.category + " (" + verdict + "): " + q.pair + ", " + p.row.scene + ", test point " +
               std::to_string(p.row.testPoint) + (p.refined ? " (refined)" : "") + ", orientation " +
               std::to_string(q.orientation) + ", score " + fixed3(q.score)},
          {{}, p.row.measures + (p.row.landsOn.empty() ? "" : "; lands on " + p.row.landsOn)}};
      std::string name = group + "_" + std::to_string(k);
      std::replace(name.begin(), name.end(), '/', '_');
      const fs::path path = folder / (name + ext);
      // Two views: three quarters from above, and lower from the opposite side.
      const Image a =
          render(layers, framingCamera(around, settings_.azimuth, 35, settings_.fov, settings_.width, settings_.height),
                 options);
      const Image b = render(
          layers, framingCamera(around, settings_.azimuth + 180, 20, settings_.fov, settings_.width, settings_.height),
          options);
      Image both(a.width + b.width, std::max(a.height, b.height), Rgb{1.f, 1.f, 1.f});
      for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) std::copy(a.at(x, y), a.at(x, y) + 3, both.at(x, y));
      for (int y = 0; y < b.height; ++y)
        for (int x = 0; x < b.width; ++x) std::copy(b.at(x, y), b.at(x, y) + 3, both.at(a.width + x, y));
      writeImage(path, withCaption(both, caption));
      files.emplace_back(name, path);
      entries.push_back({{"file", "audit/" + path.filename().string()},
                         {"category", p.row.category},
                         {"reason", p.row.reason},
                         {"valid", p.row.valid},
                         {"pair", q.pair},
                         {"scene", p.row.scene},
                         {"test_point", p.row.testPoint},
                         {"orientation", q.orientation},
                         {"score", q.score},
                         {"refined", p.refined},
                         {"measures", p.row.measures},
                         {"lands_on", p.row.landsOn},
                         {"of", groups.at(group).size()}});
      markdown += "| ![](audit/" + path.filename().string() + ") | " + p.row.category + " | " + verdict + " | " +
                  q.pair + " | " + p.row.scene + " | " + std::to_string(p.row.testPoint) + " | " + fixed3(q.score) +
                  " | " + p.row.landsOn + " | |\n";
    }
  }
  json counts = json::object();
  for (const auto& [group, picks] : groups) counts[group] = picks.size();
  const fs::path meta = ctx.dir() / "audit.json";
  writeFileAtomic(
      meta,
      json({{"run", run}, {"threshold", threshold}, {"per_group", perGroup_}, {"judged", counts}, {"images", entries}})
              .dump(2) +
          "\n");
  writeFileAtomic(ctx.dir() / "audit.md", markdown);
  files.emplace_back("summary", meta);
  files.emplace_back("table", ctx.dir() / "audit.md");
  ctx.done("audit", itemKey, files);
  info("audited " + run + ": " + std::to_string(entries.size()) + " close-ups of " + std::to_string(groups.size()) +
       " categories and verdicts");
}

}  // namespace aff
