#include "pipeline/spatial/renderer.h"
#include "pipeline/core/parallel.h"

#include <tbb/blocked_range.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "pipeline/core/error.h"
#include "pipeline/spatial/ray_caster.h"

namespace aff {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Basis {
  Vec3d forward, right, up;
  double tanHalf, aspect;
};

Basis basisOf(const Camera& c) {
  Basis b;
  b.forward = (c.target - c.eye).normalized();
  b.right = b.forward.cross(c.up).normalized();
  b.up = b.right.cross(b.forward);
  b.tanHalf = std::tan(c.fovDegrees * kPi / 360.0);
  b.aspect = double(c.width) / double(c.height);
  return b;
}

// A fixed random stream per (pixel, sample): the image never depends on which thread drew what.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
double uniform(std::uint64_t& state) {
  state = mix(state);
  return double(state >> 11) * (1.0 / 9007199254740992.0);
}

// A cosine-weighted direction about the unit normal n.
Vec3d cosineDirection(const Vec3d& n, double u1, double u2) {
  const Vec3d a = std::abs(n.x()) < 0.9 ? Vec3d::UnitX() : Vec3d::UnitY();
  const Vec3d t = n.cross(a).normalized(), s = n.cross(t);
  const double r = std::sqrt(u1), phi = 2 * kPi * u2;
  return (r * std::cos(phi) * t + r * std::sin(phi) * s + std::sqrt(std::max(0.0, 1 - u1)) * n).normalized();
}

// Every mesh's kept faces in one mesh (what Embree sees), with each face's colour source.
struct Combined {
  Mesh mesh;
  std::vector<std::uint32_t> faceMesh;  // which RenderMesh a face came from
};

// The key of the cell of `p`.
std::uint64_t cellKey(const Vec3d& p, double cell) {
  const auto q = [&](double v) { return std::uint64_t(std::int64_t(std::floor(v / cell)) & 0x1FFFFF); };
  return q(p.x()) | (q(p.y()) << 21) | (q(p.z()) << 42);
}

Combined combine(const std::vector<RenderMesh>& meshes, const Vec3d& eye, double cutCell) {
  Combined out;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const Mesh& mesh = meshes[m].mesh;
    const auto base = std::uint32_t(out.mesh.positions.size());
    out.mesh.positions.insert(out.mesh.positions.end(), mesh.positions.begin(), mesh.positions.end());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
      out.mesh.colors.push_back(mesh.hasColors() ? mesh.colors[i] : Rgba8{170, 170, 170, 255});
    for (const auto& f : mesh.faces)
      if (f[0] >= mesh.positions.size() || f[1] >= mesh.positions.size() || f[2] >= mesh.positions.size())
        throw Error("render: mesh " + std::to_string(m) + " has a face with a vertex index out of range");
    // Per face: its area-weighted normal and centroid; per cell, the normals' sum.
    std::vector<Vec3d> normal, centre;
    std::unordered_map<std::uint64_t, Vec3d> cellNormal;
    if (meshes[m].cutAway) {
      for (const auto& f : mesh.faces) {
        const Vec3d a = mesh.positions[f[0]].cast<double>(), b = mesh.positions[f[1]].cast<double>(),
                    c = mesh.positions[f[2]].cast<double>();
        normal.push_back((b - a).cross(c - a));
        centre.push_back((a + b + c) / 3);
        if (cutCell > 0) {
          auto [it, fresh] = cellNormal.try_emplace(cellKey(centre.back(), cutCell), Vec3d::Zero());
          it->second += normal.back();
        }
      }
    }
    for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
      const auto& f = mesh.faces[i];
      if (meshes[m].cutAway) {
        const Vec3d n = cutCell > 0 ? cellNormal.at(cellKey(centre[i], cutCell)) : normal[i];
        if (n.dot(centre[i] - eye) >= 0) continue;  // turned away (or edge-on)
      }
      out.mesh.faces.push_back({base + f[0], base + f[1], base + f[2]});
      out.faceMesh.push_back(std::uint32_t(m));
    }
  }
  return out;
}

void blend(float* px, const Rgb& c) {
  for (int k = 0; k < 3; ++k) px[k] = c[std::size_t(k)];
}

}  // namespace

Vec3d Camera::rayDirection(double px, double py) const {
  const Basis b = basisOf(*this);
  const double x = (2 * px / width - 1) * b.tanHalf * b.aspect, y = (1 - 2 * py / height) * b.tanHalf;
  return (b.forward + x * b.right + y * b.up).normalized();
}

std::optional<Vec3d> Camera::project(const Vec3d& p) const {
  const Basis b = basisOf(*this);
  const Vec3d v = p - eye;
  const double z = v.dot(b.forward);
  if (z <= 1e-9) return std::nullopt;
  const double x = v.dot(b.right) / (z * b.tanHalf * b.aspect), y = v.dot(b.up) / (z * b.tanHalf);
  return Vec3d((x + 1) / 2 * width, (1 - y) / 2 * height, v.norm());
}

void Camera::check() const {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw Error("camera: width and height must be 1 to 16384 pixels (got " + std::to_string(width) + " x " +
                std::to_string(height) + ")");
  if (!(fovDegrees > 0.1 && fovDegrees < 170))
    throw Error("camera: fov must be in (0.1, 170) degrees (got " + std::to_string(fovDegrees) + ")");
  if (!eye.allFinite() || !target.allFinite() || !up.allFinite() || (target - eye).norm() < 1e-9)
    throw Error("camera: the eye and the target must be finite and apart");
  if ((target - eye).normalized().cross(up.normalized()).norm() < 1e-6)
    throw Error("camera: up is parallel to the viewing direction");
}

Camera framingCamera(const Aabb& box, double azimuthDegrees, double elevationDegrees, double fovDegrees, int width,
                     int height) {
  Camera c;
  c.fovDegrees = fovDegrees;
  c.width = width;
  c.height = height;
  const double az = azimuthDegrees * kPi / 180, el = std::clamp(elevationDegrees, -90.0, 90.0) * kPi / 180;
  const Vec3d dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  c.up = std::abs(elevationDegrees) > 89.9 ? Vec3d::UnitY() : Vec3d::UnitZ();
  const Vec3d centre = box.empty() ? Vec3d::Zero() : Vec3d((box.min + box.max) / 2);
  const double radius = std::max(1e-3, box.size().norm() / 2);
  const double tanHalf = std::tan(fovDegrees * kPi / 360) * std::min(1.0, double(width) / height);
  double distance = radius / std::sin(std::atan(tanHalf)) * 1.02;
  c.target = centre;
  c.eye = centre + dir * distance;
  if (box.empty()) return c;
  // Tighten: the bounding sphere leaves a margin; move in until the box's corners fill ~92 % of the
  // frame, re-centring on them.
  for (int iteration = 0; iteration < 6; ++iteration) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    bool behind = false;
    for (int k = 0; k < 8; ++k) {
      const Vec3d corner((k & 1) ? box.max.x() : box.min.x(), (k & 2) ? box.max.y() : box.min.y(),
                         (k & 4) ? box.max.z() : box.min.z());
      const auto p = c.project(corner);
      if (!p) {
        behind = true;
        break;
      }
      x0 = std::min(x0, p->x());
      x1 = std::max(x1, p->x());
      y0 = std::min(y0, p->y());
      y1 = std::max(y1, p->y());
    }
    if (behind) break;
    const Basis b = basisOf(c);
    const double d = (c.target - c.eye).norm();
    const double shiftX = ((x0 + x1) / 2 / width - 0.5) * 2 * b.tanHalf * b.aspect * d;
    const double shiftY = -((y0 + y1) / 2 / height - 0.5) * 2 * b.tanHalf * d;
    const double fill = std::max((x1 - x0) / width, (y1 - y0) / height) / 0.92;
    c.target += shiftX * b.right + shiftY * b.up;
    c.eye = c.target + dir * d * std::clamp(fill, 0.5, 2.0);
  }
  return c;
}

void RenderOptions::check() const {
  if (supersampling < 1 || supersampling > 8)
    throw Error("render: supersampling must be 1 to 8 (got " + std::to_string(supersampling) + ")");
  if (aoSamples < 0 || aoSamples > 256)
    throw Error("render: ao_samples must be 0 to 256 (got " + std::to_string(aoSamples) + ")");
  if (!(rayOffset >= 0 && rayOffset < 1))
    throw Error("render: ray_offset must be in [0, 1) metres (got " + std::to_string(rayOffset) + ")");
  if (!(shadowReach > 0))
    throw Error("render: shadow_reach must be > 0 metres (got " + std::to_string(shadowReach) + ")");
  if (!(cutCell >= 0)) throw Error("render: cut_cell must be >= 0 metres (got " + std::to_string(cutCell) + ")");
  if (!(aoRadius > 0)) throw Error("render: ao_radius must be > 0 (got " + std::to_string(aoRadius) + ")");
  if (!lightDirection.allFinite() || lightDirection.norm() < 1e-9)
    throw Error("render: the light direction must be finite and non-zero");
}

Image render(const std::vector<RenderMesh>& meshes, const Camera& camera, const RenderOptions& options,
             const std::vector<PointMarks>& points, const std::vector<LineMarks>& lines) {
  camera.check();
  options.check();
  const Combined all = combine(meshes, camera.eye, options.cutCell);
  Image image(camera.width, camera.height, options.background);
  std::vector<float> depth(std::size_t(camera.width) * camera.height, std::numeric_limits<float>::infinity());
  if (!all.mesh.faces.empty()) {
    const RayCaster caster(all.mesh);
    const Vec3d light = options.lightDirection.normalized();
    const int ss = options.supersampling;
    // Grain 2 rows: a row costs ~width * ss^2 * (2 + aoSamples) rays.
    parallelFor(tbb::blocked_range<int>(0, camera.height, 2), [&](const tbb::blocked_range<int>& rows) {
      for (int y = rows.begin(); y != rows.end(); ++y)
        for (int x = 0; x < camera.width; ++x) {
          const std::size_t pixel = std::size_t(y) * camera.width + std::size_t(x);
          std::uint64_t state = mix(pixel);
          double sum[3] = {0, 0, 0};
          float nearest = std::numeric_limits<float>::infinity();
          for (int sy = 0; sy < ss; ++sy)
            for (int sx = 0; sx < ss; ++sx) {
              const Vec3d dir = camera.rayDirection(x + (sx + 0.5) / ss, y + (sy + 0.5) / ss);
              const RayCaster::Hit hit = caster.cast(camera.eye.cast<float>(), dir.cast<float>());
              if (!hit.found) {
                for (int k = 0; k < 3; ++k) sum[k] += options.background[std::size_t(k)];
                continue;
              }
              nearest = std::min(nearest, hit.distance);
              const auto& f = all.mesh.faces[hit.face];
              const RenderMesh& source = meshes[all.faceMesh[hit.face]];
              double albedo[3];
              if (source.color) {
                for (int k = 0; k < 3; ++k) albedo[k] = (*source.color)[std::size_t(k)];
              } else {
                const Rgba8 &a = all.mesh.colors[f[0]], &b = all.mesh.colors[f[1]], &c = all.mesh.colors[f[2]];
                const double w0 = 1 - hit.u - hit.v;
                albedo[0] = (w0 * a.r + hit.u * b.r + hit.v * c.r) / 255.0;
                albedo[1] = (w0 * a.g + hit.u * b.g + hit.v * c.g) / 255.0;
                albedo[2] = (w0 * a.b + hit.u * b.b + hit.v * c.b) / 255.0;
              }
              const Vec3d n = hit.normal.cast<double>();
              const Vec3d p = camera.eye + dir * double(hit.distance);
              const Vec3d origin = p + n * (options.rayOffset + 1e-4 * double(hit.distance));
              double key = std::max(0.0, n.dot(light));
              if (key > 0 && options.shadows &&
                  caster.occluded(origin.cast<float>(), light.cast<float>(), 0.f, float(options.shadowReach)))
                key = 0;
              double open = 1;
              if (options.aoSamples > 0) {
                int blocked = 0;
                for (int s = 0; s < options.aoSamples; ++s) {
                  const double u1 = uniform(state), u2 = uniform(state);
                  blocked += caster.occluded(origin.cast<float>(), cosineDirection(n, u1, u2).cast<float>(), 0.f,
                                             float(options.aoRadius));
                }
                open = 1 - double(blocked) / options.aoSamples;
              }
              const double light = options.ambient * open + options.diffuse * key;
              for (int k = 0; k < 3; ++k) sum[k] += albedo[k] * light;
            }
          float* px = image.at(x, y);
          for (int k = 0; k < 3; ++k) px[k] = float(std::min(1.0, sum[k] / (ss * ss)));
          depth[pixel] = nearest;
        }
    });
  }
  // Marks, farthest first, so nearer ones cover them; one thread: the order is fixed.
  struct Disc {
    double x, y, distance, radius;
    Rgb color;
  };
  std::vector<Disc> discs;
  // Marks outside the image (or projected absurdly far, just in front of the eye) are dropped before
  // any pixel arithmetic.
  const double w = camera.width, h = camera.height, far = 4 * (w + h);
  auto onImage = [&](const Vec3d& p, double r) {
    return p.x() >= -r && p.y() >= -r && p.x() <= w + r && p.y() <= h + r;
  };
  auto sane = [&](const Vec3d& p) { return std::abs(p.x()) < far && std::abs(p.y()) < far; };
  for (const auto& set : points)
    for (std::size_t i = 0; i < set.positions.size(); ++i)
      if (const auto p = camera.project(set.positions[i].cast<double>()); p && onImage(*p, set.radiusPixels + 1))
        discs.push_back({p->x(), p->y(), p->z(), set.radiusPixels, i < set.colors.size() ? set.colors[i] : Rgb{}});
  for (const auto& set : lines)
    for (std::size_t i = 0; i < set.segments.size(); ++i) {
      const auto a = camera.project(set.segments[i][0].cast<double>()),
                 b = camera.project(set.segments[i][1].cast<double>());
      if (!a || !b || !sane(*a) || !sane(*b)) continue;
      const int steps = std::max(1, int(std::ceil((*b - *a).head<2>().norm() * 2)));
      for (int s = 0; s <= steps; ++s) {
        const Vec3d q = *a + (*b - *a) * (double(s) / steps);
        if (!onImage(q, set.widthPixels + 1)) continue;
        discs.push_back({q.x(), q.y(), q.z(), set.widthPixels / 2, i < set.colors.size() ? set.colors[i] : Rgb{}});
      }
    }
  std::vector<std::size_t> order(discs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return discs[a].distance > discs[b].distance; });
  for (std::size_t i : order) {
    const Disc& d = discs[i];
    const double r = std::max(0.5, d.radius);
    for (int y = int(std::floor(d.y - r)); y <= int(std::ceil(d.y + r)); ++y)
      for (int x = int(std::floor(d.x - r)); x <= int(std::ceil(d.x + r)); ++x) {
        if (x < 0 || y < 0 || x >= camera.width || y >= camera.height) continue;
        const double dx = x + 0.5 - d.x, dy = y + 0.5 - d.y;
        if (dx * dx + dy * dy > r * r) continue;
        const float surface = depth[std::size_t(y) * camera.width + std::size_t(x)];
        if (d.distance > double(surface) * (1 + options.markTolerance)) continue;
        blend(image.at(x, y), d.color);
      }
  }
  return image;
}

Rgb viridisLike(double t) {
  // A few stops of a perceptually ordered map (dark blue, teal, green, yellow), linearly between.
  static const std::array<Rgb, 5> stops = {{{0.27f, 0.00f, 0.33f},
                                            {0.23f, 0.32f, 0.55f},
                                            {0.13f, 0.57f, 0.55f},
                                            {0.37f, 0.79f, 0.38f},
                                            {0.99f, 0.91f, 0.14f}}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (stops.size() - 1);
  const std::size_t i = std::min(std::size_t(t), stops.size() - 2);
  const float f = float(t - double(i));
  Rgb out;
  for (std::size_t k = 0; k < 3; ++k) out[k] = stops[i][k] * (1 - f) + stops[i + 1][k] * f;
  return out;
}

}  // namespace aff
