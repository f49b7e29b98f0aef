// The evaluation's library of what the oracle judges with: the query objects (closed mesh and
// distance field) and, with the training poses of assets.pairs, each pair's near field (the
// training relation the near-field check compares with), and the oracle's verdict on each pair's
// own training pose. Built the first time a scene's predictions need them, in parallel, and kept
// for the scenes after.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/core/hash.h"
#include "pipeline/core/prediction.h"
#include "pipeline/engine/stage.h"
#include "stages/evaluate/oracle.h"

namespace aff {

class OracleLibrary {
 public:
  /// `objects`: the assets.objects stage (meshes by object name); `pairs`: the assets.pairs stage, or
  /// null (no near-field check).
  OracleLibrary(const StageContext& ctx, const StageResult& objects, const StageResult* pairs,
                const OracleOptions& options)
      : ctx_(ctx), objects_(objects), pairs_(pairs), options_(options) {}

  /// The hashes of everything the library may read, for the stage's key.
  void hash(Hasher& key) const;
  /// Builds what `rows` need and has not been built. Throws aff::Error naming an object or pair the
  /// input stages do not have.
  void prepare(const std::vector<Prediction>& rows);
  /// The oracle's verdict on `p` (prepare() must have seen it). Thread-safe.
  Verdict judge(const SceneOracle& oracle, const Prediction& p) const;
  /// The pairs prepare() has seen whose training pose the oracle rejects against the training scene
  /// object itself (surface samples standing in for a scan), with the reason: their predictions
  /// cannot be judged valid even where the pair is afforded. Sorted by pair.
  const std::map<std::string, std::string>& rejectedTrainingPoses() const { return rejectedTraining_; }

 private:
  const FileRecord& meshFile(const std::string& name) const;

  const StageContext& ctx_;
  const StageResult& objects_;
  const StageResult* pairs_;
  const OracleOptions& options_;
  std::map<std::string, std::unique_ptr<OracleObject>> queries_;
  std::map<std::string, NearField> fields_;
  std::map<std::string, std::unique_ptr<SignedDistanceField>> sceneFields_;
  std::map<std::string, std::string> rejectedTraining_;
};

}  // namespace aff
