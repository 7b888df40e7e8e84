// libg3x's camera and light (docs/libg3x.md §1.2, §1.3).

#include <epoxy/gl.h>

#include <cmath>

#include "state.h"

namespace illum::g3x {

Camera G3xState::camera() const {
  Camera c;
  c.position = glm::vec3(cam.pos->x, cam.pos->y, cam.pos->z);
  c.target = glm::vec3(cam.tar->x, cam.tar->y, cam.tar->z);
  c.up = glm::vec3(cam.upv.x, cam.upv.y, cam.upv.z);
  c.fovy = static_cast<float>(cam.near);  // libg3x's "near" is gluPerspective's fovy
  c.near = static_cast<float>(cam.open);  // ... its "open" the zNear
  c.far = static_cast<float>(cam.far);
  return c;
}

namespace {
// libg3x's θ of a Cartesian position: atan(x/y), π/2 when y is zero (not the inverse of the
// spherical form: it is the angle from the y axis).
double libg3xTheta(const G3Xpoint& p) {
  return std::fabs(p.y) < 1e-20 ? 0.5 * 3.14159265358979323846 : std::atan(p.x / p.y);
}

G3Xvector spherical(double theta, double phi, double dist) {
  return G3Xvector{dist * std::cos(theta) * std::cos(phi), dist * std::sin(theta) * std::cos(phi),
                   dist * std::sin(phi)};
}
}  // namespace

}  // namespace illum::g3x

using illum::g3x::state;

extern "C" {

void g3x_SetPerspective(double near, double far, double open) {
  G3Xcamera& c = state().cam;
  c.near = near;
  c.far = far;
  c.open = open;
}

void g3x_SetCameraSpheric4(double theta, double phi, double dist, G3Xpoint target) {
  auto& s = state();
  *s.cam.tar = target;
  s.cam.theta = theta;
  s.cam.phi = phi;
  s.cam.dist = dist;
  *s.cam.pos = illum::g3x::spherical(theta, phi, dist);  // 6d: about the origin
  s.cam.upv = G3Xvector{0, 0, std::cos(phi) > 0 ? 1.0 : -1.0};
}

void g3x_SetCameraSpheric3(double theta, double phi, double dist) {
  auto& s = state();
  s.cam.theta = theta;
  s.cam.phi = phi;
  s.cam.dist = dist;
  const G3Xvector v = illum::g3x::spherical(theta, phi, dist);  // 6e: about the target
  *s.cam.pos = G3Xpoint{s.cam.tar->x + v.x, s.cam.tar->y + v.y, s.cam.tar->z + v.z};
  s.cam.upv = G3Xvector{0, 0, std::cos(phi) > 0 ? 1.0 : -1.0};
}

void g3x_SetCameraCartesian(G3Xpoint pos, G3Xpoint tar) {
  auto& s = state();
  *s.cam.pos = pos;
  *s.cam.tar = tar;
  // libg3x: dist = |pos|, φ = asin(z/dist), θ = atan(x/y) (not the inverse of the spherical form).
  s.cam.dist = std::sqrt(pos.x * pos.x + pos.y * pos.y + pos.z * pos.z);
  s.cam.phi = s.cam.dist > 0 ? std::asin(pos.z / s.cam.dist) : 0.0;
  s.cam.theta = illum::g3x::libg3xTheta(pos);
  s.cam.upv = G3Xvector{0, 0, 1};
  // 6d then re-places the eye from those coordinates (about the origin): x and y swap for y > 0.
  if (illum::g3x::compat6d()) g3x_SetCameraSpheric4(s.cam.theta, s.cam.phi, s.cam.dist, tar);
}

// 6d only stores the value (the eye moves at the next drag); otherwise the camera moves now.
void g3x_SetCameraTheta(double theta) {
  if (illum::g3x::compat6d())
    state().cam.theta = theta;
  else
    g3x_SetCameraSpheric3(theta, state().cam.phi, state().cam.dist);
}
void g3x_SetCameraPhi(double phi) {
  if (illum::g3x::compat6d())
    state().cam.phi = phi;
  else
    g3x_SetCameraSpheric3(state().cam.theta, phi, state().cam.dist);
}
void g3x_SetCameraDist(double dist) {
  if (illum::g3x::compat6d())
    state().cam.dist = dist;
  else
    g3x_SetCameraSpheric3(state().cam.theta, state().cam.phi, dist);
}
void g3x_SetCameraTar(G3Xpoint tar) { *state().cam.tar = tar; }

void g3x_SetCameraTracking(G3Xpoint* pos, G3Xpoint* tar) {
  auto& s = state();
  if (!pos || !tar) {
    illum::g3x::warn("g3x_SetCameraTracking: NULL point (ignored)");
    return;
  }
  s.cam.pos = pos;
  s.cam.tar = tar;
}

G3Xcamera* g3x_GetCamera(void) { return &state().cam; }
double g3x_GetCameraDist(void) { return state().cam.dist; }

void g3x_SetLightSpheric(double theta, double phi, double dist) {
  G3Xlight& l = state().light;
  l.theta = theta;
  l.phi = phi;
  l.dist = dist;
  l.pos = illum::g3x::spherical(theta, phi, dist);
}

void g3x_SetLightCartesian(G3Xpoint pos) {
  G3Xlight& l = state().light;
  l.pos = pos;
  l.dist = std::sqrt(pos.x * pos.x + pos.y * pos.y + pos.z * pos.z);
  l.phi = l.dist > 0 ? std::asin(pos.z / l.dist) : 0.0;
  if (illum::g3x::compat6d()) {  // 6d: θ = atan(x/y), then re-placed from (θ, φ, dist)
    l.theta = illum::g3x::libg3xTheta(pos);
    g3x_SetLightSpheric(l.theta, l.phi, l.dist);
  } else {
    l.theta = std::atan2(pos.y, pos.x);
  }
}

void g3x_SetLightPosition(double x, double y, double z) { state().light.pos = G3Xpoint{x, y, z}; }

void g3x_SetLightAmbient(double r, double g, double b) {
  state().light.ambi = G3Xcolor{(float)r, (float)g, (float)b, 0.f};
}
void g3x_SetLightDiffuse(double r, double g, double b) {
  state().light.diff = G3Xcolor{(float)r, (float)g, (float)b, 0.f};
}
void g3x_SetLightSpecular(double r, double g, double b) {
  state().light.spec = G3Xcolor{(float)r, (float)g, (float)b, 0.f};
}

void g3x_SetSpotSteps(double dx, double dy, double dz) {
  G3Xlight& l = state().light;
  l.dx = dx;
  l.dy = dy;
  l.dz = dz;
}

G3Xlight* g3x_GetLight(void) { return &state().light; }

}  // extern "C"
