// readers.scannet: reads ScanNet v2 scene folders (`<scene>_vh_clean_2.ply` or `_vh_clean.ply`, and
// `<scene>.txt` for axisAlignment) and stores each scene for later stages: its points merged to one per
// voxel as an OpenVDB points grid (`<scene>.vdb`), the (aligned) mesh for renders
// (`<scene>_mesh.ply`) and a summary (`<scene>.json`). One bad scene is reported and skipped.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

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

  std::string root_;                 // folder holding the scene folders
  std::vector<std::string> scenes_;  // names or globs; empty = every scene folder
  std::string mesh_;                 // clean_2 or clean
  bool align_ = true;                // apply axisAlignment from <scene>.txt
  double voxelSize_ = 0.01;          // metres, for the stored point set
};

}  // namespace aff
