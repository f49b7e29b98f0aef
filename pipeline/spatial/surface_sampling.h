// Uniform sampling of a mesh surface by area: the first step of training (the authors sample 100k
// points on the query object and 300k on the scene object). Deterministic for a seed on every
// platform: the random numbers come from std::mt19937_64 bits, not from library distributions.
#pragma once

#include <cstdint>
#include <vector>

#include "pipeline/core/types.h"

namespace aff {

struct SurfaceSamples {
  std::vector<Vec3f> positions;
  std::vector<std::uint32_t> faces;  // the face each sample lies on
};

/// `count` points spread uniformly over the area of `mesh` (degenerate faces get none). Throws
/// aff::Error when the mesh has no area.
SurfaceSamples sampleSurface(const Mesh& mesh, std::size_t count, std::uint64_t seed);

}  // namespace aff
