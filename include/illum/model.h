#pragma once
// The illumination models and the component mask, by name (scene key "model",
// option --components), on top of the shared formulas of shading/illumination.glsl.

#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "illum/light.h"
#include "illum/material.h"
#include "illum/shading/shading.h"

namespace illum {

/// The illumination models, valued as the ILLUM_MODEL_* constants of illumination.glsl.
enum class Model : int {
  Course = glsl::ILLUM_MODEL_COURSE,
  OpenGL = glsl::ILLUM_MODEL_OPENGL,
  Phong = glsl::ILLUM_MODEL_PHONG,
  BlinnPhong = glsl::ILLUM_MODEL_BLINN_PHONG,
};
static_assert(static_cast<int>(Model::BlinnPhong) + 1 == glsl::ILLUM_MODEL_COUNT,
              "a model was added: illumination.glsl's ILLUM_MODEL_COUNT counts them");

/// Component mask bits, valued as ILLUM_AMBIENT/DIFFUSE/SPECULAR of illumination.glsl.
enum Component : int {
  Ambient = glsl::ILLUM_AMBIENT,
  Diffuse = glsl::ILLUM_DIFFUSE,
  Specular = glsl::ILLUM_SPECULAR,
  AllComponents = glsl::ILLUM_ALL_COMPONENTS,
};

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
  glm::vec3 sceneAmbient{1.0f};                ///< the scene's ambient light (course/phong models)
  glm::vec3 infiniteViewer{0.0f, 0.0f, 1.0f};  ///< camera's backward axis (opengl model)
};

/// One light at one point, as the renderers shade it (docs/model.md §1-§3): the vectors and
/// each term's value, with the `N·w ≤ 0` guard and the component mask applied.
struct LightTerms {
  bool lit = false;       ///< false: the light is exactly at P and lights nothing (all zero)
  glm::vec3 N{0.0f};      ///< the normal, turned towards the viewer
  glm::vec3 w{0.0f};      ///< unit direction from P towards the light
  glm::vec3 wr{0.0f};     ///< the mirror direction of w about N, w_r = 2 (N·w) N − w
  glm::vec3 toEye{0.0f};  ///< −u, the unit direction from P towards the eye
  glm::vec3 v{0.0f};      ///< the model's view vector: −u, or the infinite viewer (opengl)
  glm::vec3 ambient{0.0f}, diffuse{0.0f}, specular{0.0f};  ///< this light's terms (§2, §3)
};

/// Light L at point P with normal N (unit, facing the viewer) seen from `eye`: its vectors
/// and terms exactly as shadePoint adds them (zero where masked out or N·w ≤ 0).
LightTerms lightTerms(const ShadingContext& ctx, const Material& m, glm::vec3 P, glm::vec3 N,
                      glm::vec3 eye, const PointLight& L);

/// The terms of the model at P, each summed over `lights` (all visible): what the viewer's
/// probe shows. ambient holds the once-per-point term (§2 ①) and the lights' own (§3).
struct PointTerms {
  glm::vec3 ambient{0.0f}, diffuse{0.0f}, specular{0.0f};
};
/// The terms at P (arguments as shadePoint's); their sum is shadePoint's colour up to the
/// order of the float additions.
PointTerms pointTerms(const ShadingContext& ctx, const Material& m, glm::vec3 P, glm::vec3 N,
                      glm::vec3 eye, const std::vector<PointLight>& lights);

/// Colour of point P with normal N (unit, facing the viewer) seen from `eye`, lit by
/// `lights`; unclamped. `lightVisible[i]` false drops light i's diffuse and specular
/// terms (a shadow); pass nullptr when every light is visible.
glm::vec3 shadePoint(const ShadingContext& ctx, const Material& m, glm::vec3 P, glm::vec3 N,
                     glm::vec3 eye, const std::vector<PointLight>& lights,
                     const bool* lightVisible = nullptr);
/// The same with a visible fraction in [0,1] per light (soft shadows): light i's diffuse and
/// specular terms are multiplied by visibility[i]; its ambient term stays.
glm::vec3 shadePoint(const ShadingContext& ctx, const Material& m, glm::vec3 P, glm::vec3 N,
                     glm::vec3 eye, const std::vector<PointLight>& lights, const float* visibility);

}  // namespace illum
