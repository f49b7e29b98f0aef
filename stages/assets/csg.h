// Procedural solids: a CSG tree of primitives (box, cylinder, cone, sphere, ellipsoid, torus,
// capsule) combined by union, difference, intersection and shell, described in YAML, evaluated as a
// signed distance and meshed through an OpenVDB level set (volumeToMesh). Units are metres.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pipeline/core/types.h"
#include "pipeline/engine/config_node.h"

namespace aff {

/// One node of a CSG tree. Primitives carry a rigid placement (centre, then rotation about X, Y, Z).
struct CsgNode {
  enum class Kind { Box, Cylinder, Cone, Sphere, Ellipsoid, Torus, Capsule, Union, Difference, Intersection, Shell };
  Kind kind = Kind::Sphere;
  // Primitive parameters (which ones apply depends on kind).
  Vec3d size = Vec3d::Zero();                  // box: full edge lengths; ellipsoid: radii
  double radius = 0;                           // cylinder, sphere, capsule; cone: bottom radius; box: corner rounding
  double radius2 = 0;                          // cone: top radius; torus: minor radius
  double height = 0;                           // cylinder, cone (along local +Z, centred)
  double major = 0;                            // torus: major radius (in the local XY plane)
  Vec3d a = Vec3d::Zero(), b = Vec3d::Zero();  // capsule end points
  double thickness = 0;                        // shell: wall thickness inside the child's surface
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // local -> parent
  Vec3d center = Vec3d::Zero();
  std::vector<CsgNode> children;

  /// Signed distance (negative inside) at `p`; exact for primitives, a bound for combinations.
  double distance(const Vec3d& p) const;
  /// A box that contains the solid.
  Aabb bounds() const;
};

/// Parses a CSG node from YAML, e.g. `{difference: [{cylinder: {radius: 0.04, height: 0.1}}, ...]}`.
/// Problems are reported into `diag` with their file:line:col, prefixed with `context`.
CsgNode parseCsg(const ConfigNode& node, const std::string& context, Diagnostics& diag);

/// Meshes the solid through an OpenVDB level set of voxel size `voxel`; triangles, outward-facing.
/// Throws aff::Error when the solid is empty at that resolution.
Mesh meshCsg(const CsgNode& solid, double voxel);

}  // namespace aff
