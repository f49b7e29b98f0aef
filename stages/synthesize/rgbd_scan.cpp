#include "stages/synthesize/rgbd_scan.h"

#include <tbb/blocked_range.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "pipeline/core/error.h"
#include "pipeline/core/hash.h"
#include "pipeline/core/parallel.h"
#include "pipeline/spatial/ray_caster.h"
#include "pipeline/spatial/tsdf_fusion.h"

namespace aff {
namespace {

// What a ray returned, before noise and dropout (filled in parallel, used in order).
struct Return {
  bool hit = false;
  float distance = 0;  // along the unit ray
  float depth = 0;     // along the optical axis
  float cosine = 0;    // between the ray and the surface normal
  Rgba8 colour;
};

Rgba8 colourAt(const Mesh& mesh, const RayCaster::Hit& h) {
  if (mesh.colors.empty()) return {200, 200, 200, 255};
  const auto& f = mesh.faces[h.face];
  const float w0 = 1.f - h.u - h.v;
  auto mix = [&](auto channel) {
    return std::uint8_t(
        std::clamp(int(std::lround(w0 * float(channel(mesh.colors[f[0]])) + h.u * float(channel(mesh.colors[f[1]])) +
                                   h.v * float(channel(mesh.colors[f[2]])))),
                   0, 255));
  };
  return {mix([](const Rgba8& c) { return c.r; }), mix([](const Rgba8& c) { return c.g; }),
          mix([](const Rgba8& c) { return c.b; }), 255};
}

}  // namespace

Mesh scanRoom(const Mesh& cad, const Vec3d& extent, const ScanOptions& o, std::uint64_t seed, ScanStats* stats) {
  const RayCaster caster(cad);
  TsdfOptions tsdf;
  tsdf.voxelSize = o.voxel;
  tsdf.truncation = o.truncation;
  TsdfVolume volume(tsdf);
  ScanStats local;
  const double focal = 0.5 * o.width / std::tan(0.5 * o.fovX * M_PI / 180.0);
  const Vec3d centre(0.5 * extent.x(), 0.5 * extent.y(), 0);
  const double cosGrazing = std::cos(o.grazingLimit * M_PI / 180.0);
  std::vector<Return> returns(std::size_t(o.width) * std::size_t(o.height));
  for (int k = 0; k < o.frames; ++k) {
    // The operator walks around the room twice: along the walls looking in across the room (the
    // furniture, the floor and the far walls), then around the middle looking out at the near
    // walls, cycling through a level, a moderate and a steep downward tilt, with some hand jitter.
    std::mt19937_64 rng(deriveSeed(seed, "frame" + std::to_string(k)));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const bool inwards = k < (o.frames + 1) / 2;
    const int n = inwards ? (o.frames + 1) / 2 : std::max(1, o.frames / 2);
    const double phase = 2 * M_PI * (inwards ? k : k - (o.frames + 1) / 2) / n;
    const double loop = inwards ? 0.4 : 0.2;
    const Vec3d eye =
        centre + Vec3d(loop * extent.x() * std::cos(phase), loop * extent.y() * std::sin(phase), 1.3 + 0.3 * unit(rng));
    const double yaw = phase + (inwards ? M_PI : 0.0) + (unit(rng) - 0.5) * 0.6;
    const double pitch = -(k % 3 == 0 ? 5.0 : k % 3 == 1 ? 25.0 : 45.0) * M_PI / 180.0 + (unit(rng) - 0.5) * 0.1;
    // Camera axes: z forward, x right, y down (the usual optical frame).
    const Vec3d forward(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
    const Vec3d right = forward.cross(Vec3d::UnitZ()).normalized();
    const Vec3d down = forward.cross(right);
    const Vec3f origin = eye.cast<float>();
    parallelFor(tbb::blocked_range<int>(0, o.height, 8), [&](const tbb::blocked_range<int>& rows) {
      for (int j = rows.begin(); j != rows.end(); ++j)
        for (int i = 0; i < o.width; ++i) {
          const double x = (i + 0.5 - 0.5 * o.width) / focal, y = (j + 0.5 - 0.5 * o.height) / focal;
          const Vec3d ray = forward + x * right + y * down;
          const double length = ray.norm();
          const Vec3f dir = (ray / length).cast<float>();
          const auto h = caster.cast(origin, dir, 0.f, float(o.maxRange * length * 1.5));
          Return& r = returns[std::size_t(j) * std::size_t(o.width) + std::size_t(i)];
          r.hit = h.found;
          if (!h.found) continue;
          r.distance = h.distance;
          r.depth = float(h.distance / length);
          r.cosine = -h.normal.dot(dir);
          r.colour = colourAt(cad, h);
        }
    });
    // Noise and dropout in pixel order from the frame's own generator, then fusion in that order.
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (int j = 0; j < o.height; ++j)
      for (int i = 0; i < o.width; ++i) {
        const Return& r = returns[std::size_t(j) * std::size_t(o.width) + std::size_t(i)];
        ++local.rays;
        const double noise = gauss(rng), dropout = unit(rng);
        if (!r.hit || r.depth < o.minRange || r.depth > o.maxRange) {
          ++local.outOfRange;
          continue;
        }
        if (r.cosine < cosGrazing) {
          ++local.grazing;
          continue;
        }
        // Returns thin out towards the grazing limit: none lost head-on, most lost near the limit.
        const double oblique = std::acos(std::clamp(double(r.cosine), 0.0, 1.0)) * 180.0 / M_PI;
        if (oblique > 60.0 && dropout < (oblique - 60.0) / (o.grazingLimit - 60.0) * 0.8) {
          ++local.dropped;
          continue;
        }
        double depth = r.depth;
        if (o.noise) depth += (0.0012 + 0.0019 * (depth - 0.4) * (depth - 0.4)) * noise;
        const double x = (i + 0.5 - 0.5 * o.width) / focal, y = (j + 0.5 - 0.5 * o.height) / focal;
        const Vec3d point = eye + depth * (forward + x * right + y * down);
        volume.integrate(origin, point.cast<float>(), r.colour);
        ++local.returns;
      }
  }
  if (local.returns == 0) throw Error("the scan returned no depth at all (is the camera inside the room?)");
  if (stats) *stats = local;
  return volume.extractMesh();
}

void addSurfaceNoise(Mesh& mesh, double sigma, std::uint64_t seed) {
  std::vector<Vec3d> normals(mesh.positions.size(), Vec3d::Zero());
  for (const auto& f : mesh.faces) {
    const Vec3d a = mesh.positions[f[0]].cast<double>(), b = mesh.positions[f[1]].cast<double>(),
                c = mesh.positions[f[2]].cast<double>();
    const Vec3d n = (b - a).cross(c - a);  // its length is twice the face's area: the weight
    for (const auto v : f) normals[v] += n;
  }
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, sigma);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const double length = normals[i].norm();
    const double d = gauss(rng);  // drawn for every vertex, so the stream does not depend on the normals
    if (length > 0) mesh.positions[i] += (normals[i] * (d / length)).cast<float>();
  }
}

}  // namespace aff
