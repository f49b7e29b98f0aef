// assets.objects: builds the object library. For every object YAML (configs/objects/) it meshes the
// procedural model (or loads the real one, remeshed watertight where its faces are open or
// inside-out) in the object frame and writes `<name>.ply` and `<name>.json` (source, licence,
// requested and measured size, area, volume, closedness), then ATTRIBUTION.md for the whole set, and
// logs one summary line per object.
#pragma once

#include <string>
#include <vector>

#include "pipeline/engine/stage.h"
#include "stages/assets/object_library.h"

namespace aff {

struct AttributionRow;  // a line of ATTRIBUTION.md

class ObjectLibraryStage : public Stage {
 public:
  static StageInfo registration();

 private:
  void declareOptions(OptionTable& options) override;
  void process(StageContext& ctx) override;

  struct ModelChoice;
  /// Real or procedural, and whether the real model needs the watertight repair.
  ModelChoice chooseModel(const ObjectSpec& spec) const;
  /// The chosen model's mesh (repaired if needed), checked against its size. Throws aff::Error.
  Mesh buildModel(const ObjectSpec& spec, ModelChoice& choice) const;
  /// One object file: its attribution row, and its mesh and summary unless reusable.
  void buildObject(StageContext& ctx, const std::filesystem::path& file, AttributionRow& row) const;

  std::string library_;               // folder of object YAMLs
  std::vector<std::string> objects_;  // names or globs; empty = all
  double sizeTolerance_ = 0.05;       // allowed relative deviation of the built size from `dimensions`
  std::string source_;                // procedural, real or auto
  std::string models_;                // cache of extracted real models
  bool repair_ = true;                // remesh open or inside-out real models watertight
  double repairVoxels_ = 250;         // repair voxels across the bounding-box diagonal
};

}  // namespace aff
