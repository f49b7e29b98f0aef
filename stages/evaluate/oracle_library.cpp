#include "stages/evaluate/oracle_library.h"

#include <algorithm>

#include "pipeline/core/error.h"
#include "pipeline/core/mesh_measures.h"
#include "pipeline/core/parallel.h"
#include "pipeline/io/pair_pose_json.h"
#include "pipeline/io/ply.h"
#include "pipeline/spatial/surface_sampling.h"

namespace aff {

void OracleLibrary::hash(Hasher& key) const {
  for (const auto& item : objects_.items)
    if (item.ok() && item.file("mesh")) key.text(item.name).text(item.file("mesh")->hash);
  if (pairs_)
    for (const auto& item : pairs_->items)
      if (item.ok() && item.file("pose")) key.text(item.name).text(item.file("pose")->hash);
}

void OracleLibrary::prepare(const std::vector<Prediction>& rows) {
  std::vector<std::string> queries, pairs;
  for (const auto& p : rows) {
    if (!queries_.count(queryObjectOf(p.pair, p.category)) &&
        std::find(queries.begin(), queries.end(), queryObjectOf(p.pair, p.category)) == queries.end())
      queries.push_back(queryObjectOf(p.pair, p.category));
    if (pairs_ && !fields_.count(p.pair) && std::find(pairs.begin(), pairs.end(), p.pair) == pairs.end())
      pairs.push_back(p.pair);
  }
  std::vector<std::unique_ptr<OracleObject>> built(queries.size());
  parallelFor(std::size_t(0), queries.size(), [&](std::size_t i) {
    built[i] = std::make_unique<OracleObject>(readPly(ctx_.resolve(meshFile(queries[i]))), options_);
  });
  for (std::size_t i = 0; i < queries.size(); ++i) queries_[queries[i]] = std::move(built[i]);
  std::vector<PairPose> poses;
  for (const auto& pair : pairs) {
    const ItemRecord* item = pairs_->item(pair);
    if (!item || !item->ok() || !item->file("pose"))
      throw Error("pair '" + pair + "' has no training pose in the output of stage '" + pairs_->tag + "'");
    poses.push_back(readPairPose(ctx_.resolve(*item->file("pose"))));
    if (!queries_.count(poses.back().query))
      queries_[poses.back().query] =
          std::make_unique<OracleObject>(readPly(ctx_.resolve(meshFile(poses.back().query))), options_);
  }
  // The training scene objects' fields (a handful: the table, the stool, the sink, ...), each once.
  std::vector<std::string> scenes;
  for (const auto& pose : poses)
    if (!sceneFields_.count(pose.scene) && std::find(scenes.begin(), scenes.end(), pose.scene) == scenes.end())
      scenes.push_back(pose.scene);
  std::vector<std::unique_ptr<SignedDistanceField>> builtFields(scenes.size());
  parallelFor(std::size_t(0), scenes.size(), [&](std::size_t i) {
    builtFields[i] = contactField(readPly(ctx_.resolve(meshFile(scenes[i]))), options_);
  });
  for (std::size_t i = 0; i < scenes.size(); ++i) sceneFields_[scenes[i]] = std::move(builtFields[i]);
  std::vector<NearField> near(pairs.size());
  parallelFor(std::size_t(0), pairs.size(), [&](std::size_t i) {
    near[i] =
        nearFieldOf(queries_.at(poses[i].query)->mesh(), poses[i].pose, *sceneFields_.at(poses[i].scene), options_);
  });
  for (std::size_t i = 0; i < pairs.size(); ++i) fields_[pairs[i]] = std::move(near[i]);
  // Each training pose judged against its own scene object, sampled as densely as a 5 mm scan, on
  // the floor it stands on (z = 0 of its frame, a metre round it, 1 cm grid: a seated person's feet
  // rest there): a pair whose relation the oracle's category rule does not accept is named, not
  // silently failed.
  std::map<std::string, std::vector<Vec3f>> scenePoints;
  std::map<std::string, OrientedSurface> surfaces;  // the scene object's own faces: its free space
  for (const auto& scene : scenes) {
    const Mesh mesh = readPly(ctx_.resolve(meshFile(scene)));
    surfaces[scene] = orientedSurfaceOf(mesh);
    const auto count = std::size_t(std::clamp(measure(mesh).area / (0.005 * 0.005), 1000.0, 400000.0));
    std::vector<Vec3f> points = sampleSurface(mesh, count, 20261218).positions;
    const Aabb box = boundsOf(mesh);
    for (double x = box.min.x() - 1; x <= box.max.x() + 1; x += 0.01)
      for (double y = box.min.y() - 1; y <= box.max.y() + 1; y += 0.01) points.emplace_back(float(x), float(y), 0.f);
    scenePoints[scene] = std::move(points);
  }
  // One oracle per scene object (its indexes are the costly part), shared by that object's pairs.
  std::map<std::string, std::unique_ptr<SceneOracle>> own;
  for (const auto& [scene, points] : scenePoints)
    own[scene] = std::make_unique<SceneOracle>(points, options_, 0.0, &surfaces.at(scene));
  std::vector<std::string> reasons(pairs.size());
  parallelFor(std::size_t(0), pairs.size(), [&](std::size_t i) {
    const auto oracle = own.find(poses[i].scene);
    if (oracle == own.end()) return;
    const Verdict v =
        oracle->second->judge(*queries_.at(poses[i].query), poses[i].pose, poses[i].category, &fields_.at(pairs[i]));
    if (!v.valid()) reasons[i] = v.reason;
  });
  for (std::size_t i = 0; i < pairs.size(); ++i)
    if (!reasons[i].empty()) rejectedTraining_[pairs[i]] = reasons[i];
}

Verdict OracleLibrary::judge(const SceneOracle& oracle, const Prediction& p) const {
  const auto field = fields_.find(p.pair);
  return oracle.judge(*queries_.at(queryObjectOf(p.pair, p.category)), p.pose, p.category,
                      field == fields_.end() ? nullptr : &field->second);
}

const FileRecord& OracleLibrary::meshFile(const std::string& name) const {
  const ItemRecord* item = objects_.item(name);
  if (!item || !item->ok() || !item->file("mesh"))
    throw Error("object '" + name + "' is not in the output of stage '" + objects_.tag + "'");
  return *item->file("mesh");
}

}  // namespace aff
