#pragma once
// Triangle meshes with per-vertex normals and uv coordinates.

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace illum {

/// An indexed triangle mesh; normals and uvs are per vertex (same count as positions)
/// or empty.
struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;     ///< unit per-vertex normals, or empty
  std::vector<glm::vec2> uvs;         ///< per-vertex texture coordinates, or empty
  std::vector<glm::uvec3> triangles;  ///< counter-clockwise seen from the outside

  std::size_t triangleCount() const { return triangles.size(); }
  /// Fills `normals` with area-weighted vertex normals when they are missing.
  void computeNormalsIfMissing();
  /// Checks indices and sizes; throws InputError naming `what` if inconsistent.
  void validate(const std::string& what) const;
  /// The axis-aligned bounding box of the positions (both 0 when there are none).
  void bounds(glm::vec3& lo, glm::vec3& hi) const;
};

/// The mesh with positions transformed by M and normals by its inverse transpose.
Mesh transformed(const Mesh& mesh, const glm::mat4& worldFromObject);

}  // namespace illum
