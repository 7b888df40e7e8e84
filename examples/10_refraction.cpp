// Refraction: local + kt × (colour seen along the refracted direction), Snell's law with
// ior 1.5, total internal reflection inside, Schlick's Fresnel weighting switched on. A
// glass ball in front of a checker of coloured spheres: the view through it is inverted.
#include <illum/cpu/render.h>
#include <illum/io/image_file.h>
#include <illum/primitives.h>

int main() {
  illum::Scene scene;
  scene.camera.position = {0, -6, 1.5f};
  scene.camera.target = {0, 0, 1};
  scene.lights[0].position = {3, -5, 6};
  scene.background = {0.9f, 0.9f, 0.95f};
  scene.raytrace.shadows = true;
  illum::Material glass({1, 1, 1}, 0.0f, 0.05f, 0.6f, 0.95f);
  glass.transparency = 0.95f;
  glass.ior = 1.5f;
  glass.fresnel = true;
  scene.objects.push_back(illum::Object::meshObject(illum::makePlane(20, 1),
                                                    {{0.6f, 0.6f, 0.6f}, 0.2f, 0.7f, 0.0f, 0.2f}));
  scene.objects.push_back(illum::Object::sphere({0, -2, 1}, 1, glass));
  const glm::vec3 colors[3] = {{0.9f, 0.15f, 0.1f}, {0.1f, 0.7f, 0.2f}, {0.1f, 0.3f, 0.9f}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j)
      scene.objects.push_back(illum::Object::sphere({-1.6f + 1.6f * i, 2.0f, 0.5f + 1.2f * j}, 0.5f,
                                                    {colors[(i + j) % 3], 0.1f, 0.7f, 0.4f, 0.7f}));
  illum::writePng(illum::to8bit(illum::render(scene, {400, 300})), "10_refraction.png");
}
