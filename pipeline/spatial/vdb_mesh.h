// Conversions between the project's Mesh and OpenVDB's mesh arrays, shared by the .cpp files that
// already work with OpenVDB grids (level sets of CSG solids, scene SDFs, watertight remeshing). It
// includes OpenVDB's headers: include it from .cpp files only, never from a public header.
#pragma once

#include <openvdb/openvdb.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <vector>

#include "pipeline/core/types.h"

namespace aff {

/// A mesh as OpenVDB's mesh-to-volume tools take it.
struct VdbMesh {
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
};

inline VdbMesh toVdbMesh(const Mesh& mesh) {
  VdbMesh out;
  out.points.reserve(mesh.positions.size());
  for (const auto& p : mesh.positions) out.points.emplace_back(p.x(), p.y(), p.z());
  out.triangles.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces) out.triangles.emplace_back(f[0], f[1], f[2]);
  return out;
}

/// The zero crossing of a level set (volumeToMesh at `adaptivity`) as triangles facing outwards:
/// volumeToMesh winds its faces clockwise seen from outside, so they are reversed, and its quads
/// are split along a fixed diagonal.
inline Mesh levelSetToMesh(const openvdb::FloatGrid& grid, double adaptivity) {
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  openvdb::tools::volumeToMesh(grid, points, triangles, quads, 0.0, adaptivity);
  Mesh mesh;
  mesh.positions.reserve(points.size());
  for (const auto& p : points) mesh.positions.emplace_back(p.x(), p.y(), p.z());
  mesh.faces.reserve(triangles.size() + 2 * quads.size());
  for (const auto& t : triangles) mesh.faces.push_back({t[2], t[1], t[0]});
  for (const auto& q : quads) {
    mesh.faces.push_back({q[2], q[1], q[0]});
    mesh.faces.push_back({q[3], q[2], q[0]});
  }
  return mesh;
}

}  // namespace aff
