#include "stages/assets/pairs_stage.h"

#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>

#include "pipeline/core/error.h"
#include "pipeline/core/names.h"
#include "pipeline/engine/progress.h"
#include "pipeline/io/atomic_file.h"
#include "pipeline/io/ply.h"
#include "stages/assets/contact.h"
#include "stages/assets/pair_spec.h"

namespace aff {
namespace fs = std::filesystem;

namespace {

// Every n-th point, for the drop search; the final checks use all of them.
std::vector<Vec3f> subsample(const std::vector<Vec3f>& points, std::size_t max) {
  if (points.size() <= max) return points;
  std::vector<Vec3f> out;
  const double stride = double(points.size()) / double(max);
  for (std::size_t i = 0; i < max; ++i) out.push_back(points[std::size_t(double(i) * stride)]);
  return out;
}

struct Object {
  Mesh mesh;
  std::string hash;
};

// How far a distance field must see for a pair's checks: beyond its tolerance, gap and allowed
// penetration (plus interpolation margin), so that no check reads a saturated value.
double reachFor(const PairSpec& spec, double voxel) {
  return std::max({spec.tolerance, 2 * spec.pose.gap, spec.maxPenetration}) + 2 * voxel;
}

}  // namespace

StageInfo PairPosesStage::registration() {
  return {"assets.pairs",
          "Poses each affordance-object pair's query object against its scene object and checks contact", false, 1,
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
  for (const auto& f : listPairFiles(folder_)) {
    const std::string name = f.stem().string();
    if (matchesAny(name, pairs_)) files.push_back(f);
  }
  info(std::to_string(files.size()) + " pairs from " + folder_);

  // Keys come from the pair file and the recorded mesh hashes, so unchanged pairs are skipped before
  // any mesh is loaded or any distance field built.
  std::vector<PairSpec> specs(files.size());
  std::vector<std::string> keys(files.size()), problems(files.size());
  std::vector<bool> todo(files.size(), false);
  auto meshOf = [&](const std::string& object, const fs::path& file) -> const FileRecord& {
    const ItemRecord* item = library.item(object);
    if (!item || !item->ok() || !item->file("mesh"))
      throw Error(file.string() + ": object '" + object + "' is not in the output of stage '" + library.tag + "'");
    return *item->file("mesh");
  };
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string name = files[i].stem().string();
    try {
      specs[i] = loadPairSpec(files[i]);
      keys[i] = ctx.keyFor(name)
                    .file(files[i])
                    .text(meshOf(specs[i].query, files[i]).hash)
                    .text(meshOf(specs[i].scene, files[i]).hash)
                    .hex();
      todo[i] = !ctx.reuse(name, keys[i]);
    } catch (const std::exception& e) {
      problems[i] = e.what();
      todo[i] = true;
    }
  }
  // Load the objects of the pairs to redo; scene objects also get a signed distance field, the
  // expensive part, built side by side.
  std::map<std::string, std::shared_ptr<Object>> objects;
  std::map<std::string, std::shared_ptr<SceneSdf>> sdfs;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (!todo[i] || !problems[i].empty()) continue;
    try {
      for (const std::string& name : {specs[i].query, specs[i].scene}) {
        if (objects.count(name)) continue;
        const FileRecord& mesh = meshOf(name, files[i]);
        auto object = std::make_shared<Object>();
        object->mesh = readPly(ctx.resolve(mesh));
        object->hash = mesh.hash;
        objects[name] = object;
      }
      sdfs[specs[i].scene] = nullptr;
    } catch (const std::exception& e) {
      problems[i] = e.what();
    }
  }
  std::vector<std::string> sceneNames;
  for (const auto& [name, sdf] : sdfs) sceneNames.push_back(name);
  std::vector<std::shared_ptr<SceneSdf>> built(sceneNames.size());
  std::vector<double> reach(sceneNames.size(), 0.0);
  for (std::size_t i = 0; i < files.size(); ++i)
    for (std::size_t k = 0; k < sceneNames.size(); ++k)
      if (todo[i] && problems[i].empty() && specs[i].scene == sceneNames[k])
        reach[k] = std::max(reach[k], reachFor(specs[i], voxel_));
  std::vector<std::string> buildErrors(sceneNames.size());
  tbb::parallel_for(std::size_t(0), sceneNames.size(), [&](std::size_t k) {
    try {
      built[k] = std::make_shared<SceneSdf>(objects.at(sceneNames[k])->mesh, voxel_, reach[k]);
    } catch (const std::exception& e) {
      buildErrors[k] = "distance field of '" + sceneNames[k] + "': " + e.what();
    }
  });
  for (std::size_t k = 0; k < sceneNames.size(); ++k) sdfs[sceneNames[k]] = built[k];
  for (std::size_t i = 0; i < files.size(); ++i)
    for (std::size_t k = 0; k < sceneNames.size(); ++k)
      if (todo[i] && problems[i].empty() && specs[i].scene == sceneNames[k] && !buildErrors[k].empty())
        problems[i] = buildErrors[k];

  Progress progress("[" + tag() + "] pairs", files.size());
  tbb::parallel_for(std::size_t(0), files.size(), [&](std::size_t i) {
    const std::string name = files[i].stem().string();
    if (!todo[i]) return progress.advance();
    ctx.guard(name, [&] {
      if (!problems[i].empty()) throw Error(problems[i]);
      const PairSpec& spec = specs[i];
      const Object& query = *objects.at(spec.query);
      const Object& scene = *objects.at(spec.scene);
      const std::string& key = keys[i];
      const SceneSdf& sceneSdf = *sdfs.at(spec.scene);

      // Rotate, put the anchor over the target, then find the height.
      const Eigen::Matrix3d rotation = rotationFromDegrees(spec.pose.rotateDegrees);
      std::vector<Vec3f> rotated;
      rotated.reserve(query.mesh.positions.size());
      for (const auto& p : query.mesh.positions) rotated.push_back((rotation * p.cast<double>()).cast<float>());
      Vec3d offset = spec.pose.target - spec.pose.anchor;
      if (!spec.pose.heightGiven) {
        double lowest = std::numeric_limits<double>::infinity();
        for (const auto& p : rotated) lowest = std::min(lowest, double(p.z()));
        offset.z() = sceneSdf.bounds().max.z() + sceneSdf.band() + 0.01 - lowest;
      }
      if (spec.pose.drop) {
        const auto dropped = dropToContact(sceneSdf, subsample(rotated, 20000), offset, spec.pose.gap);
        if (!dropped)
          throw Error(spec.file +
                      ": the query object falls past the scene object without touching it (check pose.target)");
        offset = *dropped;
      }

      // Checks on every vertex: the query's in the scene's field, the scene's (near the query) in the query's.
      const double queryToScene = sceneSdf.minDistance(rotated, offset);
      Mesh posedQuery = query.mesh;
      for (std::size_t k = 0; k < rotated.size(); ++k) posedQuery.positions[k] = rotated[k] + offset.cast<float>();
      posedQuery.normals.clear();
      // Scene vertices inside the query (a thin scene part poking between query vertices) need the
      // query's own field; only scene vertices within reach of the query are tested.
      const double queryVoxel = std::min(voxel_, boundsOf(posedQuery).size().minCoeff() / 8);
      Aabb reach = boundsOf(posedQuery);
      const double queryReach = reachFor(spec, queryVoxel);
      reach.min.array() -= queryReach;
      reach.max.array() += queryReach;
      std::vector<Vec3f> nearby;
      for (const auto& p : scene.mesh.positions)
        if ((p.cast<double>().array() >= reach.min.array()).all() &&
            (p.cast<double>().array() <= reach.max.array()).all())
          nearby.push_back(p);
      double sceneToQuery = std::numeric_limits<double>::infinity();
      if (!nearby.empty()) {
        const SceneSdf querySdf(posedQuery, queryVoxel, queryReach);
        sceneToQuery = querySdf.minDistance(nearby);
        if (!querySdf.inBand(sceneToQuery)) sceneToQuery = std::numeric_limits<double>::infinity();
      }
      // A value at the edge of the band only says "at least this far".
      const double clearance = std::min(
          sceneSdf.inBand(queryToScene) ? queryToScene : std::numeric_limits<double>::infinity(), sceneToQuery);
      const double penetration = std::max(0.0, -clearance);
      char measured[160];
      std::snprintf(measured, sizeof measured, "clearance %.2f mm, penetration %.2f mm", clearance * 1000,
                    penetration * 1000);
      if (penetration > spec.maxPenetration)
        throw Error(spec.file + ": the objects interpenetrate at the training pose (" + measured + ", allowed " +
                    std::to_string(spec.maxPenetration * 1000).substr(0, 4) + " mm)");
      if (clearance > spec.tolerance)
        throw Error(spec.file + ": the objects do not touch at the training pose (" + measured + ", tolerance " +
                    std::to_string(spec.tolerance * 1000).substr(0, 4) + " mm)");

      Mat4d pose = Mat4d::Identity();
      pose.topLeftCorner<3, 3>() = rotation;
      pose.topRightCorner<3, 1>() = offset;
      std::vector<double> rowMajor;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) rowMajor.push_back(pose(r, c));
      nlohmann::json summary = {{"pair", spec.pair},
                                {"category", spec.category},
                                {"query", spec.query},
                                {"scene", spec.scene},
                                {"pose", rowMajor},
                                {"pose_frame", "query object frame -> scene object frame, row-major 4x4"},
                                {"clearance", clearance},
                                {"penetration", penetration},
                                {"tolerance", spec.tolerance},
                                {"source_file", files[i].generic_string()}};
      if (spec.reference) summary["reference"] = {spec.reference->x(), spec.reference->y(), spec.reference->z()};
      const fs::path jsonPath = ctx.dir() / (name + ".json"), plyPath = ctx.dir() / (name + ".ply");
      writeFileAtomic(jsonPath, summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
      Mesh both = scene.mesh;
      const auto base = std::uint32_t(both.positions.size());
      both.positions.insert(both.positions.end(), posedQuery.positions.begin(), posedQuery.positions.end());
      both.colors.resize(scene.mesh.positions.size(), Rgba8{200, 200, 200, 255});
      both.colors.insert(both.colors.end(), posedQuery.positions.size(), Rgba8{40, 200, 60, 255});
      both.normals.clear();
      for (const auto& f : posedQuery.faces) both.faces.push_back({f[0] + base, f[1] + base, f[2] + base});
      writePly(plyPath, both);
      ctx.done(name, key, {{"pose", jsonPath}, {"preview", plyPath}});
      info(name + ": " + measured);
    });
    progress.advance();
  });
}

}  // namespace aff
