#include "input.h"

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <glm/geometric.hpp>

#include "illum/model.h"
#include "illum/shading/shading.h"

namespace illum::viewer {
namespace {
constexpr float kRadPerPixel = 0.005f;  // libg3x's mouse speed
constexpr float kZoomStep = 1.05f;

// Spherical coordinates of a light about the origin (libg3x's lights orbit the origin).
void lightSpherical(glm::vec3 p, float& theta, float& phi, float& dist) {
  dist = glm::length(p);
  theta = std::atan2(p.y, p.x);
  phi = dist > 0.0f ? std::asin(glm::clamp(p.z / dist, -1.0f, 1.0f)) : 0.0f;
}
glm::vec3 fromSpherical(float theta, float phi, float dist) {
  return dist * glm::vec3(std::cos(theta) * std::cos(phi), std::sin(theta) * std::cos(phi), std::sin(phi));
}
}  // namespace

void ViewState::applyCamera() { scene.camera.setSpherical(theta, phi, dist); }

void ViewState::readCamera() {
  theta = scene.camera.theta();
  phi = scene.camera.phi();
  dist = scene.camera.dist();
}

void mouseDrag(ViewState& s, double x, double y) {
  const float dx = static_cast<float>(x - s.lastX), dy = static_cast<float>(y - s.lastY);
  s.lastX = x;
  s.lastY = y;
  if (std::abs(x - s.pressX) + std::abs(y - s.pressY) > 2.0) s.dragged = true;
  if (s.leftDown) {
    if (s.mouseMovesLight && !s.scene.lights.empty()) {
      // libg3x light mode: θ += 0.005·dx, φ −= 0.005·dy.
      PointLight& L = s.scene.lights[static_cast<std::size_t>(s.selectedLight)];
      float t, p, d;
      lightSpherical(L.position, t, p, d);
      p = glm::clamp(p - kRadPerPixel * dy, -1.5707f, 1.5707f);
      L.position = fromSpherical(t + kRadPerPixel * dx, p, d);
    } else {
      // libg3x camera: θ = θ0 − 0.005·dx, φ = φ0 + 0.005·dy (φ not clamped; up flips).
      s.theta -= kRadPerPixel * dx;
      s.phi += kRadPerPixel * dy;
      s.applyCamera();
    }
  } else if (s.middleDown) {
    // Pan (libg3x 6e): move camera and target together across the view, so that the point
    // under the cursor at the target's depth follows the cursor.
    Camera& c = s.scene.camera;
    glm::vec3 r, u, f;
    c.basis(r, u, f);
    const float scale = 2.0f * c.dist() * std::tan(glm::radians(c.fovy) * 0.5f) / s.viewHeight;
    const glm::vec3 move = (-dx * r + dy * u) * scale;
    c.target += move;
    c.position += move;
  }
}

void mouseWheel(ViewState& s, double steps) {
  const float k = std::pow(kZoomStep, static_cast<float>(steps));
  if (s.mouseMovesLight && !s.scene.lights.empty()) {
    s.scene.lights[static_cast<std::size_t>(s.selectedLight)].position *= k;
    return;
  }
  s.dist *= k;  // wheel up: dist × 1.05, down: ÷ 1.05 (libg3x 6e)
  s.applyCamera();
}

void probeAt(ViewState& s, double x, double y) {
  if (!s.picker) s.picker = std::make_unique<Picker>(s.scene);
  const Ray ray = s.scene.camera.rayThrough(static_cast<float>(x), static_cast<float>(y),
                                            s.viewWidth, s.viewHeight);
  const auto hit = s.picker->pick(s.scene.camera, ray);
  s.probe.active = hit.has_value();
  if (!hit) return;
  s.probe.point = *hit;
  s.selectedObject = static_cast<int>(hit->object);  // the material panel follows the probe
  const Object& obj = s.scene.objects[hit->object];
  const Material& m = obj.material;
  const int model = static_cast<int>(s.draw.model.value_or(s.scene.model));
  const glm::vec3 toEye = glm::normalize(s.scene.camera.position - hit->position);
  const glm::vec3 v = glsl::illum_view_vector(model, toEye, -s.scene.camera.forward());
  s.probe.ambient = glsl::illum_ambient(model, m.color, m.ambi, s.scene.ambient);
  s.probe.diffuse = s.probe.specular = glm::vec3(0.0f);
  for (const PointLight& L : s.scene.lights) {
    const glm::vec3 w = glm::normalize(L.position - hit->position);
    s.probe.ambient += glsl::illum_light_ambient(model, m.color, m.ambi, L.ambient);
    s.probe.diffuse += glsl::illum_diffuse(hit->normal, w, m.color, m.diff, L.diffuse);
    s.probe.specular += glsl::illum_specular(model, hit->normal, w, v, m.color, m.spec, m.shine, L.specular);
  }
}

void moveLight(ViewState& s, glm::vec3 delta) {
  if (s.scene.lights.empty()) return;
  s.scene.lights[static_cast<std::size_t>(s.selectedLight)].position += delta;
}

std::string snapshotName(const std::string& name, const std::string& ext) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%y%m%d-%H%M", &tm);
  for (int n = 0; n < 100; ++n) {
    char file[512];
    std::snprintf(file, sizeof file, "%s-%s.%02d.%s", name.c_str(), stamp, n, ext.c_str());
    struct stat st;
    if (stat(file, &st) != 0) return file;
  }
  char file[512];
  std::snprintf(file, sizeof file, "%s-%s.99.%s", name.c_str(), stamp, ext.c_str());
  return file;
}

}  // namespace illum::viewer
