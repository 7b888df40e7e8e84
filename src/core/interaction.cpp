// libg3x's conventions (shared/LIBG3X.md §3): orbit, zoom, pan, light moves, snapshot names.

#include "illum/interaction.h"

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <ctime>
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
  light.position = dist * glm::vec3(std::cos(theta) * std::cos(phi), std::sin(theta) * std::cos(phi), std::sin(phi));
}

void wheelLight(PointLight& light, double steps) {
  light.position *= std::pow(kWheelZoomFactor, static_cast<float>(steps));
}

std::string snapshotName(const std::string& name, const std::string& ext) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%y%m%d-%H%M", &tm);
  char file[512];
  for (int n = 0; n < 100; ++n) {
    std::snprintf(file, sizeof file, "%s-%s.%02d.%s", name.c_str(), stamp, n, ext.c_str());
    struct stat st;
    if (stat(file, &st) != 0) return file;
  }
  return file;  // all 100 taken: the last one is overwritten, as libg3x's counter wraps
}

}  // namespace illum

namespace illum {

std::string saveSnapshot(const Image8& img, const std::string& name, const std::string& ext) {
  const std::string file = snapshotName(name, ext);
  if (ext == "png") writePng(img, file);
  else writeJpeg(img, file);
  return file;
}

}  // namespace illum
