// The scene's surfaces in world space (illum/world_geometry.h).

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

}  // namespace illum
