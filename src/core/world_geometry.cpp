// The scene's surfaces in world space and the surface points of hits (illum/world_geometry.h).

#include "illum/world_geometry.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <utility>

#include "illum/parallel.h"
#include "illum/transform.h"

namespace illum {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool finiteBox(glm::vec3 lo, glm::vec3 hi) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(lo[i]) || !std::isfinite(hi[i]) || !(lo[i] <= hi[i])) return false;
  return true;
}

// The mesh in world space: positions by M, normals by its inverse transpose (as OpenGL's
// normal matrix), in parallel; one padding vertex for SIMD loads (Embree's 16-byte ones).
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
  constexpr std::size_t kChunk = 4096;
  parallelFor(0, static_cast<int>((n + kChunk - 1) / kChunk), [&](int c) {
    const std::size_t end = std::min(n, (static_cast<std::size_t>(c) + 1) * kChunk);
    for (std::size_t k = static_cast<std::size_t>(c) * kChunk; k < end; ++k) {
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

}  // namespace

WorldGeometry worldGeometry(const Scene& scene) {
  WorldGeometry w;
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
      if (!finiteBox(s.boundsLo, s.boundsHi)) continue;  // refused by the scene reader
      w.spheres.push_back(s);
      continue;
    }
    if (obj.mesh.triangles.empty()) continue;
    w.meshes.push_back(worldMesh(obj.mesh, M, i));
  }
  return w;
}

SurfaceHit sphereSurface(const SphereGeom& s, const Ray& ray, float t, glm::vec3 ng) {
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

SurfaceHit meshSurface(const MeshGeom& g, unsigned triangle, float u, float v, float t) {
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
