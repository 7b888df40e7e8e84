// libg3x's conventions (docs/libg3x.md §3): orbit, zoom, pan, light moves.

#include "illum/interaction.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace illum {

Orbit Orbit::of(const Camera& c) { return Orbit{c.theta(), c.phi(), c.dist()}; }

void Orbit::apply(Camera& c) const { c.setSpherical(theta, phi, dist); }

void Orbit::drag(float dx, float dy) {
  theta -= kMouseRadiansPerPixel * dx;
  phi += kMouseRadiansPerPixel * dy;
}

void Orbit::wheel(double steps) { dist *= std::pow(kWheelZoomFactor, static_cast<float>(steps)); }

void panCamera(Camera& c, float dx, float dy, int viewHeight) {
  glm::vec3 r, u, f;
  c.basis(r, u, f);
  const float scale = 2.0f * c.dist() * std::tan(glm::radians(c.fovy) * 0.5f) / viewHeight;
  const glm::vec3 move = (-dx * r + dy * u) * scale;
  c.target += move;
  c.position += move;
}

void orbitLight(PointLight& light, float dx, float dy) {
  const glm::vec3 p = light.position;
  const float dist = glm::length(p);
  const float theta = std::atan2(p.y, p.x) + kMouseRadiansPerPixel * dx;
  float phi = dist > 0.0f ? std::asin(glm::clamp(p.z / dist, -1.0f, 1.0f)) : 0.0f;
  phi = glm::clamp(phi - kMouseRadiansPerPixel * dy, -1.5707f, 1.5707f);
  light.position = dist * glm::vec3(std::cos(theta) * std::cos(phi),
                                    std::sin(theta) * std::cos(phi), std::sin(phi));
}

void wheelLight(PointLight& light, double steps) {
  light.position *= std::pow(kWheelZoomFactor, static_cast<float>(steps));
}

}  // namespace illum
