#include "pipeline/spatial/watertight.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetUtil.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/SignedFloodFill.h>

#include <cmath>
#include <sstream>

#include "pipeline/core/error.h"
#include "pipeline/io/vdb_store.h"
#include "pipeline/spatial/vdb_mesh.h"

namespace aff {

void WatertightOptions::check() const {
  auto fail = [](const std::string& what, double value, const std::string& allowed) {
    std::ostringstream s;
    s << "watertight remeshing: " << what << " = " << value << " is not allowed (allowed: " << allowed << ")";
    throw Error(s.str());
  };
  if (!(voxel > 0) || !std::isfinite(voxel)) fail("voxel", voxel, "> 0 metres");
  if (!(thickness >= 0) || !std::isfinite(thickness)) fail("thickness", thickness, ">= 0 metres");
  if (thickness > 0 && thickness < 0.5 * voxel)
    fail("thickness", thickness, "0, or at least half the voxel " + std::to_string(voxel));
  if (!(adaptivity >= 0 && adaptivity <= 1)) fail("adaptivity", adaptivity, "0 to 1");
}

Mesh makeWatertight(const Mesh& mesh, const WatertightOptions& options) {
  options.check();
  if (mesh.faces.empty()) throw Error("watertight remeshing: the mesh has no faces");
  const double h = options.voxel;
  const double t = options.thickness > 0 ? options.thickness : 0.75 * h;
  const Vec3d cells = boundsOf(mesh).size() / h;
  if (!cells.allFinite() || cells.maxCoeff() > 20000 || (cells.array() + 8).prod() > 4e8)
    throw Error("watertight remeshing: the mesh spans " + std::to_string(cells.x()) + " x " +
                std::to_string(cells.y()) + " x " + std::to_string(cells.z()) + " voxels of " + std::to_string(h) +
                " m; use a larger voxel");
  initializeVdb();

  const VdbMesh input = toVdbMesh(mesh);
  const auto xform = openvdb::math::Transform::createLinearTransform(h);
  // The band must reach past the shell on both sides, so that the shell's surface is interpolated
  // from exact distances and the flood fill sees a closed band.
  const float band = float(std::ceil(t / h) + 3);
  auto shell =
      openvdb::tools::meshToUnsignedDistanceField<openvdb::FloatGrid>(*xform, input.points, input.triangles, {}, band);

  // The shell {u < t} as a level set: negative inside the thickened surface.
  const float offset = float(t);
  for (auto it = shell->tree().beginValueOn(); it; ++it) it.setValue(*it - offset);
  shell->tree().root().setBackground(shell->background() - offset, /*updateChildNodes=*/true);
  shell->setGridClass(openvdb::GRID_LEVEL_SET);

  // Regions the shell encloses (a closed bottle's inside, a box's inside with cracks narrower than
  // twice the thickness) become solid: their voxels flip sign, so their side of the shell is no
  // longer a surface. Open regions (a mug's inside) stay outside.
  const auto enclosed = openvdb::tools::extractEnclosedRegion(*shell, 0.f);
  for (auto it = shell->tree().beginValueOn(); it; ++it)
    if (*it > 0 && enclosed->tree().isValueOn(it.getCoord())) it.setValue(-*it);
  openvdb::tools::signedFloodFill(shell->tree());

  Mesh out = levelSetToMesh(*shell, options.adaptivity);
  if (!mesh.colors.empty()) out.colors.assign(out.positions.size(), mesh.colors.front());
  return out;
}

}  // namespace aff
