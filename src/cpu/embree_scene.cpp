// The Embree scene over the world geometry, and Embree's hits as surface points.

#include "embree_scene.h"

#include <limits>
#include <string>

#include "illum/error.h"
#include "illum/log.h"

namespace illum::cpu {
namespace {

void embreeError(void*, RTCError code, const char* str) {
  // Embree reports through this callback (C code: no exception may cross it); the error
  // is checked with rtcGetDeviceError after the build.
  logMessage(LogLevel::Error,
             "embree error " + std::to_string(static_cast<int>(code)) + ": " + (str ? str : ""));
}

// Ray k of a packet of N, in double.
void worldRay(RTCRayN* ray, unsigned N, unsigned k, glm::dvec3& o, glm::dvec3& d) {
  o = glm::dvec3(RTCRayN_org_x(ray, N, k), RTCRayN_org_y(ray, N, k), RTCRayN_org_z(ray, N, k));
  d = glm::dvec3(RTCRayN_dir_x(ray, N, k), RTCRayN_dir_y(ray, N, k), RTCRayN_dir_z(ray, N, k));
}

}  // namespace

EmbreeScene::EmbreeScene(const Scene& scene) {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw BackendError("cannot create the Embree device");
  rtcSetDeviceErrorFunction(device_, embreeError, nullptr);
  scene_ = rtcNewScene(device_);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_LOW);
  // Watertight triangle tests: no ray slips between two triangles along a shared edge.
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);

  geometry_ = worldGeometry(scene);
  meshOfGeom_.clear();
  for (std::size_t k = 0; k < geometry_.meshes.size(); ++k) {
    MeshGeom& g = geometry_.meshes[k];
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    // A fast (Morton) build: a one-frame render of a million triangles is dominated by the
    // build, and the lower-quality tree costs only ~10 % more traversal (docs/performance.md).
    rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_LOW);
    // The buffer holds one padding vertex (Embree reads vertices with 16-byte loads).
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                               g.positions.data(), 0, sizeof(glm::vec3), g.positions.size() - 1);
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, g.triangles.data(),
                               0, sizeof(glm::uvec3), g.triangles.size());
    rtcCommitGeometry(geom);
    const unsigned id = rtcAttachGeometry(scene_, geom);
    rtcReleaseGeometry(geom);
    if (meshOfGeom_.size() <= id) meshOfGeom_.resize(id + 1, -1);
    meshOfGeom_[id] = static_cast<int>(k);
  }
  if (!geometry_.spheres.empty()) {
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geom, static_cast<unsigned>(geometry_.spheres.size()));
    rtcSetGeometryUserData(geom, this);
    rtcSetGeometryBoundsFunction(geom, sphereBounds, this);
    rtcSetGeometryIntersectFunction(geom, sphereIntersect);
    rtcSetGeometryOccludedFunction(geom, sphereOccluded);
    rtcCommitGeometry(geom);
    sphereGeomID_ = rtcAttachGeometry(scene_, geom);
    rtcReleaseGeometry(geom);
    if (meshOfGeom_.size() <= sphereGeomID_) meshOfGeom_.resize(sphereGeomID_ + 1, -1);
  }
  rtcCommitScene(scene_);
  if (rtcGetDeviceError(device_) != RTC_ERROR_NONE)
    throw BackendError("building the Embree scene failed (out of memory?)");
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

void EmbreeScene::sphereBounds(const RTCBoundsFunctionArguments* args) {
  const auto* self = static_cast<const EmbreeScene*>(args->geometryUserPtr);
  const SphereGeom& s = self->geometry_.spheres[args->primID];
  RTCBounds* b = args->bounds_o;
  b->lower_x = s.boundsLo.x;
  b->lower_y = s.boundsLo.y;
  b->lower_z = s.boundsLo.z;
  b->upper_x = s.boundsHi.x;
  b->upper_y = s.boundsHi.y;
  b->upper_z = s.boundsHi.z;
}

void EmbreeScene::sphereIntersect(const RTCIntersectFunctionNArguments* args) {
  const auto* self = static_cast<const EmbreeScene*>(args->geometryUserPtr);
  const SphereGeom& s = self->geometry_.spheres[args->primID];
  RTCRayHitN* rh = args->rayhit;
  RTCRayN* ray = RTCRayHitN_RayN(rh, args->N);
  RTCHitN* hit = RTCRayHitN_HitN(rh, args->N);
  for (unsigned k = 0; k < args->N; ++k) {
    if (!args->valid[k]) continue;
    glm::dvec3 o, d;
    worldRay(ray, args->N, k, o, d);
    glm::vec3 n;
    const double t =
        sphereHit(s, o, d, RTCRayN_tnear(ray, args->N, k), RTCRayN_tfar(ray, args->N, k), &n);
    if (t < 0.0) continue;
    RTCRayN_tfar(ray, args->N, k) = static_cast<float>(t);
    RTCHitN_Ng_x(hit, args->N, k) = n.x;
    RTCHitN_Ng_y(hit, args->N, k) = n.y;
    RTCHitN_Ng_z(hit, args->N, k) = n.z;
    RTCHitN_u(hit, args->N, k) = 0.0f;
    RTCHitN_v(hit, args->N, k) = 0.0f;
    RTCHitN_primID(hit, args->N, k) = args->primID;
    RTCHitN_geomID(hit, args->N, k) = args->geomID;
    RTCHitN_instID(hit, args->N, k, 0) = args->context->instID[0];
  }
}

void EmbreeScene::sphereOccluded(const RTCOccludedFunctionNArguments* args) {
  const auto* self = static_cast<const EmbreeScene*>(args->geometryUserPtr);
  const SphereGeom& s = self->geometry_.spheres[args->primID];
  RTCRayN* ray = args->ray;
  for (unsigned k = 0; k < args->N; ++k) {
    if (!args->valid[k]) continue;
    glm::dvec3 o, d;
    worldRay(ray, args->N, k, o, d);
    if (sphereHit(s, o, d, RTCRayN_tnear(ray, args->N, k), RTCRayN_tfar(ray, args->N, k),
                  nullptr) >= 0.0)
      RTCRayN_tfar(ray, args->N, k) = -std::numeric_limits<float>::infinity();
  }
}

SurfaceHit EmbreeScene::surface(const RTCRayHit& rh) const {
  if (rh.hit.geomID == sphereGeomID_) {
    const Ray ray{glm::vec3(rh.ray.org_x, rh.ray.org_y, rh.ray.org_z),
                  glm::vec3(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z)};
    return sphereSurface(geometry_.spheres[rh.hit.primID], ray, rh.ray.tfar,
                         glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
  }
  return meshSurface(geometry_.meshes[meshOfGeom_[rh.hit.geomID]], rh.hit.primID, rh.hit.u,
                     rh.hit.v, rh.ray.tfar);
}

void EmbreeScene::intersect8(const Ray* rays, const float* tnear, const float* tfar,
                             const int* valid, SurfaceHit* hits, bool* found) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(32) RTCRayHit8 rh;
  alignas(32) int v[8];
  for (int k = 0; k < 8; ++k) {
    v[k] = valid[k] ? -1 : 0;
    const Ray& r = rays[k];
    rh.ray.org_x[k] = r.origin.x;
    rh.ray.org_y[k] = r.origin.y;
    rh.ray.org_z[k] = r.origin.z;
    rh.ray.dir_x[k] = r.direction.x;
    rh.ray.dir_y[k] = r.direction.y;
    rh.ray.dir_z[k] = r.direction.z;
    if (!traceable(r, tnear[k], tfar[k])) v[k] = 0;
    rh.ray.tnear[k] = tnear[k];
    rh.ray.tfar[k] = tfar[k];
    rh.ray.time[k] = 0.0f;
    rh.ray.mask[k] = 0xFFFFFFFFu;
    rh.ray.id[k] = static_cast<unsigned>(k);
    rh.ray.flags[k] = 0;
    rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect8(v, scene_, &ctx, &rh);
  for (int k = 0; k < 8; ++k) {
    found[k] = v[k] && rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
    if (!found[k]) continue;
    RTCRayHit one;
    one.ray.org_x = rh.ray.org_x[k];
    one.ray.org_y = rh.ray.org_y[k];
    one.ray.org_z = rh.ray.org_z[k];
    one.ray.dir_x = rh.ray.dir_x[k];
    one.ray.dir_y = rh.ray.dir_y[k];
    one.ray.dir_z = rh.ray.dir_z[k];
    one.ray.tfar = rh.ray.tfar[k];
    one.hit.Ng_x = rh.hit.Ng_x[k];
    one.hit.Ng_y = rh.hit.Ng_y[k];
    one.hit.Ng_z = rh.hit.Ng_z[k];
    one.hit.u = rh.hit.u[k];
    one.hit.v = rh.hit.v[k];
    one.hit.primID = rh.hit.primID[k];
    one.hit.geomID = rh.hit.geomID[k];
    hits[k] = surface(one);
  }
}

bool EmbreeScene::occluded(const Ray& ray, float tnear, float tfar) const {
  if (!traceable(ray, tnear, tfar)) return false;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r;
  r.org_x = ray.origin.x;
  r.org_y = ray.origin.y;
  r.org_z = ray.origin.z;
  r.dir_x = ray.direction.x;
  r.dir_y = ray.direction.y;
  r.dir_z = ray.direction.z;
  r.tnear = tnear;
  r.tfar = tfar;
  r.time = 0.0f;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
  rtcOccluded1(scene_, &ctx, &r);
  return r.tfar < 0.0f;  // Embree sets tfar to -inf on an occlusion
}

bool EmbreeScene::intersect(const Ray& ray, float tnear, float tfar, SurfaceHit& hit) const {
  if (!traceable(ray, tnear, tfar)) return false;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  rh.ray.org_x = ray.origin.x;
  rh.ray.org_y = ray.origin.y;
  rh.ray.org_z = ray.origin.z;
  rh.ray.dir_x = ray.direction.x;
  rh.ray.dir_y = ray.direction.y;
  rh.ray.dir_z = ray.direction.z;
  rh.ray.tnear = tnear;
  rh.ray.tfar = tfar;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  hit = surface(rh);
  return true;
}

}  // namespace illum::cpu
