#include "stages/evaluate/oracle.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "pipeline/core/error.h"
#include "pipeline/spatial/collision.h"
#include "pipeline/spatial/surface_sampling.h"

namespace aff {

void OracleOptions::declare(OptionTable& o) {
  o.bind("penetration_depth", &penetrationDepth,
         "Depth in metres a scene point may lie inside the posed object before it counts as penetrating (scan "
         "noise).")
      .atLeast(0)
      .atMost(0.1);
  o.bind("penetration_points", &penetrationPoints, "How many scene points deeper than that are still allowed.")
      .atMost(100000);
  o.bind("support_gap", &supportGap,
         "Place, Sit, Fill, Ride: scene points up to this many metres below the object's lowest part support it.")
      .greaterThan(0)
      .atMost(0.2);
  o.bind("support_points", &supportPoints,
         "How many scene points under a point of the object's base (within support_radius, up to support_gap "
         "below) support it.")
      .atLeast(1)
      .atMost(1000);
  o.bind("support_radius", &supportRadius,
         "How far, metres, around a point of the object's base (horizontally) supporting scene points are looked "
         "for.")
      .greaterThan(0)
      .atMost(0.1);
  o.bind("support_share", &supportShare,
         "The share of the object's base points that must be supported: an object hanging over a table's edge, or "
         "standing on a rim or a scan hole, fails no_support.")
      .greaterThan(0)
      .atMost(1);
  o.bind("feet_share", &feetShare,
         "Ride: instead of support_share, the share of the base points on each side of the rider's mid-plane (x = 0 "
         "in its frame: each foot) that must be supported; a foot on a peg rests on a strip of its sole.")
      .greaterThan(0)
      .atMost(1);
  o.bind("headroom", &headroom,
         "Place, Sit: the free space needed over the object's top, metres (from 1 cm above it): a shelf board or a "
         "table's underside this near leaves no room to put it there; in the open under a table it is placeable.")
      .greaterThan(0)
      .atMost(3);
  o.bind("enclosure_points", &enclosurePoints,
         "How many scene points in that space, over the object's material, may make the object enclosed.")
      .atLeast(1)
      .atMost(1000);
  o.bind("enclosure_share", &enclosureShare,
         "... where they lie over this share of its top (2 cm columns whose material is within the headroom of its "
         "top): a board over its whole top encloses it; an armchair's arm over a stool's edge does not.")
      .greaterThan(0)
      .atMost(1);
  o.bind("tap_reach", &tapReach, "Fill: how far above the container's opening the tap may be, metres.")
      .greaterThan(0)
      .atMost(3);
  o.bind("outlet_ring", &outletRing,
         "Fill: what is above the opening is a tap only if, at the height of its lowest point (within 3 cm), the "
         "scene does not surround the opening's axis between 8 cm and this many metres from it (a stool's seat, a "
         "table top: a broad overhang).")
      .greaterThan(0.08)
      .atMost(1);
  o.bind("outlet_sectors", &outletSectors,
         "Fill: of 8 directions around the opening's axis, how many holding scene points at the outlet's height "
         "make it a broad overhang rather than a tap (whose arm takes one or two).")
      .atLeast(1)
      .atMost(8);
  o.bind("floor_tolerance", &floorTolerance,
         "How far, metres, an object may reach under the floor (its height: the lowest percent of the scene's points) "
         "before it fails below_floor (a handbag hung from a wall's foot, its body under the floor).")
      .atLeast(0)
      .atMost(0.5);
  o.bind("behind_depth", &behindDepth,
         "Free space: a sample of the object's surface this many metres behind the scanned surface (the side its "
         "oriented faces turn away from: inside a sofa's body, beyond a wall, inside a table top) is out of free "
         "space.")
      .greaterThan(0)
      .atMost(0.5);
  o.bind("behind_foot", &behindFoot,
         "Free space: a sample is behind the scanned surface only where the surface goes on over it: a scan vertex "
         "within this many metres of the sample's foot on the surface's plane (a scan's vertex spacing and a little).")
      .greaterThan(0)
      .atMost(0.5);
  o.bind("behind_share", &behindShare,
         "Free space: the share of the object's surface samples behind the scanned surface that fails it "
         "behind_surface (a seated person sinks into a cushion by less).")
      .greaterThan(0)
      .atMost(1);
  o.bind("free_space_points", &freeSpacePoints, "Free space: surface samples of the object tested per prediction.")
      .atLeast(1)
      .atMost(100000);
  o.bind("hang_clearance", &hangClearance,
         "Hang: the free space needed under the object's lowest point (its footprint, metres down) below "
         "bar_thickness: scene points there prop it up rather than let it hang (a wall's top under a cap); the floor "
         "must be this far under it too.")
      .greaterThan(0)
      .atMost(1);
  o.bind("bar_thickness", &barThickness,
         "Hang: how thick, metres, what it hangs from may be under its lowest point (a rail under a cap's rim); "
         "scene points deeper than this, to hang_clearance, prop it up.")
      .greaterThan(0)
      .atMost(0.5);
  o.bind("bar_width", &barWidth,
         "Hang: how wide across, metres, what it hangs from may be: the scan's upward faces within twice this of a "
         "point it hangs from, from 2 cm under it to 10 cm over it, must lie in a strip this wide (a rail, a peg, a "
         "chair's back rail; a scan fattens a 3 cm rail into a ribbon 8 to 11 cm wide); a table's edge or a shelf "
         "board goes on under the hook and fails no_bar.")
      .greaterThan(0)
      .atMost(0.5);
  o.bind("hang_support_share", &hangSupportShare,
         "Hang: the share of the object's base points resting on broad upward faces of the scan (within "
         "support_radius and support_gap; broad: not on a bar, see bar_width) that makes it propped rather than hung "
         "(a hung thing rests on nothing; 0.04 is two of "
         "the 48 base points): a cap lying on a table, or with its rim on a shelf board's front edge; a wall that a "
         "hung bag's back touches faces sideways, and the peg a cap's rim "
         "comes near is a bar: neither counts "
         "(without a scan mesh any scene points count, and support_share props it).")
      .greaterThan(0)
      .atMost(1);
  o.bind("bar_points", &barPoints,
         "Hang: how many scene points on a bar, under the object's material, it must hang from: a hook rests on a "
         "stretch of a bar's top; an umbrella's thin hook meets one scan point of the clothes rack's rail.")
      .atLeast(1)
      .atMost(1000);
  o.bind("seat_gap", &seatGap, "Ride: how near the seat must come to the rider, metres.").greaterThan(0).atMost(0.2);
  o.bind("contact_distance", &contactDistance,
         "Near field: the query's surface within this many metres of the training scene object at the training pose "
         "is its contact with it.")
      .greaterThan(0)
      .atMost(0.2);
  o.bind("near_field_tolerance", &nearFieldTolerance,
         "Near field: a contact point is matched where the test scene is within its training distance plus this, "
         "metres.")
      .greaterThan(0)
      .atMost(0.2);
  o.bind("min_near_field", &minNearField,
         "Near field: the share of the contact that must be matched (with an assets.pairs input), else no_contact.")
      .atLeast(0)
      .atMost(1);
  o.bind("near_field_points", &nearFieldPoints,
         "Near field: at most this many contact points, evenly spread, are tested per prediction (its cost).")
      .atLeast(1)
      .atMost(100000);
  o.bind("sdf_voxel", &sdfVoxel, "Resolution of the query objects' signed distance fields, metres.")
      .atLeast(0.0005)
      .atMost(0.05);
}

void OracleOptions::check() const {
  checkBoundOptions(*this, "oracle options");
  if (barThickness >= hangClearance) {
    char message[160];
    std::snprintf(message, sizeof message, "oracle options: bar_thickness (%g) must be less than hang_clearance (%g)",
                  barThickness, hangClearance);
    throw Error(message);
  }
}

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

bool SceneOracle::onBar(const Vec3f& p) const {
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
  std::size_t n = 0;
  upwardIndex_->forEachInBox(around, [&](std::uint32_t i) {
    const Eigen::Vector2d d((upward_[i] - p).head<2>().cast<double>());
    if (d.squaredNorm() > reach * reach) return;
    sum += d;
    outer += d * d.transpose();
    ++n;
  });
  if (n < 3) return false;  // nothing it rests on faces up there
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
    std::vector<char> covered(std::size_t(nx) * std::size_t(ny), 0);
    index_.forEachInBox(over, [&](std::uint32_t i) {
      if (!materialWithin(object, toObject * points_[i].cast<double>(), down, reach)) return;
      ++v.above;
      covered[cellOf(points_[i].x(), points_[i].y())] = 1;
    });
    if (v.above >= options_.enclosurePoints) {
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
