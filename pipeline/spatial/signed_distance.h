// The signed distance to a closed mesh in a narrow band around its surface: an OpenVDB level set
// (meshToLevelSet) sampled trilinearly. Contact finding for the training poses, and the collision
// and support tests of the evaluation, read it; OpenVDB stays in the .cpp file.
#pragma once

#include <memory>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

/// Signed distance to a closed mesh (negative inside) in a narrow band around its surface; beyond
/// the band the magnitude saturates at band() with the correct sign.
class SignedDistanceField {
 public:
  /// `voxel` is the grid resolution in metres; the band reaches `reach` metres (at least 4 voxels) on
  /// each side of the surface: distances beyond it read as band().
  SignedDistanceField(const Mesh& mesh, double voxel, double reach = 0.0);
  ~SignedDistanceField();
  SignedDistanceField(const SignedDistanceField&) = delete;
  SignedDistanceField& operator=(const SignedDistanceField&) = delete;

  /// Trilinear distance at `p`. Thread-safe.
  double distance(const Vec3d& p) const;
  /// True if `d`, a value read from this field, is a real distance rather than "beyond the band".
  bool inBand(double d) const { return std::abs(d) < band_ * (1 - 1e-6); }
  /// The smallest distance over `points` shifted by `offset`.
  double minDistance(const std::vector<Vec3f>& points, const Vec3d& offset = Vec3d::Zero()) const;
  /// How many of `points` read a distance below `level`, counting no further than `stopAfter` + 1.
  /// One cached accessor for all of them: far faster than distance() per point when they are near
  /// each other. Thread-safe.
  std::size_t countBelow(const std::vector<Vec3d>& points, double level, std::size_t stopAfter) const;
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

}  // namespace aff
