#include "stages/predict/collision_filter.h"

#include <tbb/blocked_range.h>

#include <algorithm>

#include "pipeline/core/error.h"
#include "pipeline/core/parallel.h"
#include "pipeline/spatial/point_box_index.h"
#include "stages/predict/predictor.h"

namespace aff {

void CollisionOptions::declare(OptionTable& o) {
  o.bind("collision", &enabled,
         "Reject a match whose posed query object holds more than collision_points scene points deeper than "
         "collision_depth (beyond the paper, which checks collisions only for its figures; false: the paper's "
         "method). Needs an assets.objects input, the query objects' meshes.");
  o.bind("collision_depth", &depth, "How deep, metres, a scene point may lie inside the posed query object.")
      .greaterThan(0)
      .atMost(0.1);
  o.bind("collision_points", &points, "How many scene points deeper than collision_depth are still allowed.")
      .atMost(100000);
  o.bind("collision_voxel", &voxel, "Resolution, metres, of the query objects' distance fields.")
      .atLeast(0.001)
      .atMost(0.05);
}

void CollisionOptions::check() const { checkBoundOptions(*this, "collision options"); }

CollisionFilter::CollisionFilter(const std::vector<AgglomeratedPair>& pairs, const std::vector<const Mesh*>& queries,
                                 const CollisionOptions& options)
    : pairs_(pairs), options_(options) {
  options_.check();
  if (queries.size() != pairs.size())
    throw Error("collision test: " + std::to_string(queries.size()) + " query meshes for " +
                std::to_string(pairs.size()) + " pairs");
  // One field per distinct mesh (several pairs share a query object), built in parallel.
  std::vector<const Mesh*> distinct;
  std::vector<std::size_t> which(pairs.size());
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const auto it = std::find(distinct.begin(), distinct.end(), queries[p]);
    which[p] = std::size_t(it - distinct.begin());
    if (it == distinct.end()) distinct.push_back(queries[p]);
  }
  std::vector<std::shared_ptr<const CollisionObject>> built(distinct.size());
  const double reach = options_.depth + 2 * options_.voxel;
  parallelFor(std::size_t(0), distinct.size(), [&](std::size_t i) {
    built[i] = std::make_shared<const CollisionObject>(*distinct[i], options_.voxel, reach);
  });
  for (std::size_t p = 0; p < pairs.size(); ++p) objects_.push_back(built[which[p]]);
}

CollisionFilter::~CollisionFilter() = default;

bool CollisionFilter::collides(const PointBoxIndex& index, const std::vector<Vec3f>& points, std::size_t pair,
                               int orientation, const Vec3f& t) const {
  return pointsInside(index, points, *objects_.at(pair), predictedPose(pairs_.at(pair), orientation, t), options_.depth,
                      options_.points) > options_.points;
}

CollisionCounts CollisionFilter::apply(const PointBoxIndex& index, const std::vector<Vec3f>& points,
                                       const std::vector<std::uint32_t>& tests,
                                       const std::vector<std::uint32_t>& slotOffset, std::uint32_t slots, float from,
                                       float threshold, std::vector<float>& scores) const {
  std::vector<std::size_t> tested(tests.size(), 0);
  std::vector<std::vector<std::uint32_t>> rejected(tests.size());  // per test point: pairs of rejected matches
  // Grain 4: a test point's rows cost up to milliseconds (large objects over many points).
  parallelFor(tbb::blocked_range<std::size_t>(0, tests.size(), 4), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const Vec3f& t = points[tests[i]];
      for (std::size_t p = 0; p < pairs_.size(); ++p)
        for (int o = 0; o < pairs_[p].orientations; ++o) {
          float& s = scores[i * slots + slotOffset[p] + std::uint32_t(o)];
          if (!(s >= from)) continue;
          ++tested[i];
          if (collides(index, points, p, o, t)) {
            if (s >= threshold) rejected[i].push_back(std::uint32_t(p));
            s = kCollides;
          }
        }
    }
  });
  // The counts, in table order once the table is final.
  CollisionCounts counts;
  for (std::size_t i = 0; i < tests.size(); ++i) {
    counts.tested += tested[i];
    counts.rejected += rejected[i].size();
    for (const std::uint32_t p : rejected[i]) ++counts.perCategory[pairs_[p].category];
  }
  return counts;
}

}  // namespace aff
