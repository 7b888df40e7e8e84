// The pinhole camera (model.md §4, §7). Matrices follow gluLookAt and gluPerspective exactly,
// so the OpenGL renderer and the ray caster see the same picture.

#include "illum/camera.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace illum {

Camera Camera::spherical(float theta, float phi, float dist, glm::vec3 target) {
  Camera c;
  c.target = target;
  c.setSpherical(theta, phi, dist);
  return c;
}

void Camera::setSpherical(float theta, float phi, float dist) {
  // pos = target + dist·(cosθ cosφ, sinθ cosφ, sinφ); up = (0,0,±1) by the sign of cos φ
  // (model.md §4, libg3x camlight.c).
  const double t = theta, p = phi;
  position = target + dist * glm::vec3(static_cast<float>(std::cos(t) * std::cos(p)),
                                       static_cast<float>(std::sin(t) * std::cos(p)),
                                       static_cast<float>(std::sin(p)));
  up = glm::vec3(0.0f, 0.0f, std::cos(p) >= 0.0 ? 1.0f : -1.0f);
}

float Camera::dist() const { return glm::length(position - target); }

float Camera::theta() const {
  glm::vec3 d = position - target;
  if (up.z < 0.0f) d = -d;  // a flipped camera (cos φ < 0) has its θ on the other side
  return std::atan2(d.y, d.x);
}

float Camera::phi() const {
  const glm::vec3 d = position - target;
  const float len = glm::length(d);
  if (len <= 0.0f) return 0.0f;
  const float s = std::asin(glm::clamp(d.z / len, -1.0f, 1.0f));
  if (up.z < 0.0f) return (s >= 0.0f ? 1.0f : -1.0f) * 3.14159265358979f - s;
  return s;
}

glm::vec3 Camera::forward() const { return glm::normalize(target - position); }

void Camera::basis(glm::vec3& right, glm::vec3& trueUp, glm::vec3& fwd) const {
  // gluLookAt: f = normalize(target - eye), s = normalize(f × up), u = s × f.
  fwd = forward();
  glm::vec3 s = glm::cross(fwd, up);
  if (glm::length(s) < 1e-6f) {
    // Looking along the up hint: pick +Y as up, as a user would expect a picture, not NaN.
    s = glm::cross(fwd, glm::vec3(0.0f, 1.0f, 0.0f));
  }
  right = glm::normalize(s);
  trueUp = glm::cross(right, fwd);
}

glm::mat4 Camera::viewFromWorld() const {
  glm::vec3 r, u, f;
  basis(r, u, f);
  glm::mat4 m(1.0f);
  m[0][0] = r.x;
  m[1][0] = r.y;
  m[2][0] = r.z;
  m[0][1] = u.x;
  m[1][1] = u.y;
  m[2][1] = u.z;
  m[0][2] = -f.x;
  m[1][2] = -f.y;
  m[2][2] = -f.z;
  m[3][0] = -glm::dot(r, position);
  m[3][1] = -glm::dot(u, position);
  m[3][2] = glm::dot(f, position);
  return m;
}

glm::mat4 Camera::clipFromView(float aspect) const {
  return glm::perspective(glm::radians(fovy), aspect, near, far);
}

Ray Camera::rayThrough(float x, float y, int width, int height) const {
  return PixelRays(*this, width, height).through(x, y);
}

PixelRays::PixelRays(const Camera& camera, int w, int h)
    : origin(camera.position),
      tanHalf(std::tan(glm::radians(static_cast<double>(camera.fovy)) * 0.5)),
      aspect(static_cast<double>(w) / h),
      width(w),
      height(h) {
  camera.basis(right, trueUp, forward);
}

bool Camera::project(glm::vec3 p, int width, int height, float& x, float& y) const {
  glm::vec3 r, u, f;
  basis(r, u, f);
  const glm::vec3 d = p - position;
  const float depth = glm::dot(d, f);
  if (depth <= 0.0f) return false;
  const float tanHalf = std::tan(glm::radians(fovy) * 0.5f);
  const float aspect = static_cast<float>(width) / height;
  const float ndcX = glm::dot(d, r) / (depth * tanHalf * aspect);
  const float ndcY = glm::dot(d, u) / (depth * tanHalf);
  x = (ndcX + 1.0f) * 0.5f * width;
  y = (1.0f - ndcY) * 0.5f * height;
  return true;
}

}  // namespace illum
