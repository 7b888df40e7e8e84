#pragma once
// The scene's surfaces in world space as the ray tracer meets them: exact spheres (the unit
// sphere under a transform, intersected in double), triangle meshes with their smooth normals
// (docs/model.md §7), and the surface point of a hit. Every intersection backend (the portable
// BVH, illum/bvh_scene.h; Embree in the cpu layer) finds hits on this geometry and turns them
// into SurfaceHits with the same functions, so that their pictures agree.

#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "illum/camera.h"
#include "illum/intersect.h"
#include "illum/scene.h"

namespace illum {

/// One exact sphere: the unit sphere mapped by worldFromObject.
struct SphereGeom {
  glm::dmat4 worldFromObject;
  glm::dmat4 objectFromWorld;
  glm::dmat3 normalFromObject;   ///< inverse transpose of worldFromObject's 3x3 block
  glm::vec3 boundsLo, boundsHi;  ///< the ellipsoid's box, padded so that it never vanishes
  unsigned object;               ///< index into Scene::objects
};

/// One world-space triangle mesh.
struct MeshGeom {
  std::vector<glm::vec3> positions;   ///< world space, padded by one vertex (for SIMD loads)
  std::vector<glm::vec3> normals;     ///< world-space unit vertex normals
  std::vector<glm::vec2> uvs;         ///< per-vertex uvs, or empty
  std::vector<glm::uvec3> triangles;  ///< counter-clockwise = outward (mirrored placements swapped)
  unsigned object;                    ///< index into Scene::objects
};

/// A surface point found by a ray.
struct SurfaceHit {
  glm::vec3 position;
  glm::vec3 normal;           ///< unit, interpolated (meshes) or exact (spheres); not yet flipped
  glm::vec3 geometricNormal;  ///< unit normal of the surface itself (triangle, or sphere's)
  glm::vec2 uv{0.0f};         ///< texture coordinates (mesh uvs; spheres: longitude, latitude)
  glm::vec3 tangent{0.0f};    ///< unit ∂P/∂u, or zero where undefined
  unsigned object;            ///< index into Scene::objects
  float t;                    ///< distance along the ray, in units of its direction
};

/// The traceable surfaces of a scene in world space (objects that cannot be traced are left
/// out: a sphere whose box is not finite, a mesh without triangles).
struct WorldGeometry {
  std::vector<SphereGeom> spheres;  ///< in the order of Scene::objects
  std::vector<MeshGeom> meshes;     ///< in the order of Scene::objects
};

/// The scene's spheres and meshes in world space: positions by worldFromObject, normals by
/// its inverse transpose (OpenGL's normal matrix), generated where a mesh has none.
WorldGeometry worldGeometry(const Scene& scene);

/// Whether a ray may be traced: origin and direction finite and within ±1e18 (Embree's range;
/// beyond, its kernels assert), tnear and tfar not NaN. Any other ray misses, in every backend.
inline bool traceable(const Ray& r, float tnear, float tfar) {
  constexpr float kLarge = 1e18f;
  for (int i = 0; i < 3; ++i)
    if (!(std::fabs(r.origin[i]) <= kLarge) || !(std::fabs(r.direction[i]) <= kLarge)) return false;
  return !std::isnan(tnear) && !std::isnan(tfar);
}

/// Whether Embree's builder keeps a triangle: every coordinate within ±1.844e18 (its
/// FLT_LARGE); it drops the others, so every backend does.
inline bool triangleInRange(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  constexpr float kLarge = 1.844e18f;
  for (int i = 0; i < 3; ++i)
    if (!(a[i] > -kLarge && a[i] < kLarge && b[i] > -kLarge && b[i] < kLarge && c[i] > -kLarge &&
          c[i] < kLarge))
      return false;
  return true;
}

/// The ray o + t·d against the sphere (double precision, in object space): the nearest root
/// in (tnear, tfar] and the unit normal there in `ng`, or a negative value (ng untouched).
inline double sphereHit(const SphereGeom& s, const glm::dvec3& o, const glm::dvec3& d, double tnear,
                        double tfar, glm::vec3* ng) {
  const glm::dvec3 oo = glm::dvec3(s.objectFromWorld * glm::dvec4(o, 1.0));
  const glm::dvec3 od = glm::dmat3(s.objectFromWorld) * d;
  const double t = unitSphereHit(oo, od, tnear, tfar);
  if (t >= 0.0 && ng) *ng = glm::vec3(glm::normalize(s.normalFromObject * (oo + t * od)));
  return t;
}

// The two surface points below are inline, so that each backend's hit loop compiles them in
// (out of line, the CPU renderer's primary rays lost about 3 % of their speed).

/// The surface point where `ray` meets sphere `s` at t (the float distance kept for the hit),
/// with the normal `ng` sphereHit gave: the point reprojected onto the sphere in double, the
/// sphere's uv (longitude, latitude) and tangent.
inline SurfaceHit sphereSurface(const SphereGeom& s, const Ray& ray, float t, glm::vec3 ng) {
  SurfaceHit h;
  h.t = t;
  h.object = s.object;
  // The hit point projected back onto the surface (in double precision, object space), so
  // that its error is that of its own coordinates, not of the ray's origin and length:
  // secondary rays then need only a tiny offset to leave the surface (illum/optics.h).
  const glm::dvec3 o(ray.origin), d(ray.direction);
  const glm::dvec3 po =
      glm::dvec3(s.objectFromWorld * glm::dvec4(o + static_cast<double>(t) * d, 1.0));
  const double lo = glm::length(po);
  const glm::dvec3 pu = lo > 0.0 ? po / lo : po;
  h.position = glm::vec3(s.worldFromObject * glm::dvec4(pu, 1.0));
  // uv as makeSphere lays them: u = longitude / 2π, v = latitude / π + ½.
  constexpr double kPi = 3.14159265358979323846;
  double u = std::atan2(pu.y, pu.x) / (2.0 * kPi);
  if (u < 0.0) u += 1.0;
  h.uv = glm::vec2(static_cast<float>(u),
                   static_cast<float>(std::asin(glm::clamp(pu.z, -1.0, 1.0)) / kPi + 0.5));
  const glm::dvec3 tw = glm::dmat3(s.worldFromObject) * glm::dvec3(-pu.y, pu.x, 0.0);
  const double lt = glm::length(tw);
  h.tangent = lt > 1e-12 ? glm::vec3(tw / lt) : glm::vec3(0.0f);
  h.normal = ng;
  h.geometricNormal = ng;
  return h;
}

/// The surface point of triangle `triangle` of mesh `g` at barycentric (u, v) (p = (1−u−v)·p0
/// + u·p1 + v·p2), found at distance t: the smooth normal, the triangle's own, uv and tangent.
inline SurfaceHit meshSurface(const MeshGeom& g, unsigned triangle, float u, float v, float t) {
  SurfaceHit h;
  h.t = t;
  const glm::uvec3 tri = g.triangles[triangle];
  const float w = 1.0f - u - v;
  h.object = g.object;
  // Barycentric interpolation (p = w·p0 + u·p1 + v·p2) of the vertex normals, then
  // normalisation: what OpenGL's perspective-correct varyings + normalize() give (model.md §7).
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

}  // namespace illum
