#include "pipeline/core/mesh_measures.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace aff {

MeshMeasures measure(const Mesh& mesh) {
  MeshMeasures m;
  std::vector<std::uint64_t> edges;
  edges.reserve(mesh.faces.size() * 3);
  for (const auto& f : mesh.faces) {
    const Vec3d a = mesh.positions[f[0]].cast<double>(), b = mesh.positions[f[1]].cast<double>(),
                c = mesh.positions[f[2]].cast<double>();
    m.area += 0.5 * (b - a).cross(c - a).norm();
    m.volume += a.dot(b.cross(c)) / 6.0;
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t u = f[std::size_t(k)], v = f[std::size_t((k + 1) % 3)];
      edges.push_back(std::min(u, v) << 32 | std::max(u, v));
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    ++m.edges;
    if (j - i == 1) ++m.boundaryEdges;
    if (j - i > 2) ++m.nonManifoldEdges;
    i = j;
  }
  return m;
}

}  // namespace aff
