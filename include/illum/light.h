#pragma once
// Point lights: omnidirectional, with three colours as in OpenGL and libg3x (model.md §4).

#include <glm/vec3.hpp>

namespace illum {

/// A point light. Default: white, at (5,5,5), the camera's default place (model.md §4).
struct PointLight {
  glm::vec3 position{5.0f, 5.0f, 5.0f};  ///< world position L
  glm::vec3 ambient{1.0f};               ///< La, used by the opengl model only (model.md §7)
  glm::vec3 diffuse{1.0f};               ///< Ld, multiplies the diffuse term
  glm::vec3 specular{1.0f};              ///< Ls = Col^L, the colour of the highlight
  float radius = 0.0f;  ///< > 0: a spherical area light, for soft shadows (default 0: a point)
  int samples = 16;     ///< shadow rays towards an area light (default 16)
};

}  // namespace illum
