// readers.scannet: reads ScanNet v2 scene folders (`<scene>_vh_clean_2.ply` or `_vh_clean.ply`, and
// `<scene>.txt` for axisAlignment) and stores each scene for later stages: its points merged to one per
// voxel as an OpenVDB points grid (`<scene>.vdb`), the (aligned) mesh for renders
// (`<scene>_mesh.ply`), a summary (`<scene>.json`) and, when the folder has one, the scene's ground truth
// (`<scene>_groundtruth.json`, checked and passed on). One bad scene is reported and skipped.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/core/groundtruth.h"
#include "pipeline/engine/stage.h"

namespace aff {

class ScanNetReader : public Stage {
 public:
  static StageInfo registration();

 private:
  void declareOptions(OptionTable& options) override;
  void checkOptions(StageCheck& check) override;
  void process(StageContext& ctx) override;

  struct Source;  // one scene's input files
  void readScene(StageContext& ctx, const Source& source);
  /// Checks the scene's ground truth and copies it beside the points (role "groundtruth") when they
  /// are in its frame; returns what the log says of it ("none" when the scene has none).
  std::string passOnGroundTruth(const Source& source, const SceneGroundTruth* truth, bool inAlignedFrame,
                                const std::filesystem::path& dir,
                                std::vector<std::pair<std::string, std::filesystem::path>>& files) const;

  std::string root_;                 // folder holding the scene folders
  std::vector<std::string> scenes_;  // names or globs; empty = every scene folder
  std::string mesh_;                 // clean_2 or clean
  bool align_ = true;                // apply axisAlignment from <scene>.txt
  double voxelSize_ = 0.01;          // metres, for the stored point set
  double maxExtent_ = 1000;          // metres from the origin a vertex may lie
  double maxMeshMb_ = 2048;          // megabytes a mesh file may have (reading takes a few times that)
  std::int64_t maxPoints_ = 20000000;  // stored points a scene may have (later stages' memory grows with them)
};

}  // namespace aff
