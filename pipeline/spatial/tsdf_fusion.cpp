#include "pipeline/spatial/tsdf_fusion.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Morphology.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <algorithm>
#include <cmath>

#include "pipeline/core/error.h"

namespace aff {

struct TsdfVolume::Grids {
  openvdb::FloatGrid::Ptr tsdf, weight;
  openvdb::Vec3SGrid::Ptr colour;
  openvdb::FloatGrid::Accessor tsdfAccess, weightAccess;
  openvdb::Vec3SGrid::Accessor colourAccess;
  explicit Grids(double voxel, float truncation)
      : tsdf(openvdb::FloatGrid::create(truncation)),
        weight(openvdb::FloatGrid::create(0.f)),
        colour(openvdb::Vec3SGrid::create(openvdb::Vec3s(0.f))),
        tsdfAccess(tsdf->getAccessor()),
        weightAccess(weight->getAccessor()),
        colourAccess(colour->getAccessor()) {
    const auto transform = openvdb::math::Transform::createLinearTransform(voxel);
    tsdf->setTransform(transform);
    weight->setTransform(transform);
    colour->setTransform(transform);
    tsdf->setGridClass(openvdb::GRID_LEVEL_SET);
  }
};

TsdfVolume::TsdfVolume(const TsdfOptions& options) : options_(options) {
  if (!(options.voxelSize > 0)) throw Error("TSDF voxel size must be > 0");
  if (options.truncation < 2 * options.voxelSize) throw Error("TSDF truncation must be at least two voxels");
  openvdb::initialize();
  grids_ = std::make_unique<Grids>(options.voxelSize, float(options.truncation));
}

TsdfVolume::~TsdfVolume() = default;

void TsdfVolume::integrate(const Vec3f& camera, const Vec3f& point, const Rgba8& colour) {
  const Vec3f ray = point - camera;
  const float depth = ray.norm();
  if (!(depth > 0)) return;
  const Vec3f dir = ray / depth;
  const float truncation = float(options_.truncation), voxel = float(options_.voxelSize);
  const openvdb::Vec3s rgb(colour.r / 255.f, colour.g / 255.f, colour.b / 255.f);
  // Voxels along the ray from `truncation` in front of the surface to `truncation` behind it,
  // sampled at a third of a voxel; each voxel is updated once per ray.
  openvdb::Coord last(std::numeric_limits<int>::min());
  const int steps = int(std::ceil(2 * truncation / (voxel / 3)));
  for (int s = 0; s <= steps; ++s) {
    const float along = depth - truncation + 2 * truncation * float(s) / float(steps);
    if (along <= 0) continue;
    const Vec3f x = camera + dir * along;
    const openvdb::Coord ijk(int(std::floor(x.x() / voxel + 0.5f)), int(std::floor(x.y() / voxel + 0.5f)),
                             int(std::floor(x.z() / voxel + 0.5f)));
    if (ijk == last) continue;
    last = ijk;
    // Signed distance along the ray from the voxel centre to the measured surface (projective).
    const Vec3f centre = Vec3f(float(ijk.x()), float(ijk.y()), float(ijk.z())) * voxel;
    const float sdf = std::clamp(depth - (centre - camera).dot(dir), -truncation, truncation);
    const float w = grids_->weightAccess.getValue(ijk);
    const float value = grids_->tsdfAccess.getValue(ijk);
    const float next = std::min(w + 1.f, options_.maxWeight);
    grids_->tsdfAccess.setValue(ijk, w > 0 ? (value * w + sdf) / (w + 1.f) : sdf);
    grids_->weightAccess.setValue(ijk, next);
    if (std::abs(sdf) < truncation) {
      const openvdb::Vec3s c = grids_->colourAccess.getValue(ijk);
      grids_->colourAccess.setValue(ijk, w > 0 ? (c * w + rgb) / (w + 1.f) : rgb);
    }
  }
}

std::size_t TsdfVolume::observedVoxels() const { return std::size_t(grids_->weight->activeVoxelCount()); }

Mesh TsdfVolume::extractMesh() const {
  Mesh mesh;
  if (grids_->weight->activeVoxelCount() == 0) return mesh;
  // Only crossings between observed voxels: the observed region shrunk by one voxel, so that the
  // step from the band's far side to unobserved background never makes a surface.
  auto mask = openvdb::BoolGrid::create(false);
  mask->setTransform(grids_->tsdf->transform().copy());
  mask->topologyUnion(*grids_->weight);
  openvdb::tools::erodeActiveValues(mask->tree(), 1, openvdb::tools::NN_FACE_EDGE_VERTEX);
  openvdb::tools::VolumeToMesh mesher(0.0, 0.0);
  mesher.setSurfaceMask(mask);
  mesher(*grids_->tsdf);
  const auto& points = mesher.pointList();
  mesh.positions.reserve(mesher.pointListSize());
  mesh.colors.reserve(mesher.pointListSize());
  const auto colourSampler = grids_->colour->getConstAccessor();
  const double voxel = options_.voxelSize;
  for (std::size_t i = 0; i < mesher.pointListSize(); ++i) {
    const openvdb::Vec3s& p = points[i];
    mesh.positions.emplace_back(p.x(), p.y(), p.z());
    const openvdb::Coord ijk(int(std::floor(p.x() / voxel + 0.5)), int(std::floor(p.y() / voxel + 0.5)),
                             int(std::floor(p.z() / voxel + 0.5)));
    const openvdb::Vec3s c = colourSampler.getValue(ijk);
    auto byte = [](float v) { return std::uint8_t(std::clamp(int(std::lround(v * 255.f)), 0, 255)); };
    mesh.colors.push_back({byte(c.x()), byte(c.y()), byte(c.z()), 255});
  }
  // volumeToMesh winds faces clockwise seen from the positive (observed, free) side; reverse them so
  // that normals face the cameras.
  for (std::size_t n = 0; n < mesher.polygonPoolListSize(); ++n) {
    const auto& pool = mesher.polygonPoolList()[n];
    for (std::size_t q = 0; q < pool.numQuads(); ++q) {
      const openvdb::Vec4I& v = pool.quad(q);
      mesh.faces.push_back({v[2], v[1], v[0]});
      mesh.faces.push_back({v[3], v[2], v[0]});
    }
    for (std::size_t t = 0; t < pool.numTriangles(); ++t) {
      const openvdb::Vec3I& v = pool.triangle(t);
      mesh.faces.push_back({v[2], v[1], v[0]});
    }
  }
  return mesh;
}

}  // namespace aff
