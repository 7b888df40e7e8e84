// Affine transforms for object placement.

#include "illum/transform.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

namespace illum {

glm::mat4 translation(glm::vec3 t) { return glm::translate(glm::mat4(1.0f), t); }

glm::mat4 rotation(float degrees, glm::vec3 axis) {
  return glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::normalize(axis));
}

glm::mat4 scaling(glm::vec3 s) { return glm::scale(glm::mat4(1.0f), s); }

glm::mat3 normalMatrix(const glm::mat4& m) { return glm::transpose(glm::inverse(glm::mat3(m))); }

}  // namespace illum
