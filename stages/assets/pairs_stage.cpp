#include "stages/assets/pairs_stage.h"

#include <map>
#include <memory>

#include "pipeline/core/error.h"
#include "pipeline/core/names.h"
#include "pipeline/core/parallel.h"
#include "pipeline/engine/progress.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/pair_pose_json.h"
#include "pipeline/io/ply.h"
#include "stages/assets/contact.h"
#include "stages/assets/pair_spec.h"
#include "stages/assets/training_pose.h"

namespace aff {
namespace fs = std::filesystem;

namespace {

struct Object {
  Mesh mesh;
  std::string hash;
};

// One pair file and what is known of it before any mesh is loaded.
struct PairWork {
  fs::path file;
  std::string name;
  PairSpec spec;
  std::string key;
  std::string problem;  // set: the pair fails with this message
  bool todo = false;    // not reusable from the manifest
  bool ready() const { return todo && problem.empty(); }
};

const FileRecord& meshOf(const StageResult& library, const std::string& object, const fs::path& file) {
  const ItemRecord* item = library.item(object);
  if (!item || !item->ok() || !item->file("mesh"))
    throw Error(file.string() + ": object '" + object + "' is not in the output of stage '" + library.tag + "'");
  return *item->file("mesh");
}

// Keys come from the pair file and the recorded mesh hashes, so unchanged pairs are skipped before
// any mesh is loaded or any distance field built.
std::vector<PairWork> planPairs(StageContext& ctx, const StageResult& library, const std::vector<fs::path>& files) {
  std::vector<PairWork> work(files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    PairWork& w = work[i];
    w.file = files[i];
    w.name = files[i].stem().string();
    try {
      w.spec = loadPairSpec(w.file);
      w.key = ctx.keyFor(w.name)
                  .file(w.file)
                  .text(meshOf(library, w.spec.query, w.file).hash)
                  .text(meshOf(library, w.spec.scene, w.file).hash)
                  .hex();
      w.todo = !ctx.reuse(w.name, w.key);
    } catch (const std::exception& e) {
      w.problem = e.what();
      w.todo = true;
    }
  }
  return work;
}

// The meshes of the objects of the pairs to redo, each read once.
std::map<std::string, std::shared_ptr<Object>> loadObjects(const StageContext& ctx, const StageResult& library,
                                                           std::vector<PairWork>& work) {
  std::map<std::string, std::shared_ptr<Object>> objects;
  for (PairWork& w : work) {
    if (!w.ready()) continue;
    try {
      for (const std::string& name : {w.spec.query, w.spec.scene}) {
        if (objects.count(name)) continue;
        const FileRecord& mesh = meshOf(library, name, w.file);
        auto object = std::make_shared<Object>();
        object->mesh = readPly(ctx.resolve(mesh));
        object->hash = mesh.hash;
        objects[name] = object;
      }
    } catch (const std::exception& e) {
      w.problem = e.what();
    }
  }
  return objects;
}

// The signed distance field of every scene object the pairs to redo need, the expensive part, built
// side by side, each reaching as far as its most demanding pair needs. A field that cannot be built
// fails its pairs.
std::map<std::string, std::shared_ptr<SignedDistanceField>> buildSceneFields(
    const std::map<std::string, std::shared_ptr<Object>>& objects, std::vector<PairWork>& work, double voxel) {
  std::map<std::string, double> reach;
  for (const PairWork& w : work)
    if (w.ready()) reach[w.spec.scene] = std::max(reach[w.spec.scene], contactReach(w.spec, voxel));
  std::vector<std::string> names;
  for (const auto& [name, r] : reach) names.push_back(name);
  std::vector<std::shared_ptr<SignedDistanceField>> built(names.size());
  std::vector<std::string> errors(names.size());
  parallelFor(std::size_t(0), names.size(), [&](std::size_t k) {
    try {
      built[k] = std::make_shared<SignedDistanceField>(objects.at(names[k])->mesh, voxel, reach.at(names[k]));
    } catch (const std::exception& e) {
      errors[k] = "distance field of '" + names[k] + "': " + e.what();
    }
  });
  std::map<std::string, std::shared_ptr<SignedDistanceField>> fields;
  for (std::size_t k = 0; k < names.size(); ++k) {
    fields[names[k]] = built[k];
    for (PairWork& w : work)
      if (w.ready() && w.spec.scene == names[k] && !errors[k].empty()) w.problem = errors[k];
  }
  return fields;
}

// `<pair>.json` (the pose and its measures) and `<pair>.ply` (both objects, the query in green).
std::vector<std::pair<std::string, fs::path>> writePairOutputs(const fs::path& dir, const PairWork& w,
                                                               const Mesh& scene, const TrainingPose& posed) {
  const PairSpec& spec = w.spec;
  PairPose record;
  record.pair = spec.pair;
  record.category = spec.category;
  record.query = spec.query;
  record.scene = spec.scene;
  record.pose = posed.pose;
  record.clearance = posed.clearance;
  record.penetration = posed.penetration;
  record.tolerance = spec.tolerance;
  record.contactLow = posed.contactLow;
  record.contactHigh = posed.contactHigh;
  record.sourceFile = w.file.generic_string();
  record.reference = spec.reference;
  record.focus = spec.focus;
  record.floor = spec.floor;
  const fs::path jsonPath = dir / (w.name + ".json"), plyPath = dir / (w.name + ".ply");
  writePairPose(jsonPath, record);
  Mesh both = scene;
  const auto base = std::uint32_t(both.positions.size());
  const Mesh& query = posed.posedQuery;
  both.positions.insert(both.positions.end(), query.positions.begin(), query.positions.end());
  both.colors.resize(scene.positions.size(), Rgba8{200, 200, 200, 255});
  both.colors.insert(both.colors.end(), query.positions.size(), Rgba8{40, 200, 60, 255});
  both.normals.clear();
  for (const auto& f : query.faces) both.faces.push_back({f[0] + base, f[1] + base, f[2] + base});
  writePly(plyPath, both);
  return {{"pose", jsonPath}, {"preview", plyPath}};
}

}  // namespace

StageInfo PairPosesStage::registration() {
  return {"assets.pairs",
          "Poses each affordance-object pair's query object against its scene object and checks contact", false, 2,
          [] { return std::make_unique<PairPosesStage>(); }};
}

void PairPosesStage::declareOptions(OptionTable& o) {
  o.add("folder", &folder_, "configs/affordances", "Folder of pair YAMLs, one per affordance-object pair.").nonEmpty();
  o.add("pairs", &pairs_, {}, "Pair names or shell globs (Place-*, Hang-coat-hanger); empty: every pair.")
      .selectsItems();
  o.add("voxel", &voxel_, 0.003, "Resolution in metres of the signed distance fields used to find and check contact.")
      .atLeast(0.0005)
      .atMost(0.01);
}

void PairPosesStage::checkOptions(StageCheck& check) {
  if (check.inputTypes() != std::vector<std::string>{"assets.objects"})
    check.inputError("needs exactly one input, an assets.objects stage (got " +
                     (check.inputTypes().empty() ? std::string("none") : joinList(check.inputTypes())) + ")");
}

void PairPosesStage::process(StageContext& ctx) {
  const StageResult& library = ctx.inputs().at(0);
  std::vector<fs::path> files;
  for (const auto& f : listPairFiles(folder_))
    if (matchesAny(f.stem().string(), pairs_)) files.push_back(f);
  info(std::to_string(files.size()) + " pairs from " + folder_);
  std::vector<PairWork> work = planPairs(ctx, library, files);
  const auto objects = loadObjects(ctx, library, work);
  const auto fields = buildSceneFields(objects, work, voxel_);
  Progress progress("[" + tag() + "] pairs", work.size());
  parallelFor(std::size_t(0), work.size(), [&](std::size_t i) {
    const PairWork& w = work[i];
    if (w.todo)
      ctx.guard(w.name, [&] {
        if (!w.problem.empty()) throw Error(w.problem);
        const Mesh& scene = objects.at(w.spec.scene)->mesh;
        const TrainingPose posed =
            findTrainingPose(w.spec, objects.at(w.spec.query)->mesh, scene, *fields.at(w.spec.scene), voxel_);
        ctx.done(w.name, w.key, writePairOutputs(ctx.dir(), w, scene, posed));
        char measured[160];
        std::snprintf(measured, sizeof measured, "clearance %.2f mm, penetration %.2f mm", posed.clearance * 1000,
                      posed.penetration * 1000);
        info(w.name + ": " + measured);
      });
    progress.advance();
  });
}

}  // namespace aff
