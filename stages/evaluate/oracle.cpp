#include "stages/evaluate/oracle.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "pipeline/core/error.h"
#include "pipeline/spatial/collision.h"
#include "pipeline/spatial/surface_sampling.h"

namespace aff {

OracleObject::OracleObject(Mesh mesh, const OracleOptions& options) : mesh_(std::move(mesh)) {
  if (mesh_.faces.empty()) throw Error("the query object's mesh has no faces");
  // The field must see the penetration depth and the seat gap without saturating.
  const double reach = std::max(options.penetrationDepth, options.seatGap) + 2 * options.sdfVoxel;
  object_ = std::make_unique<CollisionObject>(mesh_, options.sdfVoxel, reach);
  const Aabb& b = object_->box();
  const double band = std::max(0.005, 0.02 * (b.max.z() - b.min.z()));
  std::vector<Vec3d> under;
  for (const auto& p : sampleSurface(mesh_, 4000, 1).positions)
    if (p.z() <= b.min.z() + band) under.push_back(p.cast<double>());
  // A pointed or knife-thin underside may catch no sample: its lowest vertices stand in.
  if (under.empty())
    for (const auto& p : mesh_.positions)
      if (p.z() <= b.min.z() + band) under.push_back(p.cast<double>());
  const std::size_t step = std::max<std::size_t>(1, (under.size() + 47) / 48);
  for (std::size_t i = 0; i < under.size(); i += step) base_.push_back(under[i]);
  if (base_.empty()) throw Error("the query object's mesh has no vertex at its lowest height");
  for (const auto& p : sampleSurface(mesh_, std::max<std::size_t>(1, options.freeSpacePoints), 0x66726565ull).positions)
    samples_.push_back(p.cast<double>());
  const std::size_t stride = std::max<std::size_t>(1, (mesh_.positions.size() + 1023) / 1024);
  std::size_t lowest = 0;
  for (std::size_t i = 0; i < mesh_.positions.size(); ++i) {
    if (mesh_.positions[i].z() < mesh_.positions[lowest].z()) lowest = i;
    if (i % stride == 0) hull_.push_back(mesh_.positions[i].cast<double>());
  }
  hull_.push_back(mesh_.positions[lowest].cast<double>());
}

OrientedSurface orientedSurfaceOf(const Mesh& mesh, double flatness) {
  const std::size_t n = mesh.positions.size();
  std::vector<Vec3d> sum(n, Vec3d::Zero());
  std::vector<bool> used(n, false);
  for (const auto& f : mesh.faces) {
    const Vec3d a = mesh.positions[f[0]].cast<double>(), b = mesh.positions[f[1]].cast<double>(),
                c = mesh.positions[f[2]].cast<double>();
    const Vec3d normal = (b - a).cross(c - a);  // twice the face's area long: the weight
    for (const auto v : f) sum[v] += normal, used[v] = true;
  }
  std::vector<Vec3d> unit(n, Vec3d::Zero());
  for (std::size_t i = 0; i < n; ++i)
    if (sum[i].norm() > 0) unit[i] = sum[i].normalized();
  // Two rings: the unit normals averaged over each vertex's faces' vertices, twice.
  std::vector<Vec3d> spread = unit;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Vec3d> next(n, Vec3d::Zero());
    std::vector<int> count(n, 0);
    for (const auto& f : mesh.faces)
      for (const auto v : f)
        for (const auto w : f) next[v] += spread[w], ++count[v];
    for (std::size_t i = 0; i < n; ++i)
      if (count[i]) spread[i] = next[i] / double(count[i]);
  }
  OrientedSurface out;
  for (std::size_t i = 0; i < n; ++i) {
    if (!used[i] || unit[i].isZero()) continue;
    out.points.push_back(mesh.positions[i]);
    out.normals.push_back(unit[i].cast<float>());
    out.flat.push_back(spread[i].norm() >= flatness);
  }
  out.mesh.positions = mesh.positions;
  out.mesh.faces = mesh.faces;
  return out;
}

std::unique_ptr<SignedDistanceField> contactField(const Mesh& scene, const OracleOptions& options) {
  return std::make_unique<SignedDistanceField>(scene, options.sdfVoxel, options.contactDistance + 2 * options.sdfVoxel);
}

NearField nearFieldOf(const Mesh& query, const Mat4d& pose, const SignedDistanceField& field,
                      const OracleOptions& options, std::size_t samples) {
  const Eigen::Affine3d toScene(pose);
  NearField out;
  for (const Vec3f& p : sampleSurface(query, samples, 0x6e656172ull).positions) {
    const double d = std::abs(field.distance(toScene * p.cast<double>()));
    if (d > options.contactDistance) continue;
    out.points.push_back(p);
    out.distances.push_back(float(d));
  }
  // Every prediction tests each of these with a nearest-neighbour query, the oracle's main cost: an
  // even subset of nearFieldPoints estimates the matched share well enough.
  if (out.points.size() > options.nearFieldPoints) {
    NearField even;
    const double stride = double(out.points.size()) / double(options.nearFieldPoints);
    for (std::size_t i = 0; i < options.nearFieldPoints; ++i) {
      const auto k = std::size_t(double(i) * stride);
      even.points.push_back(out.points[k]);
      even.distances.push_back(out.distances[k]);
    }
    return even;
  }
  return out;
}

SceneOracle::SceneOracle(const std::vector<Vec3f>& points, const OracleOptions& options, std::optional<double> floor,
                         const OrientedSurface* surface)
    : points_(points), options_(options), index_(points, 0.05), nearest_(points), floor_(floor) {
  options_.check();
  for (const auto& q : points) extent_.extend(q.cast<double>());
  if (surface && !surface->points.empty()) {
    surface_ = std::make_unique<NearestNeighbourIndex>(surface->points);
    normals_ = surface->normals;
    flat_ = surface->flat;
    if (!surface->mesh.faces.empty()) {
      rays_ = std::make_unique<RayCaster>(surface->mesh);
      for (const auto& f : surface->mesh.faces) {
        const Vec3f a = surface->mesh.positions[f[0]], b = surface->mesh.positions[f[1]],
                    c = surface->mesh.positions[f[2]];
        faceNormals_.push_back((b - a).cross(c - a));
      }
    }
    for (std::size_t i = 0; i < surface->points.size(); ++i)
      if (surface->normals[i].z() >= 0.5f) upward_.push_back(surface->points[i]);
    upwardIndex_ = std::make_unique<PointBoxIndex>(upward_, 0.05);
  }
}

bool SceneOracle::onKnownTop(const Vec3f& p) const {
  const double m = options_.boardMargin;
  return std::any_of(tops_.begin(), tops_.end(), [&](const KnownTop& t) {
    return p.z() >= t.height - 0.05 && p.z() <= t.height + m && p.x() >= t.min.x() - m && p.x() <= t.max.x() + m &&
           p.y() >= t.min.y() - m && p.y() <= t.max.y() + m;
  });
}

bool SceneOracle::onBar(const Vec3f& p) const {
  if (onKnownTop(p)) return false;
  if (!upwardIndex_) return true;
  const double reach = 2 * options_.barWidth;
  Aabb around;
  // From under the point to 10 cm over it: the top of what it lies on (the point may be on a
  // table's rounded front edge, or its apron, the top some centimetres higher).
  around.extend(Vec3d(p.x() - reach, p.y() - reach, p.z() - 0.02));
  around.extend(Vec3d(p.x() + reach, p.y() + reach, p.z() + 0.1));
  // The strip's width from the spread across it: a uniform strip w wide has variance w^2 / 12.
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Matrix2d outer = Eigen::Matrix2d::Zero();
  std::size_t n = 0, near = 0;
  const double nearSquared = 0.25 * options_.barWidth * options_.barWidth;  // within half barWidth
  upwardIndex_->forEachInBox(around, [&](std::uint32_t i) {
    const Eigen::Vector2d d((upward_[i] - p).head<2>().cast<double>());
    if (d.squaredNorm() > reach * reach) return;
    sum += d;
    outer += d * d.transpose();
    ++n;
    near += d.squaredNorm() <= nearSquared;
  });
  // Nothing it rests on faces up there, or not where the point is: a bar's top is under the hook,
  // and a few stray upward faces 16 cm away (a board's underside scanned at a slant) are a "strip"
  // of no width.
  if (n < 3 || near < 3) return false;
  const Eigen::Vector2d mean = sum / double(n);
  const Eigen::Matrix2d covariance = outer / double(n) - mean * mean.transpose();
  const double across = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(covariance).eigenvalues()[0];
  return std::sqrt(12 * std::max(across, 0.0)) <= options_.barWidth;
}

namespace {

// The box's footprint grown (or shrunk, for a negative margin) by `margin` on every side, between
// heights z0 and z1; a shrunk side keeps at least `minimum` of its width.
Aabb slab(const Aabb& box, double margin, double z0, double z1, double minimum = 0.01) {
  Aabb out;
  for (int a = 0; a < 2; ++a) {
    const double centre = 0.5 * (box.min[a] + box.max[a]);
    const double half = std::max(0.5 * (box.max[a] - box.min[a]) + margin, 0.5 * minimum);
    out.min[a] = centre - half;
    out.max[a] = centre + half;
  }
  out.min.z() = z0;
  out.max.z() = z1;
  return out;
}

// True if the object's material lies straight above `q` (object frame, outside it at distance `d`):
// the scene point holds it from above, as a bar through a hook or under a cap's crown does. Sphere
// tracing up the field, whose values never exceed the true distance.
bool heldFromAbove(const OracleObject& object, Vec3d q, double d, const Vec3d& up) {
  const Aabb& box = object.box();
  for (int step = 0; step < 256; ++step) {
    q += std::max(d, 0.001) * up;
    // It may start under the box (a rail under a cap's rim) but not leave it sideways or above.
    if (q.x() < box.min.x() || q.y() < box.min.y() || (q.array() > box.max.array()).any()) return false;
    d = object.sdf().distance(q);
    if (d <= 0) return true;
  }
  return false;
}

// True if the object's material lies within `reach` of `q` (object frame, outside it) along `dir`.
bool materialWithin(const OracleObject& object, Vec3d q, const Vec3d& dir, double reach) {
  double travelled = 0;
  for (int step = 0; step < 256 && travelled <= reach; ++step) {
    const double d = object.sdf().distance(q);
    if (d <= 0) return true;
    const double advance = std::max(d, 0.001);
    q += advance * dir;
    travelled += advance;
  }
  return false;
}

bool needsSupport(const std::string& c) { return c == "Place" || c == "Sit" || c == "Fill" || c == "Ride"; }

}  // namespace

bool SceneOracle::enclosedByBacks(const Vec3f& q) const {
  if (!rays_) return true;  // no mesh to ask: the nearest vertex's side stands
  int backs = 0, fronts = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (const float sign : {-1.f, 1.f}) {
      Vec3f d = Vec3f::Zero();
      d[axis] = sign;
      const RayCaster::Hit hit = rays_->cast(q, d, 0.f, 3.f);
      if (!hit.found) continue;
      (faceNormals_[hit.face].dot(d) > 0 ? backs : fronts) += 1;
    }
  return backs > fronts;
}

Verdict SceneOracle::judge(const OracleObject& object, const Mat4d& pose, const std::string& category,
                           const NearField* nearField) const {
  const Eigen::Affine3d toScene(pose);
  const Eigen::Affine3d toObject = toScene.inverse();
  const Aabb world = transformedBox(object.box(), toScene);
  Verdict v;
  // Penetration, and (for Hang and Ride) what passes near the object without touching it.
  const bool hang = category == "Hang";
  const Vec3d up = toObject.linear() * Vec3d::UnitZ();  // gravity's up in the object frame
  const double seatFrom = object.box().min.z() + 0.25 * (object.box().max.z() - object.box().min.z());
  index_.forEachInBox(world, [&](std::uint32_t i) {
    const Vec3d q = toObject * points_[i].cast<double>();
    const double d = object.sdf().distance(q);
    if (d < -options_.penetrationDepth) ++v.inside;
    if (d < 0) v.deepest = std::max(v.deepest, -d);
    if (hang && d > 0 && heldFromAbove(object, q, d, up) && onBar(points_[i])) ++v.bar;
    if (d >= 0 && d <= options_.seatGap && q.z() >= seatFrom) ++v.seat;
  });
  auto count = [&](const Aabb& box) {
    std::size_t n = 0;
    index_.forEachInBox(box, [&](std::uint32_t) { ++n; });
    return n;
  };
  if (v.inside > options_.penetrationPoints) return v.reason = reason::kPenetration, v;
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& p : object.hull()) lowest = std::min(lowest, (toScene * p).z());
  if (floor_) {
    v.lowest = lowest - *floor_;
    if (v.lowest < -options_.floorTolerance) return v.reason = reason::kBelowFloor, v;
  }
  if (surface_) {
    // Which side of the scan each sample is on: that of the nearest scanned vertex's face normals,
    // where the scan is flat there (a sample nearest a thin bar or an edge says nothing) and goes on
    // over the sample (its foot on that plane has a scan vertex near it): under a rail's bar, one
    // sided in a scan from above, a coat-hanger is beside it, not behind it.
    for (const auto& s : object.samples()) {
      const Vec3f q = (toScene * s).cast<float>();
      // Beyond the scan's horizontal extent is outside the room, where a wall hidden behind
      // furniture left a hole in the scan.
      if (q.x() < extent_.min.x() - options_.behindDepth || q.x() > extent_.max.x() + options_.behindDepth ||
          q.y() < extent_.min.y() - options_.behindDepth || q.y() > extent_.max.y() + options_.behindDepth) {
        ++v.behind;
        continue;
      }
      const auto hit = surface_->nearest(q);
      if (!hit.found || !flat_[hit.index]) continue;
      const float side = (q - surface_->position(hit.index)).dot(normals_[hit.index]);
      if (side >= -float(options_.behindDepth)) continue;
      const Vec3f foot = q - side * normals_[hit.index];
      if (surface_->nearest(foot, float(options_.behindFoot)).found && enclosedByBacks(q)) ++v.behind;
    }
    if (double(v.behind) >= options_.behindShare * double(object.samples().size()))
      return v.reason = reason::kBehindSurface, v;
  }
  if (nearField && !nearField->points.empty()) {
    std::size_t matched = 0;
    for (std::size_t k = 0; k < nearField->points.size(); ++k) {
      const float reach = nearField->distances[k] + float(options_.nearFieldTolerance);
      matched += nearest_.nearest((toScene * nearField->points[k].cast<double>()).cast<float>(), reach).found;
    }
    v.nearField = double(matched) / double(nearField->points.size());
    if (v.nearField < options_.minNearField) return v.reason = reason::kNoContact, v;
  }
  if (needsSupport(category) || hang) {
    // Under most of its base, not anywhere under its box: over a table's edge or a hole it falls.
    // A rider's feet are on pegs (a strip of each sole) or on the ground, one on each side.
    const double r = options_.supportRadius;
    std::array<std::size_t, 2> supported{}, total{};
    for (const auto& b : object.base()) {
      const Vec3d w = toScene * b;
      Aabb column;
      column.extend(Vec3d(w.x() - r, w.y() - r, w.z() - options_.supportGap));
      column.extend(Vec3d(w.x() + r, w.y() + r, w.z() + 0.5 * options_.supportGap));
      // What props a hung thing up faces up and is broad: a wall its back touches is not under it,
      // nor is the peg or bar it hangs from where its rim comes near it.
      std::size_t n = 0;
      if (hang && upwardIndex_)
        upwardIndex_->forEachInBox(column, [&](std::uint32_t i) { n += !onBar(upward_[i]); });
      else
        n = count(column);
      // The floor holds what stands on it also where the scan has a hole in it.
      const bool onFloor = !hang && floor_ && w.z() - *floor_ <= options_.supportGap;
      const bool held = n >= options_.supportPoints || onFloor;
      v.support += held;
      const std::size_t side = b.x() < 0 ? 0 : 1;
      ++total[side];
      supported[side] += held;
    }
    const bool ride = category == "Ride";
    const bool standing = ride ? double(supported[0]) >= options_.feetShare * double(total[0]) && total[0] > 0 &&
                                     double(supported[1]) >= options_.feetShare * double(total[1]) && total[1] > 0
                               : double(v.support) >= options_.supportShare * double(object.base().size());
    // A hung thing stands on nothing: a cap lying on a table is held from above by the table's
    // top under its crown, but its rim rests on it; a cap over a shelf board's front edge rests a
    // part of its rim on the board.
    if (hang) {
      // (Without the scan's faces a wall's points count too: then only most of the base props it.)
      const double share = upwardIndex_ ? options_.hangSupportShare : options_.supportShare;
      if (double(v.support) >= share * double(object.base().size())) return v.reason = reason::kPropped, v;
    } else if (!standing) {
      return v.reason = reason::kNoSupport, v;
    }
  }
  if (category == "Place" || category == "Sit") {
    // Only over the object itself: a ball's bounding box reaches under a chair's seat beside it.
    const Vec3d down = -up;
    const double reach = 0.01 + options_.headroom;
    const Aabb over = slab(world, -0.01, world.max.z() + 0.01, world.max.z() + reach);
    // Over a share of its top, not its edge: a stool pushed under an armchair's arm is placeable.
    constexpr double kCell = 0.02;
    const int nx = std::max(1, int(std::ceil((over.max.x() - over.min.x()) / kCell)));
    const int ny = std::max(1, int(std::ceil((over.max.y() - over.min.y()) / kCell)));
    auto cellOf = [&](double x, double y) {
      const int i = std::clamp(int((x - over.min.x()) / kCell), 0, nx - 1);
      const int j = std::clamp(int((y - over.min.y()) / kCell), 0, ny - 1);
      return std::size_t(j) * std::size_t(nx) + std::size_t(i);
    };
    // Most predictions have nothing over them: the cells are only gathered, the grid built if needed.
    std::vector<std::size_t> cells;
    index_.forEachInBox(over, [&](std::uint32_t i) {
      if (!materialWithin(object, toObject * points_[i].cast<double>(), down, reach)) return;
      ++v.above;
      cells.push_back(cellOf(points_[i].x(), points_[i].y()));
    });
    if (v.above >= options_.enclosurePoints) {
      std::vector<char> covered(std::size_t(nx) * std::size_t(ny), 0);
      for (const auto c : cells) covered[c] = 1;
      // Its top: the columns where its material lies within the headroom under its box's top.
      std::size_t top = 0, under = 0;
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const Vec3d from(over.min.x() + (i + 0.5) * kCell, over.min.y() + (j + 0.5) * kCell, over.max.z());
          if (!materialWithin(object, toObject * from, down, over.max.z() - world.max.z() + options_.headroom))
            continue;
          ++top;
          under += covered[std::size_t(j) * std::size_t(nx) + std::size_t(i)];
        }
      v.covered = top ? double(under) / double(top) : 1.0;
      if (v.covered >= options_.enclosureShare) return v.reason = reason::kEnclosed, v;
    }
  } else if (category == "Fill") {
    // The opening: the middle half of the footprint, looking up.
    const Vec3d size = world.max - world.min;
    const Aabb column =
        slab(world, -0.25 * std::min(size.x(), size.y()), world.max.z() + 0.01, world.max.z() + options_.tapReach);
    double outlet = std::numeric_limits<double>::infinity();  // where the water would come from
    index_.forEachInBox(column, [&](std::uint32_t i) {
      ++v.above;
      outlet = std::min(outlet, double(points_[i].z()));
    });
    if (v.above == 0) return v.reason = reason::kNoTap, v;
    // A tap's outlet is small, its arm runs off in one direction; a seat or a table top over the
    // opening surrounds the axis at that height.
    const Vec3d axis = 0.5 * (column.min + column.max);
    Aabb ring;
    ring.extend(Vec3d(axis.x() - options_.outletRing, axis.y() - options_.outletRing, outlet - 0.03));
    ring.extend(Vec3d(axis.x() + options_.outletRing, axis.y() + options_.outletRing, outlet + 0.03));
    std::array<int, 8> sectors{};
    index_.forEachInBox(ring, [&](std::uint32_t i) {
      const double dx = points_[i].x() - axis.x(), dy = points_[i].y() - axis.y(), r = std::hypot(dx, dy);
      if (r < 0.08 || r > options_.outletRing) return;
      ++sectors[std::size_t(std::clamp(int(std::floor((std::atan2(dy, dx) + M_PI) / (M_PI / 4))), 0, 7))];
    });
    v.outletSectors = int(std::count_if(sectors.begin(), sectors.end(), [](int n) { return n >= 2; }));
    if (v.outletSectors >= options_.outletSectors) return v.reason = reason::kNoTap, v;
  } else if (hang) {
    // What it hangs from may lie just under its lowest point too: a rail across a cap's opening.
    index_.forEachInBox(slab(world, 0, world.min.z() - options_.supportGap, world.min.z()), [&](std::uint32_t i) {
      const Vec3d q = toObject * points_[i].cast<double>();
      if (q.z() >= object.box().min.z()) return;  // seen in the box already
      const double d = object.sdf().distance(q);
      if (d > 0 && heldFromAbove(object, q, d, up) && onBar(points_[i])) ++v.bar;
    });
    // What it hangs from: scan points on a bar (a thin hook may meet one of the rail's).
    if (v.bar < options_.barPoints) return v.reason = reason::kNoBar, v;
    // Hung, not propped: a wall's top under a cap's crown holds it from above too, but the wall goes
    // on down through its opening, deeper than a bar is thick.
    v.under = count(slab(world, -0.01, world.min.z() - options_.hangClearance, world.min.z() - options_.barThickness));
    if (v.under >= options_.enclosurePoints) return v.reason = reason::kPropped, v;
    // The floor holds it too where it is nearer than the clearance (also where the scan has no
    // points there).
    if (floor_ && v.lowest < options_.hangClearance) return v.reason = reason::kPropped, v;
  } else if (category == "Ride") {
    if (v.seat < options_.supportPoints) return v.reason = reason::kNoSeat, v;
  }
  return v;
}

}  // namespace aff
