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
    case Model::Course:
      return "course";
    case Model::OpenGL:
      return "opengl";
    case Model::Phong:
      return "phong";
    case Model::BlinnPhong:
      return "blinn-phong";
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
    if (item == "ambient")
      mask |= Ambient;
    else if (item == "diffuse")
      mask |= Diffuse;
    else if (item == "specular")
      mask |= Specular;
    else
      throw InputError("unknown component \"" + item +
                       "\"; expected a comma-separated list of ambient, diffuse, specular");
  }
  if (mask == 0)
    throw InputError("empty component list; expected ambient, diffuse and/or specular");
  return mask;
}

namespace {

// The once-per-point ambient term (docs/model.md §2 ①, §3), if the mask keeps it.
glm::vec3 pointAmbient(const ShadingContext& ctx, const Material& m) {
  if (!(ctx.components & Ambient)) return glm::vec3(0.0f);
  return glsl::illum_ambient(static_cast<int>(ctx.model), m.color, m.ambi, ctx.sceneAmbient);
}

// lightTerms with −u (toEye) and the model's view vector v, computed once per point.
LightTerms termsAt(const ShadingContext& ctx, const Material& m, glm::vec3 P, glm::vec3 N,
                   glm::vec3 toEye, glm::vec3 v, const PointLight& L) {
  LightTerms t;
  t.N = N;
  t.toEye = toEye;
  t.v = v;
  if (!glsl::illum_light_direction(P, L.position, t.w)) return t;
  t.lit = true;
  t.wr = glsl::illum_mirror(N, t.w);
  // Each term is the light's contribution with only its bit of the mask (illumination.glsl).
  auto term = [&](int bit) {
    return glsl::illum_light_contribution(static_cast<int>(ctx.model), ctx.components & bit, N, t.w,
                                          v, m.color, m.ambi, m.diff, m.spec, m.shine, L.ambient,
                                          L.diffuse, L.specular);
  };
  t.ambient = term(Ambient);
  t.diffuse = term(Diffuse);
  t.specular = term(Specular);
  return t;
}

// The shading loop of both shadePoint overloads; visibleAt(i) is light i's visible fraction.
template <class Visibility>
glm::vec3 shadeWith(const ShadingContext& ctx, const Material& m, glm::vec3 P, glm::vec3 N,
                    glm::vec3 eye, const std::vector<PointLight>& lights, Visibility visibleAt) {
  const glm::vec3 toEye = glm::normalize(eye - P);
  const glm::vec3 v =
      glsl::illum_view_vector(static_cast<int>(ctx.model), toEye, ctx.infiniteViewer);
  glm::vec3 c = pointAmbient(ctx, m);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const LightTerms t = termsAt(ctx, m, P, N, toEye, v, lights[i]);
    if (!t.lit) continue;
    const float vis = visibleAt(i);
    if (vis >= 1.0f) {
      c += t.ambient + t.diffuse + t.specular;
    } else {
      // A (partly) hidden light keeps its own ambient term (opengl model); its diffuse and
      // specular terms are scaled by the visible part (docs/model.md §5).
      c += t.ambient;
      if (vis > 0.0f) c += vis * (t.diffuse + t.specular);
    }
  }
  return c;
}

}  // namespace

LightTerms lightTerms(const ShadingContext& ctx, const Material& m, glm::vec3 P, glm::vec3 N,
                      glm::vec3 eye, const PointLight& L) {
  const glm::vec3 toEye = glm::normalize(eye - P);
  const glm::vec3 v =
      glsl::illum_view_vector(static_cast<int>(ctx.model), toEye, ctx.infiniteViewer);
  return termsAt(ctx, m, P, N, toEye, v, L);
}

PointTerms pointTerms(const ShadingContext& ctx, const Material& m, glm::vec3 P, glm::vec3 N,
                      glm::vec3 eye, const std::vector<PointLight>& lights) {
  PointTerms p;
  p.ambient = pointAmbient(ctx, m);
  for (const PointLight& L : lights) {
    const LightTerms t = lightTerms(ctx, m, P, N, eye, L);
    p.ambient += t.ambient;
    p.diffuse += t.diffuse;
    p.specular += t.specular;
  }
  return p;
}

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
