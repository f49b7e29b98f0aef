// Core geometric types shared by every layer: meshes and point sets with per-vertex colour, and boxes.
// Units are metres, +Z is up (ScanNet's convention).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace aff {

using Vec3f = Eigen::Vector3f;
using Vec3d = Eigen::Vector3d;
using Mat4d = Eigen::Matrix4d;

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba8& x, const Rgba8& y) {
    return x.r == y.r && x.g == y.g && x.b == y.b && x.a == y.a;
  }
};

/// Axis-aligned box; empty (min > max) until a point is added.
struct Aabb {
  Vec3d min = Vec3d::Constant(std::numeric_limits<double>::infinity());
  Vec3d max = Vec3d::Constant(-std::numeric_limits<double>::infinity());
  bool empty() const { return (min.array() > max.array()).any(); }
  void extend(const Vec3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  Vec3d size() const { return empty() ? Vec3d::Zero() : Vec3d(max - min); }
};

/// A point set with optional per-point colour (colors is empty or has one entry per point).
/// Models the "cloud" concept used by spatial algorithms: size() and position(i).
struct PointCloud {
  std::vector<Vec3f> positions;
  std::vector<Rgba8> colors;
  std::size_t size() const { return positions.size(); }
  const Vec3f& position(std::size_t i) const { return positions[i]; }
  bool hasColors() const { return !colors.empty(); }
};

/// A triangle mesh with optional per-vertex colour and normals.
struct Mesh {
  std::vector<Vec3f> positions;
  std::vector<Rgba8> colors;   // empty or one per vertex
  std::vector<Vec3f> normals;  // empty or one per vertex
  std::vector<std::array<std::uint32_t, 3>> faces;
  std::size_t size() const { return positions.size(); }
  const Vec3f& position(std::size_t i) const { return positions[i]; }
  bool hasColors() const { return !colors.empty(); }
};

/// The squared distance, always evaluated as dx*dx + dy*dy + dz*dz from left to right (Eigen's
/// squaredNorm() sums in another order), so that every nearest-neighbour search and every reference
/// compares the very same float values.
inline float squaredDistance(const Vec3f& a, const Vec3f& b) {
  const float dx = a.x() - b.x(), dy = a.y() - b.y(), dz = a.z() - b.z();
  return dx * dx + dy * dy + dz * dz;
}

/// Bounding box of anything with size() and position(i).
template <class Cloud>
Aabb boundsOf(const Cloud& cloud) {
  Aabb box;
  for (std::size_t i = 0; i < cloud.size(); ++i) box.extend(cloud.position(i).template cast<double>());
  return box;
}

/// The rotation about X, then Y, then Z by the given angles in degrees (R = Rz * Ry * Rx).
Eigen::Matrix3d rotationFromDegrees(const Vec3d& degrees);

/// Applies a rigid (or any affine) 4x4 transform to positions and rotates normals accordingly.
void transform(Mesh& mesh, const Mat4d& m);

/// "[x0, y0, z0] - [x1, y1, z1]" with millimetre precision, for logs.
std::string formatBox(const Aabb& box);

}  // namespace aff
