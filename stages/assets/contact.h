// Contact between a query object and a scene object: the scene's signed distance field (an OpenVDB
// level set built with meshToLevelSet) and "drop to contact", which lowers a point set along -Z until
// it comes within a gap of the scene. Used to compute and to check the training poses of the pairs.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

/// Signed distance to a closed mesh (negative inside) in a narrow band around its surface; beyond
/// the band the magnitude saturates at band() with the correct sign.
class SceneSdf {
 public:
  /// `voxel` is the grid resolution in metres; the band reaches `reach` metres (at least 4 voxels) on
  /// each side of the surface: distances beyond it read as band().
  SceneSdf(const Mesh& mesh, double voxel, double reach = 0.0);
  ~SceneSdf();
  SceneSdf(const SceneSdf&) = delete;
  SceneSdf& operator=(const SceneSdf&) = delete;

  /// Trilinear distance at `p`. Thread-safe.
  double distance(const Vec3d& p) const;
  /// True if `d`, a value read from this field, is a real distance rather than "beyond the band".
  bool inBand(double d) const { return std::abs(d) < band_ * (1 - 1e-6); }
  /// The smallest distance over `points` shifted by `offset`.
  double minDistance(const std::vector<Vec3f>& points, const Vec3d& offset = Vec3d::Zero()) const;
  double voxel() const { return voxel_; }
  double band() const { return band_; }
  const Aabb& bounds() const { return bounds_; }

 private:
  struct Grid;
  std::unique_ptr<Grid> grid_;
  double voxel_;
  double band_;
  Aabb bounds_;
};

/// Lowers `points` (shifted by `start`) along -Z until their smallest distance to the scene reaches
/// `gap`, to within a micrometre. Returns the final offset, or nothing if they pass below the scene's
/// bottom without touching it. Throws aff::Error if the start position is already closer than `gap`.
std::optional<Vec3d> dropToContact(const SceneSdf& scene, const std::vector<Vec3f>& points, const Vec3d& start,
                                   double gap);

}  // namespace aff
