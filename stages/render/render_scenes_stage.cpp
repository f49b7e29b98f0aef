#include "stages/render/render_scenes_stage.h"

#include <cstdio>
#include <map>

#include "pipeline/core/error.h"
#include "pipeline/core/names.h"
#include "pipeline/core/prediction.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/ply.h"
#include "pipeline/io/predictions_csv.h"
#include "pipeline/io/render_summary_json.h"

namespace aff {
namespace fs = std::filesystem;

namespace {

const char* kSceneStage = "readers.scannet";
const char* kAssignStage = "scene.assign";
const char* kObjectStage = "assets.objects";

std::string scoreText(double s) {
  char b[16];
  std::snprintf(b, sizeof b, "%.3f", s);
  return b;
}

}  // namespace

StageInfo RenderScenesStage::registration() {
  return {"render.scenes",
          "Renders every assigned scene (Embree, OpenImageIO): overview and top views with the placed objects in "
          "their categories' colours, and a close-up per category",
          true, 1, [] { return std::make_unique<RenderScenesStage>(); }};
}

void RenderScenesStage::declareOptions(OptionTable& o) {
  settings_.declare(o);
  o.add("top_view", &topView_, true, "Also render the scene from straight above.");
  o.add("close_ups", &closeUps_, true, "Also render a close-up of each category's best assigned prediction.");
  o.add("eye", &eye_, {},
        "A camera of your own, for a view named 'camera' in every scene: its position [x, y, z] in the aligned "
        "scene frame, metres (with target); empty: none.")
      .sizeBetween(0, 3);
  o.add("target", &target_, {}, "The point that camera looks at [x, y, z] (with eye).").sizeBetween(0, 3);
  o.add("scenes", &scenes_, {}, "Scene names or shell globs; empty: every assigned scene.");
}

void RenderScenesStage::checkOptions(StageCheck& check) {
  if ((eye_.size() == 3) != (target_.size() == 3) || (!eye_.empty() && eye_.size() != 3) ||
      (!target_.empty() && target_.size() != 3))
    check.error(eye_.size() == 3 ? "target" : "eye", "eye and target go together, 3 numbers each (got " +
                                                         std::to_string(eye_.size()) + " and " +
                                                         std::to_string(target_.size()) + ")");
  else if (eye_.size() == 3 && Vec3d(eye_[0], eye_[1], eye_[2]) == Vec3d(target_[0], target_[1], target_[2]))
    check.error("target", "is the same point as eye");
  check.requireInputs("render.scenes", {kSceneStage, kAssignStage, kObjectStage});
}

void RenderScenesStage::process(StageContext& ctx) {
  const StageResult& scenes = ctx.inputOfType(kSceneStage);
  const StageResult& assigned = ctx.inputOfType(kAssignStage);
  const StageResult& objects = ctx.inputOfType(kObjectStage);
  std::map<std::string, Mesh> meshes;  // query objects, read once
  Hasher objectsKey = ctx.keyFor("objects");
  for (const auto& item : objects.items)
    if (item.ok() && item.file("mesh")) objectsKey.text(item.name).text(item.file("mesh")->hash);
  const std::string objectsHash = objectsKey.hex();
  auto objectMesh = [&](const std::string& name) -> const Mesh& {
    const ItemRecord* item = objects.item(name);
    if (!item || !item->ok() || !item->file("mesh"))
      throw Error("query object '" + name + "' is not in the output of stage '" + objects.tag + "'");
    auto it = meshes.find(name);
    if (it == meshes.end()) it = meshes.emplace(name, readPly(ctx.resolve(*item->file("mesh")))).first;
    return it->second;
  };
  const std::string ext = "." + settings_.format;
  std::vector<const ItemRecord*> items;
  for (const auto& item : assigned.items)
    if (item.ok() && item.file("assigned") && matchesAny(item.name, scenes_)) items.push_back(&item);
  for (const ItemRecord* item : ctx.shardOf(items)) {
    const std::string& scene = item->name;
    const ItemRecord* read = scenes.item(scene);
    if (!read || !read->ok() || !read->file("mesh")) {
      ctx.fail(scene, "stage '" + scenes.tag + "' has no mesh for this scene");
      continue;
    }
    ctx.guard(scene, [&] {
      // Keyed from the records alone (every object's mesh hash), so a reused scene reads nothing.
      const std::string itemKey =
          ctx.keyFor(scene).text(item->file("assigned")->hash).text(read->file("mesh")->hash).text(objectsHash).hex();
      if (ctx.reuse(scene, itemKey)) return;
      const std::vector<Prediction> rows = readPredictionsCsv(ctx.resolve(*item->file("assigned")));
      const Mesh sceneMesh = readPly(ctx.resolve(*read->file("mesh")));
      if (sceneMesh.faces.empty()) throw Error("the scene mesh has no faces");
      std::vector<RenderMesh> layers{{sceneMesh, std::nullopt, true}};
      std::map<std::string, std::map<std::string, int>> placed;  // category -> pair -> count
      for (const auto& p : rows) {
        Mesh m = objectMesh(queryObjectOf(p.pair, p.category));
        transform(m, p.pose);
        layers.push_back({std::move(m), rgbOf(categoryColour(p.category)), false});
        ++placed[p.category][p.pair];
      }
      std::vector<CaptionLine> legend{{{}, scene + ": " + std::to_string(rows.size()) + " assigned predictions"}};
      for (const auto& [category, pairs] : placed) {
        std::string text = category + ":";
        for (const auto& [pair, n] : pairs) text += " " + queryObjectOf(pair, category) + " x" + std::to_string(n);
        legend.push_back({{rgbOf(categoryColour(category))}, text});
      }
      const Aabb box = robustBox(sceneMesh.positions, 0.002);
      const RenderOptions options = settings_.renderOptions();
      std::vector<std::pair<std::string, fs::path>> files;
      RenderSummary summary;
      summary.scene = scene;
      auto shoot = [&](const std::string& name, const Camera& camera, const std::vector<CaptionLine>& caption,
                       const std::string& what) {
        const fs::path path = ctx.dir() / (scene + "_" + name + ext);
        writeImage(path, withCaption(render(layers, camera, options), caption));
        files.push_back({name, path});
        summary.images.push_back(
            {path.filename().string(),
             name,
             what,
             {camera.eye, camera.target, camera.up, camera.fovDegrees, camera.width, camera.height}});
      };
      shoot(
          "overview",
          framingCamera(box, settings_.azimuth, settings_.elevation, settings_.fov, settings_.width, settings_.height),
          legend,
          "Scene " + scene + " from above at three quarters, near walls and ceiling cut away; " +
              "assigned query objects in their categories' colours.");
      if (topView_)
        shoot("top", framingCamera(box, 0, 90, settings_.fov, settings_.width, settings_.height), legend,
              "Scene " + scene + " from straight above, ceiling cut away.");
      if (eye_.size() == 3) {
        Camera c;
        c.eye = Vec3d(eye_[0], eye_[1], eye_[2]);
        c.target = Vec3d(target_[0], target_[1], target_[2]);
        c.up = std::abs((c.target - c.eye).normalized().z()) > 0.999 ? Vec3d::UnitY() : Vec3d::UnitZ();
        c.fovDegrees = settings_.fov;
        c.width = settings_.width;
        c.height = settings_.height;
        shoot("camera", c, legend, "Scene " + scene + " from the configured camera.");
      }
      if (closeUps_) {
        std::map<std::string, bool> done;
        for (std::size_t i = 0; i < rows.size(); ++i) {  // best first: the first row of a category is its best
          const Prediction& p = rows[i];
          if (done[p.category]) continue;
          done[p.category] = true;
          Aabb around = boundsOf(layers[i + 1].mesh);
          const double margin = std::max(0.3, 0.8 * around.size().maxCoeff());
          around.extend(around.min - Vec3d::Constant(margin));
          around.extend(around.max + Vec3d::Constant(margin));
          around.min.z() = std::max(around.min.z(), box.min.z());
          const std::string caption = p.category + ": " + p.pair + " at test point " + std::to_string(p.testPoint) +
                                      ", orientation " + std::to_string(p.orientation) + ", score " +
                                      scoreText(p.score);
          shoot("closeup_" + p.category,
                framingCamera(around, settings_.azimuth, 35, settings_.fov, settings_.width, settings_.height),
                {{{rgbOf(categoryColour(p.category))}, caption}},
                "Close-up of the best assigned " + p.category + " prediction in " + scene + ": " + caption + ".");
        }
      }
      const fs::path meta = ctx.dir() / (scene + ".json");
      writeRenderSummary(meta, summary);
      files.push_back({"summary", meta});
      ctx.done(scene, itemKey, files);
      info(scene + ": " + std::to_string(summary.images.size()) + " images");
    });
  }
}

}  // namespace aff
