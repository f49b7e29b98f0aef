// Truncated signed distance fusion of depth measurements in OpenVDB grids (as KinectFusion and
// VDBFusion do), then meshing of the zero crossing with OpenVDB's volumeToMesh. Only voxels that
// some ray has seen are meshed, so unobserved space leaves holes, as in a real reconstruction.
// Integration is sequential: the result depends only on the order of the measurements.
#pragma once

#include <cstdint>
#include <memory>

#include "pipeline/core/types.h"

namespace aff {

struct TsdfOptions {
  double voxelSize = 0.01;   // metres
  double truncation = 0.04;  // metres; at least two voxels
  float maxWeight = 64.f;    // running-average cap, so late frames still count
};

class TsdfVolume {
 public:
  /// Throws aff::Error for a voxel size <= 0 or a truncation under two voxels.
  explicit TsdfVolume(const TsdfOptions& options);
  ~TsdfVolume();
  TsdfVolume(const TsdfVolume&) = delete;
  TsdfVolume& operator=(const TsdfVolume&) = delete;

  /// Integrates one depth measurement: the surface seen at `point` from `camera`, with its colour.
  /// Updates the voxels along the ray within the truncation band around `point`.
  void integrate(const Vec3f& camera, const Vec3f& point, const Rgba8& colour);

  /// The zero crossing as a triangle mesh with per-vertex colour (quads split along a fixed
  /// diagonal). Empty when nothing was integrated.
  Mesh extractMesh() const;

  std::size_t observedVoxels() const;

 private:
  struct Grids;
  TsdfOptions options_;
  std::unique_ptr<Grids> grids_;
};

}  // namespace aff
