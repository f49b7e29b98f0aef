#include "pipeline/core/types.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

namespace aff {

void transform(Mesh& mesh, const Mat4d& m) {
  const Eigen::Matrix3d linear = m.topLeftCorner<3, 3>();
  const Vec3d translation = m.topRightCorner<3, 1>();
  for (auto& p : mesh.positions) p = (linear * p.cast<double>() + translation).cast<float>();
  if (!mesh.normals.empty()) {
    const Eigen::Matrix3d normalMatrix = linear.inverse().transpose();
    for (auto& n : mesh.normals) {
      Vec3d t = normalMatrix * n.cast<double>();
      const double len = t.norm();
      if (len > 0) t /= len;
      n = t.cast<float>();
    }
  }
}

Eigen::Matrix3d rotationFromDegrees(const Vec3d& d) {
  const double k = M_PI / 180.0;
  return (Eigen::AngleAxisd(d.z() * k, Vec3d::UnitZ()) * Eigen::AngleAxisd(d.y() * k, Vec3d::UnitY()) *
          Eigen::AngleAxisd(d.x() * k, Vec3d::UnitX()))
      .toRotationMatrix();
}

std::string formatBox(const Aabb& box) {
  if (box.empty()) return "(empty)";
  char out[160];
  std::snprintf(out, sizeof out, "[%.3f, %.3f, %.3f] - [%.3f, %.3f, %.3f]", box.min.x(), box.min.y(), box.min.z(),
                box.max.x(), box.max.y(), box.max.z());
  return out;
}

}  // namespace aff
