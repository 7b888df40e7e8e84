// Triangle meshes: validation, generated normals, transforms.

#include "illum/mesh.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "illum/error.h"
#include "illum/transform.h"

namespace illum {

void Mesh::computeNormalsIfMissing() {
  if (normals.size() == positions.size() && !positions.empty()) return;
  normals.assign(positions.size(), glm::vec3(0.0f));
  // Area-weighted: the cross product's length is twice the triangle's area.
  for (const glm::uvec3& t : triangles) {
    const glm::vec3 n =
        glm::cross(positions[t.y] - positions[t.x], positions[t.z] - positions[t.x]);
    normals[t.x] += n;
    normals[t.y] += n;
    normals[t.z] += n;
  }
  for (glm::vec3& n : normals) {
    const float l = glm::length(n);
    n = l > 0.0f ? n / l : glm::vec3(0.0f, 0.0f, 1.0f);
  }
}

void Mesh::bounds(glm::vec3& lo, glm::vec3& hi) const {
  lo = hi = positions.empty() ? glm::vec3(0.0f) : positions[0];
  for (const glm::vec3& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
}

void Mesh::validate(const std::string& what) const {
  if (!normals.empty() && normals.size() != positions.size())
    throw InputError(what + ": " + std::to_string(normals.size()) + " normals for " +
                     std::to_string(positions.size()) + " vertices");
  if (!uvs.empty() && uvs.size() != positions.size())
    throw InputError(what + ": " + std::to_string(uvs.size()) + " uvs for " +
                     std::to_string(positions.size()) + " vertices");
  const std::size_t n = positions.size();
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const glm::uvec3& t = triangles[i];
    if (t.x >= n || t.y >= n || t.z >= n)
      throw InputError(what + ": triangle " + std::to_string(i) +
                       " has a vertex index out of range");
  }
  for (const glm::vec3& p : positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(what + ": a vertex position is not a finite number");
}

Mesh transformed(const Mesh& mesh, const glm::mat4& worldFromObject) {
  Mesh out = mesh;
  const glm::mat3 nm = normalMatrix(worldFromObject);
  for (glm::vec3& p : out.positions) p = glm::vec3(worldFromObject * glm::vec4(p, 1.0f));
  for (glm::vec3& n : out.normals) {
    const glm::vec3 t = nm * n;
    const float l = glm::length(t);
    n = l > 0.0f ? t / l : n;
  }
  // A transform with negative determinant mirrors the mesh: keep triangles counter-clockwise.
  if (glm::determinant(glm::mat3(worldFromObject)) < 0.0f)
    for (glm::uvec3& t : out.triangles) std::swap(t.y, t.z);
  return out;
}

}  // namespace illum
