#pragma once
// The scene's surfaces in world space as the ray tracer meets them: exact spheres (the unit
// sphere under a transform, intersected in double), triangle meshes with their smooth normals
// (docs/model.md §7), and the surface point of a hit. Every intersection backend (the portable
// BVH, illum/bvh_scene.h; Embree in the cpu layer) finds hits on this geometry and turns them
// into SurfaceHits with the same functions, so that their pictures agree.

#include <cmath>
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

/// The surface point where `ray` meets sphere `s` at t (the float distance kept for the hit),
/// with the normal `ng` sphereHit gave: the point reprojected onto the sphere in double, the
/// sphere's uv (longitude, latitude) and tangent.
SurfaceHit sphereSurface(const SphereGeom& s, const Ray& ray, float t, glm::vec3 ng);

/// The surface point of triangle `tri` of mesh `g` at barycentric (u, v) (p = (1−u−v)·p0 +
/// u·p1 + v·p2), found at distance t: the smooth normal, the triangle's own, uv and tangent.
SurfaceHit meshSurface(const MeshGeom& g, unsigned tri, float u, float v, float t);

}  // namespace illum
