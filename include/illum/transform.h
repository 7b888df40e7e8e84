#pragma once
// Affine transforms of objects: translate, rotate (degrees about an axis), scale, matrix.

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace illum {

/// Translation by t.
glm::mat4 translation(glm::vec3 t);
/// Rotation by `degrees` about `axis` (right-handed, counter-clockwise looking down the axis).
glm::mat4 rotation(float degrees, glm::vec3 axis);
/// Scaling by s per axis.
glm::mat4 scaling(glm::vec3 s);
/// Inverse transpose of the upper 3x3 block, for normals.
glm::mat3 normalMatrix(const glm::mat4& m);

}  // namespace illum
