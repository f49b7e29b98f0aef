// Watertight remeshing of open or badly oriented triangle meshes (CAD models with cracks, missing
// faces, single-sided sheets or flipped faces) through OpenVDB: the surface is thickened into a thin
// shell (the unsigned distance field's sub-level set at `thickness`), every region the shell encloses
// is filled, and the boundary of the result is meshed with volumeToMesh. The output is closed and
// outward-facing by construction; it stands `thickness` proud of the input surface.
#pragma once

#include "pipeline/core/types.h"

namespace aff {

struct WatertightOptions {
  double voxel = 0.001;     // metres; the remeshing resolution
  double thickness = 0.0;   // metres; the shell's half-thickness, 0 for 0.75 voxel (resolves any sheet)
  double adaptivity = 0.0;  // volumeToMesh adaptivity in [0, 1]: 0 keeps every voxel's polygon
  /// Throws aff::Error naming the option and its value when a field is out of range.
  void check() const;
};

/// The closed, consistently outward-oriented surface of `mesh` thickened by the options' thickness.
/// Throws aff::Error when the mesh has no faces or would need more than 4e8 voxels.
Mesh makeWatertight(const Mesh& mesh, const WatertightOptions& options);

}  // namespace aff
