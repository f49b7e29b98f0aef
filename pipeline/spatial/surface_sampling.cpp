#include "pipeline/spatial/surface_sampling.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <random>

#include "pipeline/core/error.h"

namespace aff {
namespace {
// A double in [0, 1) from the top 53 bits: the same on every standard library.
double unit(std::mt19937_64& rng) { return double(rng() >> 11) * (1.0 / 9007199254740992.0); }
}  // namespace

SurfaceSamples sampleSurface(const Mesh& mesh, std::size_t count, std::uint64_t seed) {
  std::vector<double> cumulative(mesh.faces.size());
  double total = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    const Vec3d a = mesh.positions[t[0]].cast<double>(), b = mesh.positions[t[1]].cast<double>(),
                c = mesh.positions[t[2]].cast<double>();
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative[f] = total;
  }
  if (!(total > 0)) throw Error("cannot sample a mesh without area (" + std::to_string(mesh.faces.size()) + " faces)");
  std::mt19937_64 rng(seed);
  SurfaceSamples out;
  out.positions.reserve(count);
  out.faces.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double pick = unit(rng) * total;
    const auto f = std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
    const std::size_t face = std::min(f, cumulative.size() - 1);
    // Uniform in the triangle: fold the unit square onto it.
    double u = unit(rng), v = unit(rng);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const auto& t = mesh.faces[face];
    const Vec3d a = mesh.positions[t[0]].cast<double>(), b = mesh.positions[t[1]].cast<double>(),
                c = mesh.positions[t[2]].cast<double>();
    out.positions.push_back((a + u * (b - a) + v * (c - a)).cast<float>());
    out.faces.push_back(std::uint32_t(face));
  }
  return out;
}

}  // namespace aff
