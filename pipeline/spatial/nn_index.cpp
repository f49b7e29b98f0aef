#include "pipeline/spatial/nn_index.h"

#include <embree3/rtcore.h>

#include <string>

#include "pipeline/core/error.h"

namespace aff {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// What a query carries through Embree (its userPtr): the points and the best candidate so far.
struct QueryState {
  const std::vector<Vec3f>* points;
  Vec3f query;
  std::uint32_t best;
  bool found;
  float distance;  // to the best candidate so far (infinite before the first)
  float limit;     // the caller's maxRadius
  bool inBall;     // only points within the ball (centre, ball2) count
  Vec3f centre;
  float ball2;
};

void pointBounds(const RTCBoundsFunctionArguments* args) {
  const auto& points = *static_cast<const std::vector<Vec3f>*>(args->geometryUserPtr);
  const Vec3f& p = points[args->primID];
  RTCBounds* b = args->bounds_o;
  b->lower_x = b->upper_x = p.x();
  b->lower_y = b->upper_y = p.y();
  b->lower_z = b->upper_z = p.z();
}

// Rays are never cast at this geometry; Embree still wants the callbacks to exist.
void noIntersect(const RTCIntersectFunctionNArguments*) {}
void noOcclusion(const RTCOccludedFunctionNArguments*) {}

bool closestPoint(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<QueryState*>(args->userPtr);
  const Vec3f& p = (*state->points)[args->primID];
  if (state->inBall && (p - state->centre).squaredNorm() > state->ball2) return false;
  const float d = (p - state->query).norm();
  if (d > state->limit) return false;
  if (d < state->distance) {
    state->best = args->primID;
    state->distance = d;
    state->found = true;
    // Shrink the search radius to just above d, never to d itself: Embree may cull a primitive whose
    // bounds lie exactly at the radius, and an equally near point must still be seen for the tie rule.
    const float widened = d + d * 1e-6f + 1e-12f;
    if (widened < args->query->radius) {
      args->query->radius = widened;
      return true;
    }
    return false;
  }
  // Equal distances: the lowest index wins, whatever order the BVH visits them in.
  if (d == state->distance && args->primID < state->best) state->best = args->primID;
  return false;
}

// Embree calls this from C code, so it must not throw: it keeps the message for check() to report.
void recordError(void* userPtr, RTCError code, const char* message) {
  auto* last = static_cast<std::string*>(userPtr);
  if (last->empty()) *last = "Embree error " + std::to_string(int(code)) + ": " + (message ? message : "");
}

}  // namespace

struct NearestNeighbourIndex::Embree {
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

NearestNeighbourIndex::NearestNeighbourIndex(std::vector<Vec3f> points)
    : points_(std::move(points)), embree_(std::make_unique<Embree>()) {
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
  RTCGeometry geometry = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geometry, unsigned(points_.size()));
  rtcSetGeometryUserData(geometry, &points_);
  rtcSetGeometryBoundsFunction(geometry, pointBounds, &points_);
  rtcSetGeometryIntersectFunction(geometry, noIntersect);
  rtcSetGeometryOccludedFunction(geometry, noOcclusion);
  rtcSetGeometryPointQueryFunction(geometry, closestPoint);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(embree_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(embree_->scene);
  embree_->check();
}

NearestNeighbourIndex::~NearestNeighbourIndex() = default;

NearestNeighbourIndex::Hit NearestNeighbourIndex::nearest(const Vec3f& query, float maxRadius) const {
  return search(QueryState{&points_, query, 0, false, kInfinity, maxRadius, false, Vec3f::Zero(), 0.f}, maxRadius);
}

NearestNeighbourIndex::Hit NearestNeighbourIndex::nearestInBall(const Vec3f& query, const Vec3f& centre,
                                                                float ballRadius, float maxRadius) const {
  if (!(ballRadius >= 0)) return Hit{};
  return search(QueryState{&points_, query, 0, false, kInfinity, maxRadius, true, centre, ballRadius * ballRadius},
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
