#include "input.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <glm/geometric.hpp>

#include "illum/interaction.h"
#include "illum/model.h"

namespace illum::viewer {

void ViewState::applyCamera() { Orbit{theta, phi, dist}.apply(scene.camera); }

void ViewState::readCamera() {
  const Orbit o = Orbit::of(scene.camera);
  theta = o.theta;
  phi = o.phi;
  dist = o.dist;
}

void orbitDrag(ViewState& s, float dx, float dy) {
  if (s.mouseMovesLight && !s.scene.lights.empty()) {
    orbitLight(s.scene.lights[static_cast<std::size_t>(s.selectedLight)], dx, dy);
    return;
  }
  Orbit o{s.theta, s.phi, s.dist};
  o.drag(dx, dy);
  s.theta = o.theta;
  s.phi = o.phi;
  s.applyCamera();
}

void panDrag(ViewState& s, float dx, float dy) { panCamera(s.scene.camera, dx, dy, s.viewHeight); }

void mouseWheel(ViewState& s, double steps) {
  if (s.mouseMovesLight && !s.scene.lights.empty()) {
    wheelLight(s.scene.lights[static_cast<std::size_t>(s.selectedLight)], steps);
    return;
  }
  Orbit o{s.theta, s.phi, s.dist};
  o.wheel(steps);
  s.dist = o.dist;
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
  // The terms exactly as the renderers add them (guard and component mask included).
  const PointTerms t =
      pointTerms(probeContext(s), s.scene.objects[hit->object].material, hit->position, hit->normal,
                 s.scene.camera.position, s.scene.lights);
  s.probe.ambient = t.ambient;
  s.probe.diffuse = t.diffuse;
  s.probe.specular = t.specular;
}

ShadingContext probeContext(const ViewState& s) {
  ShadingContext ctx;
  ctx.model = s.draw.model.value_or(s.scene.model);
  ctx.components = s.draw.components;
  ctx.sceneAmbient = s.scene.ambient;
  ctx.infiniteViewer = -s.scene.camera.forward();
  return ctx;
}

void moveLight(ViewState& s, glm::vec3 delta) {
  if (s.scene.lights.empty()) return;
  s.scene.lights[static_cast<std::size_t>(s.selectedLight)].position += delta;
}

}  // namespace illum::viewer
