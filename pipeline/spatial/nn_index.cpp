#include "pipeline/spatial/nn_index.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "pipeline/core/error.h"
#include "pipeline/core/parallel.h"
#include "pipeline/spatial/morton.h"

namespace aff {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// The index's points, in Morton order, grouped into leaves of consecutive points: Embree's
// primitives are the leaves (a box each). One point per leaf answers plain queries fastest; larger
// leaves let ball-constrained queries skip whole leaves outside the ball.
struct Leaves {
  std::uint32_t size = 1;               // points per leaf
  std::vector<Vec3f> sorted;            // positions in Morton order
  std::vector<std::uint32_t> original;  // per sorted point: its index as given
  std::vector<Vec3f> lower, upper;      // per leaf: bounding box
  // Addresses only: ThreadSanitizer's edges into and out of Embree's (uninstrumented) build threads,
  // which call leafBounds.
  char buildStarts = 0, buildEnds = 0;
};

// What a query carries through Embree (its userPtr): the leaves and the best candidate so far.
struct QueryState {
  const Leaves* leaves;
  Vec3f query;
  std::uint32_t best;  // original index
  bool found;
  float distance2;  // squared distance to the best candidate so far (infinite before the first)
  float limit2;     // the caller's maxRadius, squared
  bool inBall;      // only points within the ball (centre, ball2) count
  Vec3f centre;
  float ball2;
};

void leafBounds(const RTCBoundsFunctionArguments* args) {
  const auto& leaves = *static_cast<const Leaves*>(args->geometryUserPtr);
  tsanAcquire(&leaves.buildStarts);
  const Vec3f &lo = leaves.lower[args->primID], &hi = leaves.upper[args->primID];
  RTCBounds* b = args->bounds_o;
  b->lower_x = lo.x(), b->lower_y = lo.y(), b->lower_z = lo.z();
  b->upper_x = hi.x(), b->upper_y = hi.y(), b->upper_z = hi.z();
  tsanRelease(&leaves.buildEnds);
}

// Rays are never cast at this geometry; Embree still wants the callbacks to exist.
void noIntersect(const RTCIntersectFunctionNArguments*) {}
void noOcclusion(const RTCOccludedFunctionNArguments*) {}

bool closestInLeaf(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<QueryState*>(args->userPtr);
  const Leaves& leaves = *state->leaves;
  const std::uint32_t leaf = args->primID;
  if (state->inBall) {
    // A leaf wholly outside the ball is skipped without looking at its points.
    const Vec3f gap = (leaves.lower[leaf] - state->centre).cwiseMax(state->centre - leaves.upper[leaf]).cwiseMax(0.f);
    if (gap.squaredNorm() > state->ball2) return false;
  }
  const std::uint32_t begin = leaf * leaves.size,
                      end = std::min<std::uint32_t>(begin + leaves.size, std::uint32_t(leaves.sorted.size()));
  bool improved = false;
  for (std::uint32_t i = begin; i < end; ++i) {
    const Vec3f& p = leaves.sorted[i];
    if (state->inBall && squaredDistance(p, state->centre) > state->ball2) continue;
    const float d2 = squaredDistance(p, state->query);
    if (d2 > state->limit2) continue;
    const std::uint32_t index = leaves.original[i];
    // Equal distances: the lowest index wins, whatever order the BVH visits them in.
    if (d2 < state->distance2 || (d2 == state->distance2 && index < state->best)) {
      improved |= d2 < state->distance2;
      state->best = index;
      state->distance2 = d2;
      state->found = true;
    }
  }
  if (!improved) return false;
  // Shrink the search radius to just above the distance, never to it: Embree may cull a box that
  // lies exactly at the radius, and an equally near point must still be seen for the tie rule.
  const float d = std::sqrt(state->distance2);
  const float widened = d + d * 1e-6f + 1e-12f;
  if (widened >= args->query->radius) return false;
  args->query->radius = widened;
  return true;
}

// Embree calls this from C code, so it must not throw: it keeps the message for check() to report.
void recordError(void* userPtr, RTCError code, const char* message) {
  auto* last = static_cast<std::string*>(userPtr);
  if (last->empty()) *last = "Embree error " + std::to_string(int(code)) + ": " + (message ? message : "");
}

}  // namespace

struct NearestNeighbourIndex::Embree {
  Leaves leaves;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::string error;  // the first error Embree reported
  void check() const {
    if (!error.empty()) throw Error("building the nearest-neighbour index failed: " + error);
  }
  ~Embree() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

NearestNeighbourIndex::NearestNeighbourIndex(std::vector<Vec3f> points, std::uint32_t leafSize)
    : points_(std::move(points)), embree_(std::make_unique<Embree>()) {
  embree_->leaves.size = std::max<std::uint32_t>(leafSize, 1);
  const std::uint32_t leaf = embree_->leaves.size;
  if (points_.size() > std::numeric_limits<std::uint32_t>::max()) throw Error("too many points for the index");
  embree_->device = rtcNewDevice(nullptr);
  if (!embree_->device) throw Error("cannot create an Embree device");
  rtcSetDeviceErrorFunction(embree_->device, recordError, &embree_->error);
  embree_->scene = rtcNewScene(embree_->device);
  if (points_.empty()) {
    rtcCommitScene(embree_->scene);
    embree_->check();
    return;
  }
  Leaves& leaves = embree_->leaves;
  const std::size_t n = points_.size();
  const std::vector<std::uint64_t> code = mortonCodes(points_);
  leaves.original.resize(n);
  std::iota(leaves.original.begin(), leaves.original.end(), 0u);
  std::sort(leaves.original.begin(), leaves.original.end(),
            [&](std::uint32_t a, std::uint32_t b) { return code[a] != code[b] ? code[a] < code[b] : a < b; });
  leaves.sorted.resize(n);
  for (std::size_t i = 0; i < n; ++i) leaves.sorted[i] = points_[leaves.original[i]];
  const std::size_t count = (n + leaf - 1) / leaf;
  leaves.lower.resize(count);
  leaves.upper.resize(count);
  for (std::size_t l = 0; l < count; ++l) {
    leaves.lower[l] = leaves.upper[l] = leaves.sorted[l * leaf];
    for (std::size_t i = l * leaf; i < std::min(n, (l + 1) * leaf); ++i)
      leaves.lower[l] = leaves.lower[l].cwiseMin(leaves.sorted[i]),
      leaves.upper[l] = leaves.upper[l].cwiseMax(leaves.sorted[i]);
  }
  RTCGeometry geometry = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geometry, unsigned(count));
  rtcSetGeometryUserData(geometry, &leaves);
  rtcSetGeometryBoundsFunction(geometry, leafBounds, &leaves);
  rtcSetGeometryIntersectFunction(geometry, noIntersect);
  rtcSetGeometryOccludedFunction(geometry, noOcclusion);
  rtcSetGeometryPointQueryFunction(geometry, closestInLeaf);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(embree_->scene, geometry);
  rtcReleaseGeometry(geometry);
  tsanRelease(&leaves.buildStarts);
  rtcCommitScene(embree_->scene);
  tsanAcquire(&leaves.buildEnds);
  embree_->check();
}

NearestNeighbourIndex::~NearestNeighbourIndex() = default;

NearestNeighbourIndex::Hit NearestNeighbourIndex::nearest(const Vec3f& query, float maxRadius) const {
  return search(
      QueryState{&embree_->leaves, query, 0, false, kInfinity, maxRadius * maxRadius, false, Vec3f::Zero(), 0.f},
      maxRadius);
}

NearestNeighbourIndex::Hit NearestNeighbourIndex::nearestInBall(const Vec3f& query, const Vec3f& centre,
                                                                float ballRadius, float maxRadius) const {
  if (!(ballRadius >= 0)) return Hit{};
  return search(QueryState{&embree_->leaves, query, 0, false, kInfinity, maxRadius * maxRadius, true, centre,
                           ballRadius * ballRadius},
                maxRadius);
}
template <class State>
NearestNeighbourIndex::Hit NearestNeighbourIndex::search(State state, float maxRadius) const {
  Hit hit;
  const Vec3f query = state.query;
  if (points_.empty()) return hit;
  RTCPointQuery q;
  q.x = query.x();
  q.y = query.y();
  q.z = query.z();
  q.time = 0.f;
  q.radius = maxRadius;
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(embree_->scene, &q, &context, nullptr, &state);
  if (!state.found) return hit;
  hit.found = true;
  hit.index = state.best;
  hit.distance = (points_[state.best] - query).norm();
  return hit;
}

}  // namespace aff
