// Scanning a synthetic room like an RGB-D camera: depth frames ray-cast with Embree from a camera
// loop around the room, with the missing returns (range limits, grazing angles) and the depth
// noise of a structured-light sensor, fused into a TSDF (OpenVDB) and meshed, so that the scene
// has the holes, noise and vertex density of a real reconstruction rather than perfect CAD.
#pragma once

#include <cstdint>

#include "pipeline/core/types.h"

namespace aff {

struct ScanOptions {
  int frames = 96;                        // depth frames along the camera loop
  int width = 160, height = 120;          // rays per frame (a 640 x 480 sensor, subsampled)
  double fovX = 58.0;                     // horizontal field of view in degrees (Structure sensor, as ScanNet)
  double minRange = 0.4, maxRange = 4.0;  // metres; returns outside are missing
  double grazingLimit = 80.0;             // degrees between ray and normal beyond which no return comes back
  bool noise = true;                      // sigma(z) = 0.0012 + 0.0019 (z - 0.4)^2 m along the ray
  double voxel = 0.01;                    // TSDF voxel (the mesh's vertex spacing), metres
  double truncation = 0.04;               // TSDF truncation, metres
};

struct ScanStats {
  std::size_t rays = 0, returns = 0, outOfRange = 0, grazing = 0, dropped = 0;
};

/// Scans `cad` (coloured, in the room frame: floor at z = 0, room from (0, 0) to `extent`) and
/// returns the fused, meshed reconstruction with per-vertex colour. Deterministic for a seed, at
/// any thread count. Throws aff::Error if no ray returned.
Mesh scanRoom(const Mesh& cad, const Vec3d& extent, const ScanOptions& options, std::uint64_t seed,
              ScanStats* stats = nullptr);

/// Moves every vertex of `mesh` along its normal (the area-weighted normal of its faces) by a
/// Gaussian of standard deviation `sigma` metres, independently per vertex: the surface noise a
/// fusion leaves in a real scan, beyond the sensor's. Deterministic for a seed.
void addSurfaceNoise(Mesh& mesh, double sigma, std::uint64_t seed);

}  // namespace aff
