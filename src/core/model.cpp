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

namespace {

// The shading loop of both shadePoint overloads; visibleAt(i) is light i's visible fraction.
template <class Visibility>
glm::vec3 shadeWith(const ShadingContext& ctx, const Material& m, glm::vec3 P, glm::vec3 N,
                    glm::vec3 eye, const std::vector<PointLight>& lights, Visibility visibleAt) {
  const int model = static_cast<int>(ctx.model);
  const glm::vec3 v = glsl::illum_view_vector(model, glm::normalize(eye - P), ctx.infiniteViewer);
  glm::vec3 c(0.0f);
  if (ctx.components & Ambient) c += glsl::illum_ambient(model, m.color, m.ambi, ctx.sceneAmbient);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const PointLight& L = lights[i];
    const glm::vec3 toLight = L.position - P;
    const float d = glm::length(toLight);
    if (d <= 0.0f) continue;  // a light exactly on the surface lights nothing
    const glm::vec3 w = toLight / d;
    const float vis = visibleAt(i);
    auto terms = [&](int comps) {
      return glsl::illum_light_contribution(model, comps, N, w, v, m.color, m.ambi, m.diff, m.spec,
                                            m.shine, L.ambient, L.diffuse, L.specular);
    };
    if (vis >= 1.0f) {
      c += terms(ctx.components);
    } else {
      // A (partly) hidden light keeps its own ambient term (opengl model); its diffuse and
      // specular terms are scaled by the visible part (issue 4: shadows).
      c += terms(ctx.components & Ambient);
      if (vis > 0.0f) c += vis * terms(ctx.components & (Diffuse | Specular));
    }
  }
  return c;
}

}  // namespace

glm::vec3 shadePoint(const ShadingContext& ctx, const Material& m, glm::vec3 P, glm::vec3 N,
                     glm::vec3 eye, const std::vector<PointLight>& lights,
                     const float* visibility) {
  return shadeWith(ctx, m, P, N, eye, lights,
                   [visibility](std::size_t i) { return visibility ? visibility[i] : 1.0f; });
}

glm::vec3 shadePoint(const ShadingContext& ctx, const Material& m, glm::vec3 P, glm::vec3 N,
                     glm::vec3 eye, const std::vector<PointLight>& lights,
                     const bool* lightVisible) {
  return shadeWith(ctx, m, P, N, eye, lights, [lightVisible](std::size_t i) {
    return !lightVisible || lightVisible[i] ? 1.0f : 0.0f;
  });
}

}  // namespace illum
