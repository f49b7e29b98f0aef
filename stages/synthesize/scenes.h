// synthesize.scenes: writes ScanNet-format scene folders (ids from scene9000_00 up) built from
// furniture boxes in a walled room, so that the whole pipeline runs without ScanNet itself. The room
// is scanned like an RGB-D camera (rgbd_scan.h: ray casting, missing returns, depth noise, TSDF
// fusion and meshing); `scan: false` writes the tessellated CAD instead. Each folder holds
// `<id>_vh_clean_2.ply` (ScanNet's binary layout, vertex colours), `<id>.txt` (a random rigid
// axisAlignment, as ScanNet's raw meshes are unaligned) and `<id>_groundtruth.json` (placed objects
// and the surfaces they afford). With an assets.objects input the rooms also hold library objects:
// props on tables and shelves, a sink with a tap in kitchens, a coat rack, a stool; with `furniture:
// unseen` and an assets.objects input of configs/furniture, every piece is a real catalogue model no
// pair was trained on (furnish.h). Deterministic for a seed at any thread count.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "pipeline/core/types.h"
#include "pipeline/engine/stage.h"
#include "stages/synthesize/furnish.h"

namespace aff {

class SyntheticScenes : public Stage {
 public:
  static StageInfo registration();

 private:
  void declareOptions(OptionTable& options) override;
  void checkOptions(StageCheck& check) override;
  void process(StageContext& ctx) override;
  /// Builds, scans and writes one scene folder from the library meshes (by object name).
  void writeScene(StageContext& ctx, const std::map<std::string, Mesh>& library, const FurnitureLibrary& furniture,
                  const std::string& scene, std::size_t index, const std::string& key) const;

  std::int64_t count_ = 2;          // number of scenes
  std::int64_t firstId_ = 9000;     // scene id of the first scene
  std::vector<std::string> kinds_;  // room kinds to draw from
  std::vector<double> roomSize_;    // [min, max] room side in metres
  double resolution_ = 0.05;        // tessellation step of every surface, metres
  double noise_ = 0.002;            // vertex jitter (standard deviation), metres; CAD mode only
  std::vector<std::string> props_;  // library objects to put on Place surfaces
  std::int64_t propsPerSurface_ = 2;
  bool scan_ = true;                  // scan like an RGB-D camera (else write the CAD tessellation)
  std::int64_t frames_ = 96;          // depth frames of the scan
  std::int64_t scanWidth_ = 160;      // rays per frame across (height: 3/4 of it)
  double tsdfVoxel_ = 0.02;           // TSDF voxel, metres
  bool depthNoise_ = true;            // the sensor's depth noise
  std::string furniture_ = "boxes";   // boxes, or unseen (catalogue models no pair was trained on)
  std::string kindOrder_ = "random";  // random, or cycle (scene i: room_kinds[i % n])
  double surfaceNoise_ = 0;           // metres along the normals, added to the finished mesh
};

}  // namespace aff
