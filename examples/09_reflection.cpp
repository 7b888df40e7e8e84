// Mirror reflection (Whitted): local + kr × (colour seen along the mirror direction). A
// mirror ball (kr = 0.8) between two coloured spheres on a slightly reflective ground.
#include <illum/cpu/render.h>
#include <illum/io/image_file.h>
#include <illum/primitives.h>

int main() {
  illum::Scene scene;
  scene.camera.position = {6, 3, 3};
  scene.camera.target = {0, 0, 0.8f};
  scene.lights[0].position = {4, 6, 8};
  scene.background = {0.2f, 0.3f, 0.5f};
  scene.raytrace.shadows = true;
  illum::Material ground({0.8f, 0.8f, 0.75f}, 0.15f, 0.7f, 0.0f, 0.2f);
  ground.reflection = 0.2f;
  illum::Material mirror({0.9f, 0.9f, 0.9f}, 0.0f, 0.1f, 0.6f, 0.95f);
  mirror.reflection = 0.8f;
  scene.objects.push_back(illum::Object::meshObject(illum::makePlane(14, 1), ground));
  scene.objects.push_back(illum::Object::sphere({0, 0, 1}, 1, mirror));
  scene.objects.push_back(illum::Object::sphere({1.0f, 2.2f, 0.6f}, 0.6f,
                                                {{0.9f, 0.15f, 0.1f}, 0.1f, 0.7f, 0.5f, 0.8f}));
  scene.objects.push_back(illum::Object::sphere({-1.2f, -2.0f, 0.6f}, 0.6f,
                                                {{0.1f, 0.3f, 0.9f}, 0.1f, 0.7f, 0.5f, 0.8f}));
  illum::writePng(illum::to8bit(illum::render(scene, {400, 300})), "09_reflection.png");
}
