// Exact nearest neighbours by walking the Delaunay graph (CGAL's 3D Delaunay triangulation, kept only
// as a compact adjacency list). From a start vertex, step to any neighbour nearer the query until
// none is: in a Delaunay triangulation, a vertex nearer the query than all its neighbours is a
// nearest point (also in degenerate, cospherical configurations). Started from the previous answer,
// a batch of nearby queries (prediction's centroids, which lie on a 1 cm grid) takes a step or two
// each, far fewer distance evaluations than a tree descent.
#pragma once

#include <cstdint>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

class DelaunayWalkIndex {
 public:
  /// Triangulates `points` (copied). Duplicate positions share one vertex, represented by their
  /// lowest index. Throws aff::Error if there are more points than 32-bit indices can hold.
  explicit DelaunayWalkIndex(std::vector<Vec3f> points);

  /// Where a walk stands: the vertex it ended on, so that the next walk starts there without looking
  /// its point up (a dependent load per walk, on prediction's chains of walks).
  struct Cursor {
    std::uint32_t block = 0;
  };

  /// The index of a point nearest to `query`, starting the walk at point `start`. Distances are
  /// compared as (p - query).squaredNorm() in float, the expression of the brute-force reference and
  /// the Embree index, so the answer's distance equals theirs; among points at exactly that distance
  /// it is the lowest index of those the walk reaches (float coincidences between points that are
  /// not Delaunay neighbours can pick another one). Thread-safe.
  /// `position`, when given, receives the answer's position, read from the block the walk ends on
  /// (the point array is another cache miss).
  std::uint32_t nearest(const Vec3f& query, std::uint32_t start, Vec3f* position = nullptr) const {
    Cursor at = cursor(start);
    return nearest(query, at, position);
  }

  /// A cursor on point `i`'s vertex.
  Cursor cursor(std::uint32_t i) const { return Cursor{blockOf_[i]}; }
  /// As nearest() above, starting at `at` and leaving it on the answer's vertex.
  std::uint32_t nearest(const Vec3f& query, Cursor& at, Vec3f* position = nullptr) const;

  std::size_t size() const { return points_.size(); }
  const Vec3f& position(std::size_t i) const { return points_[i]; }
  /// Edges per vertex, on average (for reports).
  double meanDegree() const;

 private:
  // The graph as one array of 64-byte quads, one block per vertex: a header quad {position in lane
  // 0, link[0] = number of neighbour quads, link[1] = the original index}, then its neighbours four
  // to a quad, coordinates by axis (so four distances are one vector operation) and links to their
  // blocks; padding lanes lie far away and lead back to the vertex. A step reads one contiguous
  // block, and moving to a neighbour needs no index lookup.
  static constexpr std::uint32_t kLanes = 4;
  struct Quad {
    float x[kLanes], y[kLanes], z[kLanes];
    std::uint32_t link[kLanes];
  };
  std::vector<Vec3f> points_;           // as given
  std::vector<std::uint32_t> blockOf_;  // per point: the block of its vertex
  std::vector<Quad> quads_;
  std::size_t vertices_ = 0, edges_ = 0;
};

}  // namespace aff
