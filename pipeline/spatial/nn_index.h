// Exact nearest-neighbour queries over a point set with Embree point queries: the points, in Morton
// order, are Embree user geometry in leaves of one or more points (a bounds callback per leaf), the query state
// travels in the query's userPtr, and the point-query callback measures each candidate itself and
// only ever shrinks the search radius. "Nearest" compares (p - q).squaredNorm() in float; ties go to
// the lowest index.
// Thread-safe for queries; used for provenance vectors (training) and test vectors (prediction).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

class NearestNeighbourIndex {
 public:
  /// Builds the BVH over `points` (copied), `leafSize` points per Embree primitive (1 answers plain
  /// queries fastest; 16 suits ball-constrained queries far outside the ball). Throws aff::Error if
  /// Embree fails.
  explicit NearestNeighbourIndex(std::vector<Vec3f> points, std::uint32_t leafSize = 1);
  ~NearestNeighbourIndex();
  NearestNeighbourIndex(const NearestNeighbourIndex&) = delete;
  NearestNeighbourIndex& operator=(const NearestNeighbourIndex&) = delete;

  struct Hit {
    bool found = false;
    std::uint32_t index = 0;  // of the nearest point; ties go to the lowest index
    float distance = std::numeric_limits<float>::infinity();
  };

  /// The nearest point to `query` no further than `maxRadius`, or found = false.
  Hit nearest(const Vec3f& query, float maxRadius = std::numeric_limits<float>::infinity()) const;

  /// The nearest point to `query` among the points p with |p - centre|^2 <= ballRadius^2 (computed in
  /// float, as written), no further than `maxRadius` from `query`, or found = false. Prediction's test
  /// vectors: the search region is a ball around the test point.
  Hit nearestInBall(const Vec3f& query, const Vec3f& centre, float ballRadius,
                    float maxRadius = std::numeric_limits<float>::infinity()) const;

  std::size_t size() const { return points_.size(); }
  const Vec3f& position(std::size_t i) const { return points_[i]; }

 private:
  struct Embree;
  template <class State>
  Hit search(State state, float maxRadius) const;
  std::vector<Vec3f> points_;
  std::unique_ptr<Embree> embree_;
};

}  // namespace aff
