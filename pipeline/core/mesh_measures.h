// Measures of a triangle mesh used to check models: area, enclosed volume (divergence theorem, so
// only meaningful for closed, consistently oriented meshes) and the edges that are not shared by
// exactly two faces.
#pragma once

#include <cstddef>

#include "pipeline/core/types.h"

namespace aff {

struct MeshMeasures {
  double area = 0;                   // m^2
  double volume = 0;                 // m^3, positive for outward-facing closed meshes
  std::size_t edges = 0;             // distinct undirected edges
  std::size_t boundaryEdges = 0;     // used by one face: holes
  std::size_t nonManifoldEdges = 0;  // used by three or more faces
  bool closed() const { return edges > 0 && boundaryEdges == 0 && nonManifoldEdges == 0; }
  /// Share of edges that are boundary edges (0 for closed meshes).
  double openFraction() const { return edges ? double(boundaryEdges) / double(edges) : 1.0; }
};

MeshMeasures measure(const Mesh& mesh);

}  // namespace aff
