#pragma once
// The C++ face of illumination.glsl: the shared formulas compiled with GLM standing in for
// GLSL's built-ins. Include this header to evaluate the illumination model on the CPU.

#include <glm/glm.hpp>

namespace illum::glsl {
using glm::clamp;
using glm::dot;
using glm::length;
using glm::max;
using glm::normalize;
using glm::pow;
using glm::vec3;

#define ILLUM_FN inline
#define ILLUM_OUT(T) T&
#include "illumination.glsl"
#undef ILLUM_OUT
#undef ILLUM_FN
}  // namespace illum::glsl
