// Building the Embree scene and recovering shading points from hits.

#include "embree_scene.h"

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <limits>
#include <stdexcept>
#include <string>

#include "illum/error.h"
#include "illum/intersect.h"
#include "illum/log.h"
#include "illum/transform.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace illum::cpu {
namespace {

void embreeError(void*, RTCError code, const char* str) {
  // Embree reports through this callback (C code: no exception may cross it); the error
  // is checked with rtcGetDeviceError after the build.
  logMessage(LogLevel::Error,
             "embree error " + std::to_string(static_cast<int>(code)) + ": " + (str ? str : ""));
}

// The mesh in world space: positions by M, normals by its inverse transpose (as OpenGL's
// normal matrix), in parallel; one padding vertex for Embree's 16-byte loads.
MeshGeom worldMesh(const Mesh& mesh, const glm::mat4& M, unsigned object) {
  MeshGeom g;
  g.object = object;
  const std::size_t n = mesh.positions.size();
  g.positions.resize(n + 1, glm::vec3(0.0f));
  g.triangles = mesh.triangles;
  if (mesh.uvs.size() == n) g.uvs = mesh.uvs;
  const bool mirrored = glm::determinant(glm::mat3(M)) < 0.0f;
  if (mirrored)
    for (glm::uvec3& t : g.triangles) std::swap(t.y, t.z);
  const bool hasNormals = mesh.normals.size() == n;
  if (hasNormals) g.normals.resize(n);
  const glm::mat3 nm = normalMatrix(M);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t k = r.begin(); k != r.end(); ++k) {
                        g.positions[k] = glm::vec3(M * glm::vec4(mesh.positions[k], 1.0f));
                        if (!hasNormals) continue;
                        const glm::vec3 t = nm * mesh.normals[k];
                        const float l = glm::length(t);
                        g.normals[k] = l > 0.0f ? t / l : mesh.normals[k];
                      }
                    });
  if (!hasNormals) {
    Mesh tmp;
    tmp.positions.assign(g.positions.begin(), g.positions.end() - 1);
    tmp.triangles = g.triangles;
    tmp.computeNormalsIfMissing();
    g.normals = std::move(tmp.normals);
  }
  return g;
}

// Whether Embree accepts the ray: finite, with an origin within its range (|x| <= 1.8e18;
// beyond, its kernels assert). The scene reader keeps scenes far inside this range; the
// check makes any ray that still strays outside (from a NaN in shading, say) a miss.
bool usable(const Ray& r) {
  constexpr float kEmbreeLarge = 1e18f;
  for (int i = 0; i < 3; ++i)
    if (!(std::fabs(r.origin[i]) <= kEmbreeLarge) || !(std::fabs(r.direction[i]) <= kEmbreeLarge))
      return false;
  return true;
}

bool finiteBox(glm::vec3 lo, glm::vec3 hi) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(lo[i]) || !std::isfinite(hi[i]) || !(lo[i] <= hi[i])) return false;
  return true;
}

// Ray k of a packet of N, in the sphere's object space (double precision).
void objectRay(const SphereGeom& s, RTCRayN* ray, unsigned N, unsigned k, glm::dvec3& oo,
               glm::dvec3& od) {
  const glm::dvec3 o(RTCRayN_org_x(ray, N, k), RTCRayN_org_y(ray, N, k), RTCRayN_org_z(ray, N, k));
  const glm::dvec3 d(RTCRayN_dir_x(ray, N, k), RTCRayN_dir_y(ray, N, k), RTCRayN_dir_z(ray, N, k));
  oo = glm::dvec3(s.objectFromWorld * glm::dvec4(o, 1.0));
  od = glm::dmat3(s.objectFromWorld) * d;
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

  for (unsigned i = 0; i < scene.objects.size(); ++i) {
    const Object& obj = scene.objects[i];
    const glm::mat4& M = obj.worldFromObject;
    if (obj.kind == Object::Kind::Sphere) {
      SphereGeom s;
      const glm::dmat4 Md(M);
      s.worldFromObject = Md;
      s.objectFromWorld = glm::inverse(Md);
      s.normalFromObject = glm::transpose(glm::inverse(glm::dmat3(Md)));
      // Bounds of an ellipsoid: centre ± the norm of each row of the 3x3 block.
      const glm::vec3 c(M[3]);
      glm::vec3 ext;
      for (int r = 0; r < 3; ++r)
        ext[r] = std::sqrt(M[0][r] * M[0][r] + M[1][r] * M[1][r] + M[2][r] * M[2][r]);
      // Padded by a little more than float rounding of the centre, so that a box never
      // vanishes (Embree's builder asserts on boxes of no size).
      const glm::vec3 pad = ext * 1e-4f + 1e-7f * (glm::abs(c) + 1.0f);
      s.boundsLo = c - ext - pad;
      s.boundsHi = c + ext + pad;
      s.object = i;
      if (!finiteBox(s.boundsLo, s.boundsHi))
        continue;  // refused by the scene reader; never traced
      spheres_.push_back(s);
      continue;
    }
    if (obj.mesh.triangles.empty()) continue;
    meshes_.push_back(worldMesh(obj.mesh, M, i));
  }

  meshOfGeom_.clear();
  for (std::size_t k = 0; k < meshes_.size(); ++k) {
    MeshGeom& g = meshes_[k];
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
  if (!spheres_.empty()) {
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geom, static_cast<unsigned>(spheres_.size()));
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
  const SphereGeom& s = self->spheres_[args->primID];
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
  const SphereGeom& s = self->spheres_[args->primID];
  RTCRayHitN* rh = args->rayhit;
  RTCRayN* ray = RTCRayHitN_RayN(rh, args->N);
  RTCHitN* hit = RTCRayHitN_HitN(rh, args->N);
  for (unsigned k = 0; k < args->N; ++k) {
    if (!args->valid[k]) continue;
    glm::dvec3 oo, od;
    objectRay(s, ray, args->N, k, oo, od);
    const double t =
        unitSphereHit(oo, od, RTCRayN_tnear(ray, args->N, k), RTCRayN_tfar(ray, args->N, k));
    if (t < 0.0) continue;
    const glm::dvec3 n = glm::normalize(s.normalFromObject * (oo + t * od));
    RTCRayN_tfar(ray, args->N, k) = static_cast<float>(t);
    RTCHitN_Ng_x(hit, args->N, k) = static_cast<float>(n.x);
    RTCHitN_Ng_y(hit, args->N, k) = static_cast<float>(n.y);
    RTCHitN_Ng_z(hit, args->N, k) = static_cast<float>(n.z);
    RTCHitN_u(hit, args->N, k) = 0.0f;
    RTCHitN_v(hit, args->N, k) = 0.0f;
    RTCHitN_primID(hit, args->N, k) = args->primID;
    RTCHitN_geomID(hit, args->N, k) = args->geomID;
    RTCHitN_instID(hit, args->N, k, 0) = args->context->instID[0];
  }
}

void EmbreeScene::sphereOccluded(const RTCOccludedFunctionNArguments* args) {
  const auto* self = static_cast<const EmbreeScene*>(args->geometryUserPtr);
  const SphereGeom& s = self->spheres_[args->primID];
  RTCRayN* ray = args->ray;
  for (unsigned k = 0; k < args->N; ++k) {
    if (!args->valid[k]) continue;
    glm::dvec3 oo, od;
    objectRay(s, ray, args->N, k, oo, od);
    if (unitSphereHit(oo, od, RTCRayN_tnear(ray, args->N, k), RTCRayN_tfar(ray, args->N, k)) >= 0.0)
      RTCRayN_tfar(ray, args->N, k) = -std::numeric_limits<float>::infinity();
  }
}

SurfaceHit EmbreeScene::surface(const RTCRayHit& rh) const {
  SurfaceHit h;
  h.t = rh.ray.tfar;
  if (rh.hit.geomID == sphereGeomID_) {
    const SphereGeom& s = spheres_[rh.hit.primID];
    h.object = s.object;
    // The hit point projected back onto the surface (in double precision, object space), so
    // that its error is that of its own coordinates, not of the ray's origin and length:
    // secondary rays then need only a tiny offset to leave the surface.
    const glm::dvec3 o(rh.ray.org_x, rh.ray.org_y, rh.ray.org_z);
    const glm::dvec3 d(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z);
    const glm::dvec3 po =
        glm::dvec3(s.objectFromWorld * glm::dvec4(o + static_cast<double>(rh.ray.tfar) * d, 1.0));
    const double lo = glm::length(po);
    const glm::dvec3 pu = lo > 0.0 ? po / lo : po;
    h.position = glm::vec3(s.worldFromObject * glm::dvec4(pu, 1.0));
    // uv as makeSphere lays them: u = longitude / 2π, v = latitude / π + ½.
    double u = std::atan2(pu.y, pu.x) / (2.0 * 3.14159265358979323846);
    if (u < 0.0) u += 1.0;
    h.uv = glm::vec2(
        static_cast<float>(u),
        static_cast<float>(std::asin(glm::clamp(pu.z, -1.0, 1.0)) / 3.14159265358979323846 + 0.5));
    const glm::dvec3 tw = glm::dmat3(s.worldFromObject) * glm::dvec3(-pu.y, pu.x, 0.0);
    const double lt = glm::length(tw);
    h.tangent = lt > 1e-12 ? glm::vec3(tw / lt) : glm::vec3(0.0f);
    h.normal = glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
    h.geometricNormal = h.normal;
    return h;
  }
  const MeshGeom& g = meshes_[meshOfGeom_[rh.hit.geomID]];
  const glm::uvec3 tri = g.triangles[rh.hit.primID];
  const float u = rh.hit.u, v = rh.hit.v, w = 1.0f - u - v;
  h.object = g.object;
  // Barycentric interpolation (Embree: p = w·p0 + u·p1 + v·p2) of the vertex normals, then
  // normalisation: what OpenGL's perspective-correct varyings + normalize() give.
  h.position = w * g.positions[tri.x] + u * g.positions[tri.y] + v * g.positions[tri.z];
  const glm::vec3 n = w * g.normals[tri.x] + u * g.normals[tri.y] + v * g.normals[tri.z];
  // The triangle's own normal, counter-clockwise = outward: (p1 − p0) × (p2 − p0).
  const glm::vec3 ng =
      glm::cross(g.positions[tri.y] - g.positions[tri.x], g.positions[tri.z] - g.positions[tri.x]);
  const float lg = glm::length(ng);
  h.geometricNormal = lg > 0.0f ? ng / lg : glm::vec3(0.0f, 0.0f, 1.0f);
  const float len = glm::length(n);
  h.normal = len > 0.0f ? n / len : h.geometricNormal;
  if (!g.uvs.empty()) {
    const glm::vec2 t0 = g.uvs[tri.x], t1 = g.uvs[tri.y], t2 = g.uvs[tri.z];
    h.uv = w * t0 + u * t1 + v * t2;
    // ∂P/∂u of the triangle from its edges in position and uv space.
    const glm::vec3 e1 = g.positions[tri.y] - g.positions[tri.x],
                    e2 = g.positions[tri.z] - g.positions[tri.x];
    const glm::vec2 d1 = t1 - t0, d2 = t2 - t0;
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (std::abs(det) > 1e-20f) {
      const glm::vec3 dpdu = (d2.y * e1 - d1.y * e2) / det;
      const float lt = glm::length(dpdu);
      if (lt > 0.0f) h.tangent = dpdu / lt;
    }
  }
  return h;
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
    if (!usable(r) || std::isnan(tnear[k]) || std::isnan(tfar[k])) v[k] = 0;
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
  if (!usable(ray) || std::isnan(tnear) || std::isnan(tfar)) return false;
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
  if (!usable(ray) || std::isnan(tnear) || std::isnan(tfar)) return false;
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
