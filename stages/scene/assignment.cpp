#include "stages/scene/assignment.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>

#include "pipeline/core/error.h"

namespace aff {

void AssignOptions::declare(OptionTable& o) {
  o.bind("min_score", &minScore,
         "Only predictions scored at least this are placed (0: every row of the predictions table, which holds the "
         "matches at its stage's threshold and any lower scores it was asked to write).")
      .atLeast(0)
      .atMost(1);
  o.bind("per_pair", &perPair, "At most this many placed objects per pair.").atLeast(1).atMost(100000);
  o.bind("per_category", &perCategory, "At most this many placed objects per category.").atLeast(1).atMost(100000);
  o.bind("penetration_depth", &penetrationDepth,
         "How deep, metres, a scene point may lie inside a placed object (the evaluation oracle's test).")
      .greaterThan(0)
      .atMost(0.1);
  o.bind("penetration_points", &penetrationPoints,
         "How many scene points deeper than penetration_depth a placed object may still hold.")
      .atMost(100000);
  o.bind("overlap_depth", &overlapDepth,
         "How deep, metres, two placed objects' surfaces may reach into each other (they may touch, not "
         "interpenetrate).")
      .greaterThan(0)
      .atMost(0.1);
  o.bind("voxel", &voxel, "Resolution, metres, of the placed objects' distance fields.").atLeast(0.001).atMost(0.05);
  o.bind("surface_samples", &surfaceSamples, "Points on each object's surface tested against the others.")
      .atLeast(10)
      .atMost(1000000);
}

void AssignOptions::check() const { checkBoundOptions(*this, "assign options"); }

namespace {

bool boxesMeet(const Aabb& a, const Aabb& b) {
  return (a.min.array() <= b.max.array()).all() && (b.min.array() <= a.max.array()).all();
}

// Whether some of `from`'s surface points, at `poseFrom`, lie deeper than `depth` inside `into` at
// `poseInto`.
bool reachesInto(const AssignObject& from, const Mat4d& poseFrom, const AssignObject& into, const Mat4d& poseInto,
                 double depth) {
  const Eigen::Affine3d toInto = Eigen::Affine3d(poseInto).inverse() * Eigen::Affine3d(poseFrom);
  std::vector<Vec3d> points;
  points.reserve(from.surface->size());
  for (const auto& p : *from.surface) points.push_back(toInto * p);
  return into.collision->sdf().countBelow(points, -depth, 0) > 0;
}

}  // namespace

bool objectsOverlap(const AssignObject& a, const Mat4d& poseA, const AssignObject& b, const Mat4d& poseB,
                    double depth) {
  if (!boxesMeet(transformedBox(a.collision->box(), Eigen::Affine3d(poseA)),
                 transformedBox(b.collision->box(), Eigen::Affine3d(poseB))))
    return false;
  // Both ways: a small object wholly inside a large one has every point inside it, but none of the
  // large one's points inside itself.
  return reachesInto(a, poseA, b, poseB, depth) || reachesInto(b, poseB, a, poseA, depth);
}

AssignResult assignPredictions(const std::vector<Prediction>& rows,
                               const std::function<AssignObject(const Prediction&)>& objectOf,
                               const PointBoxIndex& scene, const std::vector<Vec3f>& points,
                               const AssignOptions& options) {
  options.check();
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].score >= options.minScore) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Prediction &x = rows[a], &y = rows[b];
    if (x.score != y.score) return x.score > y.score;
    if (x.testPoint != y.testPoint) return x.testPoint < y.testPoint;
    if (x.pair != y.pair) return x.pair < y.pair;
    return x.orientation < y.orientation;
  });
  AssignResult result;
  result.considered = order.size();
  std::map<std::string, std::size_t> perPair;
  std::vector<AssignObject> keptObjects;
  for (std::size_t i : order) {
    const Prediction& p = rows[i];
    if (perPair[p.pair] >= options.perPair || result.keptPerCategory[p.category] >= options.perCategory) {
      ++result.rejectedCap;
      continue;
    }
    const AssignObject object = objectOf(p);
    if (!object.collision || !object.surface) throw Error("assign: no query object for pair " + p.pair);
    bool overlaps = false;
    for (std::size_t k = 0; k < result.kept.size() && !overlaps; ++k)
      overlaps = objectsOverlap(object, p.pose, keptObjects[k], rows[result.kept[k]].pose, options.overlapDepth);
    if (overlaps) {
      ++result.rejectedObject;
      continue;
    }
    if (pointsInside(scene, points, *object.collision, p.pose, options.penetrationDepth, options.penetrationPoints) >
        options.penetrationPoints) {
      ++result.rejectedScene;
      continue;
    }
    result.kept.push_back(i);
    keptObjects.push_back(object);
    ++perPair[p.pair];
    ++result.keptPerCategory[p.category];
  }
  return result;
}

}  // namespace aff
