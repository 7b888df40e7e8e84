#pragma once
// The illumination models and the component mask, by name (scene key "model",
// option --components), on top of the shared formulas of shading/illumination.glsl.

#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "illum/light.h"
#include "illum/material.h"

namespace illum {

/// The illumination models (values equal the ILLUM_MODEL_* constants of the shaders).
enum class Model : int { Course = 0, OpenGL = 1, Phong = 2, BlinnPhong = 3 };

/// Component mask bits (equal ILLUM_AMBIENT/DIFFUSE/SPECULAR of the shaders).
enum Component : int { Ambient = 1, Diffuse = 2, Specular = 4, AllComponents = 7 };

/// The model's scene-file name: "course", "opengl", "phong", "blinn-phong".
const char* modelName(Model m);
/// Parses a model name; throws InputError listing the valid names otherwise.
Model parseModel(const std::string& name);
/// Parses "ambient,diffuse,specular" (any subset, or "all"); throws InputError otherwise.
int parseComponents(const std::string& list);

/// What the shading of one point needs to know about its surroundings.
struct ShadingContext {
  Model model = Model::Course;
  int components = AllComponents;
  glm::vec3 sceneAmbient{1.0f};   ///< the scene's ambient light (course/phong models)
  glm::vec3 infiniteViewer{0.0f, 0.0f, 1.0f};  ///< camera's backward axis (opengl model)
};

/// Colour of point P with normal N (unit, facing the viewer) seen from `eye`, lit by
/// `lights`; unclamped. `lightVisible[i]` false drops light i's diffuse and specular
/// terms (a shadow); pass nullptr when every light is visible.
glm::vec3 shadePoint(const ShadingContext& ctx, const Material& m, glm::vec3 P, glm::vec3 N,
                     glm::vec3 eye, const std::vector<PointLight>& lights,
                     const bool* lightVisible = nullptr);
/// The same with a visible fraction in [0,1] per light (soft shadows): light i's diffuse and
/// specular terms are multiplied by visibility[i]; its ambient term stays.
glm::vec3 shadePoint(const ShadingContext& ctx, const Material& m, glm::vec3 P, glm::vec3 N,
                     glm::vec3 eye, const std::vector<PointLight>& lights,
                     const float* visibility);

}  // namespace illum
