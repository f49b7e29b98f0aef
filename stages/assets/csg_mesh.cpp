// Meshing of CSG solids through OpenVDB: the signed distance is sampled in a narrow band of a
// FloatGrid (in parallel, one z slab per task), the inside is flood-filled, and volumeToMesh extracts
// the zero crossing. Kept apart from csg.cpp because OpenVDB's headers are slow to compile.
#include <openvdb/openvdb.h>
#include <openvdb/tools/SignedFloodFill.h>
#include <tbb/blocked_range.h>

#include <cmath>

#include "pipeline/core/error.h"
#include "pipeline/core/parallel.h"
#include "pipeline/io/vdb_store.h"
#include "pipeline/spatial/vdb_mesh.h"
#include "stages/assets/csg.h"

namespace aff {

Mesh meshCsg(const CsgNode& solid, double voxel) {
  initializeVdb();
  if (!(voxel > 0)) throw Error("CSG meshing needs a positive voxel size");
  const Aabb box = solid.bounds();
  if (box.empty()) throw Error("the CSG solid is empty (its bounds are empty)");
  const double band = 3.0 * voxel;
  // Check the extent in doubles before anything becomes an int (garbage sizes would overflow).
  const Vec3d cells = box.size() / voxel;
  if (!box.min.allFinite() || !box.max.allFinite() || cells.maxCoeff() > 20000 || cells.prod() > 4e8)
    throw Error("the CSG solid spans " + std::to_string(box.size().x()) + " x " + std::to_string(box.size().y()) +
                " x " + std::to_string(box.size().z()) + " m, too many voxels of " + std::to_string(voxel) +
                " m (check the units: metres)");
  const openvdb::Coord lo(int(std::floor(box.min.x() / voxel)) - 4, int(std::floor(box.min.y() / voxel)) - 4,
                          int(std::floor(box.min.z() / voxel)) - 4);
  const openvdb::Coord hi(int(std::ceil(box.max.x() / voxel)) + 4, int(std::ceil(box.max.y() / voxel)) + 4,
                          int(std::ceil(box.max.z() / voxel)) + 4);
  const std::size_t nx = std::size_t(hi.x() - lo.x() + 1), ny = std::size_t(hi.y() - lo.y() + 1),
                    nz = std::size_t(hi.z() - lo.z() + 1);
  if (double(nx) * double(ny) * double(nz) > 4e8)
    throw Error("the CSG solid needs " + std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz) +
                " voxels at " + std::to_string(voxel) + " m; use a larger voxel");

  // Distances in the narrow band only; everything else is decided by the flood fill.
  std::vector<float> dense(nx * ny * nz);
  parallelFor(tbb::blocked_range<std::size_t>(0, nz, 4), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t k = r.begin(); k != r.end(); ++k)
      for (std::size_t j = 0; j < ny; ++j)
        for (std::size_t i = 0; i < nx; ++i) {
          const Vec3d p((lo.x() + double(i)) * voxel, (lo.y() + double(j)) * voxel, (lo.z() + double(k)) * voxel);
          dense[(k * ny + j) * nx + i] = float(solid.distance(p));
        }
  });
  auto grid = openvdb::FloatGrid::create(float(band));
  grid->setTransform(openvdb::math::Transform::createLinearTransform(voxel));
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  auto acc = grid->getAccessor();
  std::size_t inside = 0;
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        const float d = dense[(k * ny + j) * nx + i];
        inside += d < 0;
        if (std::abs(d) < band) acc.setValue(openvdb::Coord(lo.x() + int(i), lo.y() + int(j), lo.z() + int(k)), d);
      }
  if (inside == 0) throw Error("the CSG solid is empty at a voxel size of " + std::to_string(voxel) + " m");
  openvdb::tools::signedFloodFill(grid->tree());
  return levelSetToMesh(*grid, 0.0);
}

}  // namespace aff
