// The page's state (page_state.h): the camera's coordinates, the probe, and the state as JSON.

#include "page_state.h"

#include <cstdio>

#include "illum/interaction.h"
#include "illum/shading/shading.h"

namespace illum::web {

PageState& page() {
  static PageState state;
  return state;
}

void PageState::applyCamera() { Orbit{theta, phi, dist}.apply(scene->camera); }

void PageState::readCamera() {
  const Orbit o = Orbit::of(scene->camera);
  theta = o.theta;
  phi = o.phi;
  dist = o.dist;
}

ShadingContext PageState::shadingContext() const {
  ShadingContext ctx;
  ctx.model = draw.model.value_or(scene->model);
  ctx.components = draw.components;
  ctx.sceneAmbient = scene->ambient;
  ctx.infiniteViewer = -scene->camera.forward();
  return ctx;
}

void refreshProbe() {
  PageState& s = page();
  if (!s.probe.active || !s.scene) return;
  const PickedPoint& p = s.probe.point;
  // The terms exactly as the renderers add them (guard and component mask included): the
  // desktop probe's call (apps/viewer/input.cpp).
  s.probe.terms = pointTerms(s.shadingContext(), s.scene->objects[p.object].material, p.position,
                             p.normal, s.scene->camera.position, s.scene->lights);
}

bool probeAt(double x, double y) {
  PageState& s = page();
  if (!s.picker) s.picker = std::make_unique<Picker>(*s.scene);
  const Ray ray =
      s.scene->camera.rayThrough(static_cast<float>(x), static_cast<float>(y), s.width, s.height);
  const auto hit = s.picker->pick(s.scene->camera, ray);
  s.probe.active = hit.has_value();
  if (!hit) return false;
  s.probe.point = *hit;
  s.selectedObject = static_cast<int>(hit->object);  // the material controls follow the probe
  refreshProbe();
  return true;
}

namespace {

// JSON text pieces: numbers with 9 significant digits (a float reads back the same).
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
std::string vec(glm::vec3 v) { return "[" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + "]"; }
std::string str(const std::string& t) {
  std::string out = "\"";
  for (const char c : t) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}
const char* boolean(bool b) { return b ? "true" : "false"; }

}  // namespace

std::string stateJson() {
  const PageState& s = page();
  if (!s.scene) return "null";
  const Scene& sc = *s.scene;
  const Camera& c = sc.camera;
  std::string j = "{\"scene\": " + str(s.sceneName);
  j += ", \"width\": " + std::to_string(s.width) + ", \"height\": " + std::to_string(s.height);
  j += ", \"model\": " + str(modelName(s.draw.model.value_or(sc.model)));
  j += ", \"sceneModel\": " + str(modelName(sc.model));
  j += ", \"components\": " + std::to_string(s.draw.components);
  j +=
      ", \"shading\": " + str(s.draw.shading == gl::Shading::PerPixel ? "per-pixel" : "per-vertex");
  j += std::string(", \"decompose\": ") + boolean(s.decompose);
  j += std::string(", \"wireframe\": ") + boolean(s.draw.wireframe);
  j += std::string(", \"axes\": ") + boolean(s.showAxes);
  j += std::string(", \"animate\": ") + boolean(s.animate);
  j += std::string(", \"mouseMovesLight\": ") + boolean(s.mouseMovesLight);
  j += ", \"background\": " + vec(sc.background);
  j += ", \"ambient\": " + vec(sc.ambient);
  j += ", \"omissions\": [";  // what the OpenGL renderer leaves out of this scene
  const std::vector<std::string> notes = gl::glOmissions(sc);
  for (std::size_t i = 0; i < notes.size(); ++i) j += (i ? ", " : "") + str(notes[i]);
  j += "]";
  j += ", \"camera\": {\"theta\": " + num(s.theta) + ", \"phi\": " + num(s.phi) +
       ", \"dist\": " + num(s.dist) + ", \"target\": " + vec(c.target) +
       ", \"position\": " + vec(c.position) + ", \"up\": " + vec(c.up) +
       ", \"fovy\": " + num(c.fovy) + "}";
  j += ", \"lights\": [";
  for (std::size_t i = 0; i < sc.lights.size(); ++i) {
    const PointLight& L = sc.lights[i];
    j += std::string(i ? ", " : "") + "{\"position\": " + vec(L.position) +
         ", \"ambient\": " + vec(L.ambient) + ", \"diffuse\": " + vec(L.diffuse) +
         ", \"specular\": " + vec(L.specular) + "}";
  }
  j += "], \"objects\": [";
  for (std::size_t i = 0; i < sc.objects.size(); ++i) {
    const Object& o = sc.objects[i];
    const Material& m = o.material;
    j += std::string(i ? ", " : "") + "{\"name\": " + str(o.name) +
         ", \"kind\": " + str(o.kind == Object::Kind::Sphere ? "sphere" : "mesh") +
         ", \"material\": {\"color\": " + vec(m.color) + ", \"ambi\": " + num(m.ambi) +
         ", \"diff\": " + num(m.diff) + ", \"spec\": " + num(m.spec) +
         ", \"shine\": " + num(m.shine) + ", \"alpha\": " + num(m.alpha) + "}}";
  }
  j += "], \"selectedObject\": " + std::to_string(s.selectedObject) +
       ", \"selectedLight\": " + std::to_string(s.selectedLight);
  j += ", \"probe\": ";
  if (!s.probe.active) {
    j += "null";
  } else {
    const PickedPoint& p = s.probe.point;
    const PointTerms& t = s.probe.terms;
    j += "{\"object\": " + std::to_string(p.object) + ", \"position\": " + vec(p.position) +
         ", \"normal\": " + vec(p.normal) + ", \"ambient\": " + vec(t.ambient) +
         ", \"diffuse\": " + vec(t.diffuse) + ", \"specular\": " + vec(t.specular) +
         ", \"sum\": " + vec(glsl::illum_clamp_color(t.ambient + t.diffuse + t.specular));
    if (!sc.lights.empty()) {
      const LightTerms lt =
          lightTerms(s.shadingContext(), sc.objects[p.object].material, p.position, p.normal,
                     c.position, sc.lights[static_cast<std::size_t>(s.selectedLight)]);
      j += ", \"light\": " + std::to_string(s.selectedLight) + ", \"N\": " + vec(lt.N) +
           ", \"w\": " + vec(lt.w) + ", \"wr\": " + vec(lt.wr) + ", \"toEye\": " + vec(lt.toEye);
    }
    j += "}";
  }
  return j + "}";
}

}  // namespace illum::web
