// Ray casting against a triangle mesh with Embree: the first hit of each ray, with the triangle,
// its barycentric coordinates and the geometric normal. Used to scan synthetic scenes like an RGB-D
// camera and to render results. RAII over the Embree device and scene; errors reported by
// Embree's error callback become aff::Error.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

class RayCaster {
 public:
  /// Builds the BVH over `mesh`'s triangles (positions and faces are copied). Throws aff::Error if the
  /// mesh has no faces, a face index is out of range, or Embree fails.
  explicit RayCaster(const Mesh& mesh);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  struct Hit {
    bool found = false;
    float distance = std::numeric_limits<float>::infinity();  // along the ray, in units of |direction|
    std::uint32_t face = 0;
    float u = 0, v = 0;            // barycentric: point = (1-u-v) a + u b + v c
    Vec3f normal = Vec3f::Zero();  // unit geometric normal, facing against the ray
  };

  /// The first hit along origin + s * direction for s in [near, far]. Thread-safe.
  Hit cast(const Vec3f& origin, const Vec3f& direction, float near = 0.f,
           float far = std::numeric_limits<float>::infinity()) const;
  /// Whether anything lies along origin + s * direction for s in [near, far] (cheaper than cast()).
  /// Thread-safe.
  bool occluded(const Vec3f& origin, const Vec3f& direction, float near = 0.f,
                float far = std::numeric_limits<float>::infinity()) const;

 private:
  struct Embree;
  std::unique_ptr<Embree> embree_;
};

}  // namespace aff
