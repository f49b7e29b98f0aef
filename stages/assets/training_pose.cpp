#include "stages/assets/training_pose.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <limits>
#include <optional>

#include "pipeline/core/error.h"

namespace aff {
namespace {

// Every n-th point, for the drop search; the final checks use all of them.
std::vector<Vec3f> subsample(const std::vector<Vec3f>& points, std::size_t max) {
  if (points.size() <= max) return points;
  std::vector<Vec3f> out;
  const double stride = double(points.size()) / double(max);
  for (std::size_t i = 0; i < max; ++i) out.push_back(points[std::size_t(double(i) * stride)]);
  return out;
}

// Where the recipe puts the rotated query: over the target, and dropped to contact when asked.
Vec3d placeQuery(const PairSpec& spec, const std::vector<Vec3f>& rotated, const SignedDistanceField& sceneSdf) {
  Vec3d offset = spec.pose.target - spec.pose.anchor;
  if (!spec.pose.heightGiven) {
    double lowest = std::numeric_limits<double>::infinity();
    for (const auto& p : rotated) lowest = std::min(lowest, double(p.z()));
    offset.z() = sceneSdf.bounds().max.z() + sceneSdf.band() + 0.01 - lowest;
  }
  if (spec.pose.drop) {
    const auto dropped = dropToContact(sceneSdf, subsample(rotated, 20000), offset, spec.pose.gap);
    if (!dropped)
      throw Error(spec.file + ": the query object falls past the scene object without touching it (check pose.target)");
    offset = *dropped;
  }
  return offset;
}

// The smallest distance of the scene's vertices near the posed query to the query's own field: a
// thin scene part poking between query vertices is seen only from the query's side. Infinity when
// none is within reach.
double sceneToQuery(const PairSpec& spec, const Mesh& posedQuery, const Mesh& scene, double voxel) {
  const double queryVoxel = std::min(voxel, boundsOf(posedQuery).size().minCoeff() / 8);
  Aabb reach = boundsOf(posedQuery);
  const double queryReach = contactReach(spec, queryVoxel);
  reach.min.array() -= queryReach;
  reach.max.array() += queryReach;
  std::vector<Vec3f> nearby;
  for (const auto& p : scene.positions)
    if ((p.cast<double>().array() >= reach.min.array()).all() && (p.cast<double>().array() <= reach.max.array()).all())
      nearby.push_back(p);
  if (nearby.empty()) return std::numeric_limits<double>::infinity();
  const SignedDistanceField querySdf(posedQuery, queryVoxel, queryReach);
  const double d = querySdf.minDistance(nearby);
  return querySdf.inBand(d) ? d : std::numeric_limits<double>::infinity();
}

// The lowest and highest of the posed query's vertices within `band` of the scene object, as
// fractions of the query's height; nothing when none is (the contact is a thin scene part between
// the query's vertices, seen only from the query's side).
std::optional<std::pair<double, double>> contactHeights(const std::vector<Vec3f>& posed,
                                                        const SignedDistanceField& sceneSdf, double band) {
  float lowest = std::numeric_limits<float>::max(), highest = -lowest;
  for (const auto& p : posed) lowest = std::min(lowest, p.z()), highest = std::max(highest, p.z());
  const double height = std::max(double(highest - lowest), 1e-9);
  std::optional<std::pair<double, double>> out;
  for (const auto& p : posed) {
    const double d = sceneSdf.distance(p.cast<double>());
    if (!sceneSdf.inBand(d) || d > band) continue;
    const double f = std::clamp(double(p.z() - lowest) / height, 0.0, 1.0);
    if (!out) out.emplace(f, f);
    out->first = std::min(out->first, f);
    out->second = std::max(out->second, f);
  }
  return out;
}

}  // namespace

std::string relationProblem(const std::string& category, double low, double high,
                            const std::optional<std::pair<double, double>>& allowed) {
  char where[96];
  std::snprintf(where, sizeof where, "touches the scene object from %.0f %% to %.0f %% of its height", 100 * low,
                100 * high);
  if (allowed) {
    if (low >= allowed->first - 1e-9 && high <= allowed->second + 1e-9) return "";
    char range[96];
    std::snprintf(range, sizeof range, " (the pair's contact_heights allow %.0f %% to %.0f %%)", 100 * allowed->first,
                  100 * allowed->second);
    return std::string("touches outside its contact heights: it ") + where + range;
  }
  if ((category == "Place" || category == "Fill") && low > 0.1)
    return std::string("does not rest on its base: it ") + where + " (a " + category +
           " pose needs a contact in its lowest 10 %)";
  if ((category == "Sit" || category == "Ride") && high <= 0.25)
    return std::string("is not seated: it ") + where + " (a " + category +
           " pose needs a contact above its lowest 25 %)";
  if (category == "Sit" && low < 0.1)
    return std::string("stands on the seat: it ") + where +
           " (a Sit pose has no contact in its lowest 10 %: the feet are off the seat)";
  if (category == "Hang" && low < 0.5)
    return std::string("does not hang: it ") + where + " (a Hang pose touches only in its upper half)";
  return "";
}

double contactReach(const PairSpec& spec, double voxel) {
  return std::max({spec.tolerance, 2 * spec.pose.gap, spec.maxPenetration}) + 2 * voxel;
}

TrainingPose findTrainingPose(const PairSpec& spec, const Mesh& query, const Mesh& scene,
                              const SignedDistanceField& sceneSdf, double voxel) {
  const Eigen::Matrix3d rotation = rotationFromDegrees(spec.pose.rotateDegrees);
  std::vector<Vec3f> rotated;
  rotated.reserve(query.positions.size());
  for (const auto& p : query.positions) rotated.push_back((rotation * p.cast<double>()).cast<float>());
  const Vec3d offset = placeQuery(spec, rotated, sceneSdf);

  // Checks on every vertex: the query's in the scene's field, the scene's (near the query) in the query's.
  TrainingPose out;
  const double queryToScene = sceneSdf.minDistance(rotated, offset);
  out.posedQuery = query;
  for (std::size_t k = 0; k < rotated.size(); ++k) out.posedQuery.positions[k] = rotated[k] + offset.cast<float>();
  out.posedQuery.normals.clear();
  // A value at the edge of the band only says "at least this far".
  out.clearance = std::min(sceneSdf.inBand(queryToScene) ? queryToScene : std::numeric_limits<double>::infinity(),
                           sceneToQuery(spec, out.posedQuery, scene, voxel));
  out.penetration = std::max(0.0, -out.clearance);
  char measured[160];
  std::snprintf(measured, sizeof measured, "clearance %.2f mm, penetration %.2f mm", out.clearance * 1000,
                out.penetration * 1000);
  if (out.penetration > spec.maxPenetration)
    throw Error(spec.file + ": the objects interpenetrate at the training pose (" + measured + ", allowed " +
                std::to_string(spec.maxPenetration * 1000).substr(0, 4) + " mm)");
  if (out.clearance > spec.tolerance)
    throw Error(spec.file + ": the objects do not touch at the training pose (" + measured + ", tolerance " +
                std::to_string(spec.tolerance * 1000).substr(0, 4) + " mm)");
  if (const auto heights = contactHeights(out.posedQuery.positions, sceneSdf, spec.tolerance + sceneSdf.voxel())) {
    out.contactLow = heights->first;
    out.contactHigh = heights->second;
    const std::string problem = relationProblem(spec.category, out.contactLow, out.contactHigh, spec.contactHeights);
    if (!problem.empty())
      throw Error(spec.file + ": the training pose does not show the " + spec.category + " relation: the query " +
                  problem + "; check pose.anchor and pose.target, and the query model's orientation");
  }
  out.pose.topLeftCorner<3, 3>() = rotation;
  out.pose.topRightCorner<3, 1>() = offset;
  return out;
}

}  // namespace aff
