// Soft shadows: a spherical area light (radius 1.2) sampled by 64 stratified shadow rays;
// the penumbra is the part of the ground that sees only some of the light.
#include <illum/cpu/render.h>
#include <illum/io/image_file.h>
#include <illum/primitives.h>

int main() {
  illum::Scene scene;
  scene.camera.position = {6, 4, 4};
  scene.lights[0].position = {2, 3, 6};
  scene.lights[0].radius = 1.2f;
  scene.lights[0].samples = 64;
  scene.raytrace.shadows = true;
  scene.objects.push_back(illum::Object::meshObject(
      illum::makePlane(12, 1), {{0.8f, 0.8f, 0.75f}, 0.15f, 0.7f, 0.0f, 0.2f}));
  scene.objects.push_back(
      illum::Object::sphere({0, 0, 1}, 1, {{0.9f, 0.2f, 0.1f}, 0.1f, 0.6f, 0.5f, 0.8f}));
  illum::writePng(illum::to8bit(illum::render(scene, {400, 300})), "08_soft_shadows.png");
}
