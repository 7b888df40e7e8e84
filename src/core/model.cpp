// Model names, component masks, and the per-point shading loop over the lights, on top of
// the shared formulas (include/illum/shading/illumination.glsl).

#include "illum/model.h"

#include <glm/geometric.hpp>
#include <sstream>

#include "illum/error.h"
#include "illum/shading/shading.h"

namespace illum {

const char* modelName(Model m) {
  switch (m) {
    case Model::Course: return "course";
    case Model::OpenGL: return "opengl";
    case Model::Phong: return "phong";
    case Model::BlinnPhong: return "blinn-phong";
  }
  return "?";
}

Model parseModel(const std::string& name) {
  for (Model m : {Model::Course, Model::OpenGL, Model::Phong, Model::BlinnPhong})
    if (name == modelName(m)) return m;
  throw InputError("unknown model \"" + name +
                   "\"; expected one of: course, opengl, phong, blinn-phong");
}

int parseComponents(const std::string& list) {
  if (list == "all") return AllComponents;
  int mask = 0;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "ambient") mask |= Ambient;
    else if (item == "diffuse") mask |= Diffuse;
    else if (item == "specular") mask |= Specular;
    else
      throw InputError("unknown component \"" + item +
                       "\"; expected a comma-separated list of ambient, diffuse, specular");
  }
  if (mask == 0)
    throw InputError("empty component list; expected ambient, diffuse and/or specular");
  return mask;
}

glm::vec3 shadePoint(const ShadingContext& ctx, const Material& m, glm::vec3 P, glm::vec3 N,
                     glm::vec3 eye, const std::vector<PointLight>& lights,
                     const float* visibility) {
  const int model = static_cast<int>(ctx.model);
  const glm::vec3 v = glsl::illum_view_vector(model, glm::normalize(eye - P), ctx.infiniteViewer);
  glm::vec3 c(0.0f);
  if (ctx.components & Ambient) c += glsl::illum_ambient(model, m.color, m.ambi, ctx.sceneAmbient);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const PointLight& L = lights[i];
    const glm::vec3 toLight = L.position - P;
    const float d = glm::length(toLight);
    if (d <= 0.0f) continue;
    const glm::vec3 w = toLight / d;
    // The light's own ambient (opengl model) is never shadowed; diffuse and specular are
    // scaled by the visible part of the light.
    c += glsl::illum_light_contribution(model, ctx.components & Ambient, N, w, v, m.color, m.ambi,
                                        m.diff, m.spec, m.shine, L.ambient, L.diffuse, L.specular);
    const float vis = visibility ? visibility[i] : 1.0f;
    if (vis > 0.0f)
      c += vis * glsl::illum_light_contribution(model, ctx.components & (Diffuse | Specular), N, w,
                                                v, m.color, m.ambi, m.diff, m.spec, m.shine,
                                                L.ambient, L.diffuse, L.specular);
  }
  return c;
}

glm::vec3 shadePoint(const ShadingContext& ctx, const Material& m, glm::vec3 P, glm::vec3 N,
                     glm::vec3 eye, const std::vector<PointLight>& lights,
                     const bool* lightVisible) {
  const int model = static_cast<int>(ctx.model);
  const glm::vec3 v = glsl::illum_view_vector(model, glm::normalize(eye - P), ctx.infiniteViewer);
  glm::vec3 c(0.0f);
  if (ctx.components & Ambient) c += glsl::illum_ambient(model, m.color, m.ambi, ctx.sceneAmbient);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const PointLight& L = lights[i];
    const glm::vec3 toLight = L.position - P;
    const float d = glm::length(toLight);
    if (d <= 0.0f) continue;  // a light exactly on the surface lights nothing
    // A shadowed point keeps only that light's ambient term (issue 4).
    const int comps = (lightVisible && !lightVisible[i]) ? (ctx.components & Ambient)
                                                         : ctx.components;
    c += glsl::illum_light_contribution(model, comps, N, toLight / d, v, m.color, m.ambi,
                                        m.diff, m.spec, m.shine, L.ambient, L.diffuse,
                                        L.specular);
  }
  return c;
}

}  // namespace illum
