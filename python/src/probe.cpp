// probe() for Python: the surface point under a pixel and the terms of the model there, with
// the core's Picker, lightTerms and pointTerms, as the viewer's probe (apps/viewer/input.cpp)
// finds and shows them: docs/model.md §1's vectors N, w, w_r, −u and each term of §2-§3.

#include "bindings.h"  // first: Python.h before the standard headers

#include <cstdio>
#include <glm/geometric.hpp>
#include <optional>
#include <vector>

#include "illum/error.h"
#include "illum/model.h"
#include "illum/shading/shading.h"

namespace illum::python {
namespace {

/// One light at the probed point (illum::LightTerms).
struct LightProbe {
  LightTerms t;
};

/// The probed point: where the pixel's ray meets the scene, and the model's terms there.
struct Probe {
  float x = 0, y = 0;  ///< the image point the ray passes through (pixel centre: x + 0.5)
  PickedPoint point;
  std::string objectName;
  glm::vec3 eye{0.0f};  ///< A, the camera position
  PointTerms terms;
  std::vector<LightProbe> lights;
};

py::array vec(glm::vec3 v) {
  py::array_t<float> a(3);
  auto r = a.mutable_unchecked<1>();
  for (int i = 0; i < 3; ++i) r(i) = v[i];
  return std::move(a);
}

std::string text(glm::vec3 v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", v.x, v.y, v.z);
  return buf;
}

std::optional<Probe> probe(std::shared_ptr<NativeScene> native, double x, double y, int width,
                           int height, const std::optional<std::string>& model,
                           const std::string& components) {
  checkRange("width", width, 1, 32768);
  checkRange("height", height, 1, 32768);
  if (!(x >= 0 && x < width && y >= 0 && y < height)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "the pixel (%g, %g) is outside the %dx%d picture", x, y, width,
                  height);
    throw InputError(buf);
  }
  const Scene& scene = *native->scene;
  // The shading context of the viewer's probe (apps/viewer/input.cpp, probeContext).
  ShadingContext ctx;
  ctx.model = model ? parseModel(*model) : scene.model;
  ctx.components = parseComponents(components);
  ctx.sceneAmbient = scene.ambient;
  ctx.infiniteViewer = -scene.camera.forward();
  // The pixel's ray as the renderers shoot it: through its centre (model.md §7).
  Probe p;
  p.x = static_cast<float>(x + 0.5);
  p.y = static_cast<float>(y + 0.5);
  const Ray ray = scene.camera.rayThrough(p.x, p.y, width, height);
  const std::optional<PickedPoint> hit = native->picker().pick(scene.camera, ray);
  if (!hit) return std::nullopt;
  p.point = *hit;
  p.eye = scene.camera.position;
  const Material& m = scene.objects[hit->object].material;
  p.objectName = scene.objects[hit->object].name;
  p.terms = pointTerms(ctx, m, hit->position, hit->normal, p.eye, scene.lights);
  for (const PointLight& L : scene.lights)
    p.lights.push_back({lightTerms(ctx, m, hit->position, hit->normal, p.eye, L)});
  return p;
}

glm::vec3 sum(const Probe& p) { return p.terms.ambient + p.terms.diffuse + p.terms.specular; }

}  // namespace

void registerProbe(py::module_& m) {
  py::class_<LightProbe>(m, "LightProbe",
                         "One light at a probed point: docs/model.md §1's vectors and this "
                         "light's terms (§2, §3), as the renderers add them.")
      .def_property_readonly(
          "lit", [](const LightProbe& l) { return l.t.lit; },
          "False when the light is exactly at the point (it then lights nothing).")
      .def_property_readonly(
          "N", [](const LightProbe& l) { return vec(l.t.N); }, "The unit normal, towards the eye.")
      .def_property_readonly(
          "w", [](const LightProbe& l) { return vec(l.t.w); },
          "The unit direction from the point towards the light.")
      .def_property_readonly(
          "w_r", [](const LightProbe& l) { return vec(l.t.wr); },
          "The mirror direction of w about N: w_r = 2 (N·w) N − w (model.md §2).")
      .def_property_readonly(
          "minus_u", [](const LightProbe& l) { return vec(l.t.toEye); },
          "−u: the unit direction from the point towards the eye.")
      .def_property_readonly(
          "v", [](const LightProbe& l) { return vec(l.t.v); },
          "The model's view vector: −u, or the infinite viewer of the opengl model (§3).")
      .def_property_readonly(
          "ambient", [](const LightProbe& l) { return vec(l.t.ambient); },
          "This light's ambient term (the opengl model's La·ambi·col; zero otherwise).")
      .def_property_readonly(
          "diffuse", [](const LightProbe& l) { return vec(l.t.diffuse); },
          "This light's diffuse term, zero where N·w ≤ 0 or masked out.")
      .def_property_readonly(
          "specular", [](const LightProbe& l) { return vec(l.t.specular); },
          "This light's specular term, zero where N·w ≤ 0, −u·w_r ≤ 0 or masked out.")
      .def("__repr__", [](const LightProbe& l) {
        return "LightProbe(w=" + text(l.t.w) + ", w_r=" + text(l.t.wr) +
               ", diffuse=" + text(l.t.diffuse) + ", specular=" + text(l.t.specular) + ")";
      });

  py::class_<Probe>(m, "Probe",
                    "The surface point under a pixel and the model's terms there, as the "
                    "viewer's probe shows them.")
      .def_property_readonly(
          "x", [](const Probe& p) { return p.x; }, "The image point's x (the pixel's centre).")
      .def_property_readonly(
          "y", [](const Probe& p) { return p.y; }, "The image point's y (the pixel's centre).")
      .def_property_readonly(
          "P", [](const Probe& p) { return vec(p.point.position); }, "The surface point P.")
      .def_property_readonly(
          "N", [](const Probe& p) { return vec(p.point.normal); },
          "The unit normal at P, turned towards the eye (model.md §7).")
      .def_property_readonly(
          "minus_u", [](const Probe& p) { return vec(glm::normalize(p.eye - p.point.position)); },
          "−u: the unit direction from P towards the eye A.")
      .def_property_readonly(
          "w",
          [](const Probe& p) { return vec(p.lights.empty() ? glm::vec3(0) : p.lights[0].t.w); },
          "w of the first light (lights[i].w for the others; zero without a light).")
      .def_property_readonly(
          "w_r",
          [](const Probe& p) { return vec(p.lights.empty() ? glm::vec3(0) : p.lights[0].t.wr); },
          "w_r of the first light (lights[i].w_r for the others).")
      .def_property_readonly(
          "lights", [](const Probe& p) { return py::tuple(py::cast(p.lights)); },
          "Each light's vectors and terms (LightProbe), in the scene's order.")
      .def_property_readonly(
          "object", [](const Probe& p) { return p.point.object; },
          "The index of the object hit, in the scene's objects.")
      .def_property_readonly(
          "object_name", [](const Probe& p) { return p.objectName; }, "Its name.")
      .def_property_readonly(
          "t", [](const Probe& p) { return p.point.t; },
          "The distance from the eye to P along the ray.")
      .def_property_readonly(
          "ambient", [](const Probe& p) { return vec(p.terms.ambient); },
          "The ambient term: once per point (§2 ①), plus the lights' own (opengl model).")
      .def_property_readonly(
          "diffuse", [](const Probe& p) { return vec(p.terms.diffuse); },
          "The diffuse term, summed over the lights.")
      .def_property_readonly(
          "specular", [](const Probe& p) { return vec(p.terms.specular); },
          "The specular term, summed over the lights.")
      .def_property_readonly(
          "color", [](const Probe& p) { return vec(sum(p)); },
          "ambient + diffuse + specular, unclamped.")
      .def_property_readonly(
          "rgb",
          [](const Probe& p) {
            const glm::vec3 c = sum(p);
            return py::make_tuple(toByte(c.r), toByte(c.g), toByte(c.b));
          },
          "The 8-bit colour the renderers write for this sum (clamp, round: model.md §7).")
      .def("__repr__", [](const Probe& p) {
        return "Probe(P=" + text(p.point.position) + ", N=" + text(p.point.normal) +
               ", object=" + std::to_string(p.point.object) + ", ambient=" + text(p.terms.ambient) +
               ", diffuse=" + text(p.terms.diffuse) + ", specular=" + text(p.terms.specular) + ")";
      });

  m.def("probe", &probe, py::arg("scene"), py::arg("x"), py::arg("y"), py::arg("width"),
        py::arg("height"), py::arg("model"), py::arg("components"),
        "The probe at pixel (x, y) of a width x height picture (see illum.probe).");
}

}  // namespace illum::python
