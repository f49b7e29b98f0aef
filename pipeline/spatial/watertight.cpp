#include "pipeline/spatial/watertight.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetUtil.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/SignedFloodFill.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <cmath>
#include <sstream>

#include "pipeline/core/error.h"
#include "pipeline/io/vdb_store.h"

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

  std::vector<openvdb::Vec3s> points;
  points.reserve(mesh.positions.size());
  for (const auto& p : mesh.positions) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<openvdb::Vec3I> triangles;
  triangles.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces) triangles.emplace_back(f[0], f[1], f[2]);
  const auto xform = openvdb::math::Transform::createLinearTransform(h);
  // The band must reach past the shell on both sides, so that the shell's surface is interpolated
  // from exact distances and the flood fill sees a closed band.
  const float band = float(std::ceil(t / h) + 3);
  auto shell = openvdb::tools::meshToUnsignedDistanceField<openvdb::FloatGrid>(*xform, points, triangles, {}, band);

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

  std::vector<openvdb::Vec3s> outPoints;
  std::vector<openvdb::Vec3I> outTriangles;
  std::vector<openvdb::Vec4I> outQuads;
  openvdb::tools::volumeToMesh(*shell, outPoints, outTriangles, outQuads, 0.0, options.adaptivity);
  Mesh out;
  out.positions.reserve(outPoints.size());
  for (const auto& p : outPoints) out.positions.emplace_back(p.x(), p.y(), p.z());
  out.faces.reserve(outTriangles.size() + 2 * outQuads.size());
  // volumeToMesh winds faces clockwise seen from outside; reverse them for outward normals.
  for (const auto& f : outTriangles) out.faces.push_back({f[2], f[1], f[0]});
  for (const auto& q : outQuads) {
    out.faces.push_back({q[2], q[1], q[0]});
    out.faces.push_back({q[3], q[2], q[0]});
  }
  if (!mesh.colors.empty()) out.colors.assign(out.positions.size(), mesh.colors.front());
  return out;
}

}  // namespace aff
