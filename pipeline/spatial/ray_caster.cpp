#include "pipeline/spatial/ray_caster.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <string>

#include "pipeline/core/error.h"

namespace aff {
namespace {
// Embree calls this from C code, so it must not throw: it keeps the message for check() to report.
void recordError(void* userPtr, RTCError code, const char* message) {
  auto* last = static_cast<std::string*>(userPtr);
  if (last->empty()) *last = "Embree error " + std::to_string(int(code)) + ": " + (message ? message : "");
}
}  // namespace

struct RayCaster::Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::string error;
  void check() const {
    if (!error.empty()) throw Error("building the ray caster failed: " + error);
  }
  ~Embree() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

RayCaster::RayCaster(const Mesh& mesh) : embree_(std::make_unique<Embree>()) {
  if (mesh.faces.empty()) throw Error("cannot ray-cast a mesh without faces");
  for (const auto& f : mesh.faces)
    for (auto i : f)
      if (i >= mesh.positions.size())
        throw Error("a face refers to vertex " + std::to_string(i) + " of " + std::to_string(mesh.positions.size()));
  embree_->device = rtcNewDevice(nullptr);
  if (!embree_->device) throw Error("cannot create an Embree device");
  rtcSetDeviceErrorFunction(embree_->device, recordError, &embree_->error);
  embree_->scene = rtcNewScene(embree_->device);
  RTCGeometry geometry = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), mesh.positions.size()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), mesh.faces.size()));
  embree_->check();
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    for (int k = 0; k < 3; ++k) vertices[3 * i + k] = mesh.positions[i][k];
  for (std::size_t i = 0; i < mesh.faces.size(); ++i)
    for (int k = 0; k < 3; ++k) indices[3 * i + k] = mesh.faces[i][k];
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(embree_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(embree_->scene);
  embree_->check();
}

RayCaster::~RayCaster() = default;

RayCaster::Hit RayCaster::cast(const Vec3f& origin, const Vec3f& direction, float near, float far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = origin.x();
  rh.ray.org_y = origin.y();
  rh.ray.org_z = origin.z();
  rh.ray.dir_x = direction.x();
  rh.ray.dir_y = direction.y();
  rh.ray.dir_z = direction.z();
  rh.ray.tnear = near;
  rh.ray.tfar = far;
  rh.ray.time = 0.f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(embree_->scene, &context, &rh);
  Hit hit;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.found = true;
  hit.distance = rh.ray.tfar;
  hit.face = rh.hit.primID;
  hit.u = rh.hit.u;
  hit.v = rh.hit.v;
  Vec3f n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  n.normalize();
  if (n.dot(direction) > 0) n = -n;
  hit.normal = n;
  return hit;
}

bool RayCaster::occluded(const Vec3f& origin, const Vec3f& direction, float near, float far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  ray.org_x = origin.x();
  ray.org_y = origin.y();
  ray.org_z = origin.z();
  ray.dir_x = direction.x();
  ray.dir_y = direction.y();
  ray.dir_z = direction.z();
  ray.tnear = near;
  ray.tfar = far;
  ray.time = 0.f;
  ray.mask = 0xFFFFFFFFu;
  ray.id = 0;
  ray.flags = 0;
  rtcOccluded1(embree_->scene, &context, &ray);
  // Embree sets tfar to -inf when the ray is blocked.
  return ray.tfar < 0 && std::isinf(ray.tfar);
}

}  // namespace aff
