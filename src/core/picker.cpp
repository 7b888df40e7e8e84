// Exact picking (illum/picker.h): the same surfaces the renderers draw — spheres exact under
// their transform, meshes with their smooth normals — found without an acceleration library.

#include "illum/picker.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <limits>

#include "illum/intersect.h"
#include "illum/transform.h"

namespace illum {
namespace {

// Whether o + t·d meets the box [lo, hi] for some t in (tnear, tfar] (slabs, IEEE division).
bool boxHit(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& lo, const glm::dvec3& hi,
            double tnear, double tfar) {
  for (int i = 0; i < 3; ++i) {
    const double inv = 1.0 / d[i];
    double t0 = (lo[i] - o[i]) * inv, t1 = (hi[i] - o[i]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    if (std::isnan(t0) || std::isnan(t1)) {  // d[i] = 0 with o[i] on a slab plane
      if (o[i] < lo[i] || o[i] > hi[i]) return false;
      continue;
    }
    tnear = std::max(tnear, t0);
    tfar = std::min(tfar, t1);
    if (tnear > tfar) return false;
  }
  return true;
}

}  // namespace

Picker::Picker(const Scene& scene) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& obj = scene.objects[i];
    const glm::mat4& M = obj.worldFromObject;
    Part p;
    p.object = i;
    if (obj.kind == Object::Kind::Sphere) {
      p.sphere = true;
      p.worldFromObject = glm::dmat4(M);
      p.objectFromWorld = glm::inverse(p.worldFromObject);
      p.normalFromObject = glm::transpose(glm::inverse(glm::dmat3(p.worldFromObject)));
      // The ellipsoid's box: centre ± the norm of each row of the 3x3 block.
      const glm::dvec3 c(p.worldFromObject[3]);
      glm::dvec3 ext;
      for (int r = 0; r < 3; ++r)
        ext[r] = std::sqrt(p.worldFromObject[0][r] * p.worldFromObject[0][r] +
                           p.worldFromObject[1][r] * p.worldFromObject[1][r] +
                           p.worldFromObject[2][r] * p.worldFromObject[2][r]);
      p.lo = c - ext * (1.0 + 1e-9);
      p.hi = c + ext * (1.0 + 1e-9);
      parts_.push_back(std::move(p));
      continue;
    }
    if (obj.mesh.triangles.empty()) continue;
    // World space as the renderers place it: positions by M, normals by its inverse transpose
    // (OpenGL's normal matrix), generated where the mesh has none.
    Mesh world;
    world.positions.resize(obj.mesh.positions.size());
    for (std::size_t k = 0; k < world.positions.size(); ++k)
      world.positions[k] = glm::vec3(M * glm::vec4(obj.mesh.positions[k], 1.0f));
    world.triangles = obj.mesh.triangles;
    if (obj.mesh.normals.size() == obj.mesh.positions.size()) {
      const glm::mat3 nm = normalMatrix(M);
      world.normals.resize(world.positions.size());
      for (std::size_t k = 0; k < world.normals.size(); ++k) {
        const glm::vec3 t = nm * obj.mesh.normals[k];
        const float l = glm::length(t);
        world.normals[k] = l > 0.0f ? t / l : obj.mesh.normals[k];
      }
    } else {
      world.computeNormalsIfMissing();
    }
    p.lo = glm::dvec3(std::numeric_limits<double>::infinity());
    p.hi = -p.lo;
    for (const glm::vec3& q : world.positions) {
      p.lo = glm::min(p.lo, glm::dvec3(q));
      p.hi = glm::max(p.hi, glm::dvec3(q));
    }
    p.positions = std::move(world.positions);
    p.normals = std::move(world.normals);
    p.triangles = std::move(world.triangles);
    parts_.push_back(std::move(p));
  }
}

std::optional<PickedPoint> Picker::pick(const Camera& camera, const Ray& ray) const {
  const float cosAxis = glm::dot(ray.direction, camera.forward());
  if (!(cosAxis > 0.0f)) return std::nullopt;
  const glm::dvec3 o(ray.origin), d(ray.direction);
  const double tnear = camera.near / cosAxis;
  double best = camera.far / cosAxis;
  std::optional<PickedPoint> found;
  for (const Part& p : parts_) {
    if (!boxHit(o, d, p.lo, p.hi, tnear, best)) continue;
    if (p.sphere) {
      const glm::dvec3 oo(p.objectFromWorld * glm::dvec4(o, 1.0));
      const glm::dvec3 od = glm::dmat3(p.objectFromWorld) * d;
      const double t = unitSphereHit(oo, od, tnear, best);
      if (t < 0.0) continue;
      best = t;
      const glm::dvec3 po = oo + t * od;
      PickedPoint h;
      h.position = glm::vec3(p.worldFromObject * glm::dvec4(po / glm::length(po), 1.0));
      h.normal = glm::vec3(glm::normalize(p.normalFromObject * po));
      h.object = p.object;
      h.t = static_cast<float>(t);
      found = h;
      continue;
    }
    for (const glm::uvec3& tri : p.triangles) {
      double t, u, v;
      if (!triangleHit(o, d, p.positions[tri.x], p.positions[tri.y], p.positions[tri.z], tnear,
                       best, t, u, v))
        continue;
      best = t;
      const float fu = static_cast<float>(u), fv = static_cast<float>(v), fw = 1.0f - fu - fv;
      PickedPoint h;
      h.position = fw * p.positions[tri.x] + fu * p.positions[tri.y] + fv * p.positions[tri.z];
      // The smooth normal, as the renderers interpolate it; the triangle's own where it vanishes.
      const glm::vec3 n = fw * p.normals[tri.x] + fu * p.normals[tri.y] + fv * p.normals[tri.z];
      const glm::vec3 ng = glm::cross(p.positions[tri.y] - p.positions[tri.x],
                                      p.positions[tri.z] - p.positions[tri.x]);
      const float len = glm::length(n), lg = glm::length(ng);
      h.normal = len > 0.0f ? n / len : (lg > 0.0f ? ng / lg : glm::vec3(0.0f, 0.0f, 1.0f));
      h.object = p.object;
      h.t = static_cast<float>(t);
      found = h;
    }
  }
  if (found && glm::dot(found->normal, ray.direction) > 0.0f) found->normal = -found->normal;
  return found;
}

}  // namespace illum
