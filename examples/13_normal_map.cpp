// Normal mapping: the normal read from an image in tangent space, N' = T n_x + B n_y + N n_z
// with n = 2·rgb − 1 and T = ∂P/∂u. Left: bricks textured only; right: the same with their
// normal map — the mortar joints catch the light, on a flat square.
#include <illum/cpu/render.h>
#include <illum/io/image_file.h>
#include <illum/primitives.h>
#include <illum/transform.h>

int main() {
  illum::Scene scene;
  scene.camera.position = {0, -6, 0.5f};
  scene.camera.target = {0, 0, 0};
  scene.lights[0].position = {4, -4, 4};
  illum::Material flat({1, 1, 1}, 0.15f, 0.75f, 0.3f, 0.6f);
  flat.texture = illum::loadImageTexture(ILLUM_DATA_DIR "/textures/bricks.png");
  illum::Material mapped = flat;
  mapped.normalMap = illum::loadImageTexture(ILLUM_DATA_DIR "/textures/bricks-normal.png");
  const glm::mat4 upright = illum::rotation(90, {1, 0, 0});
  scene.objects.push_back(illum::Object::meshObject(illum::makePlane(2, 1), flat,
                                                    illum::translation({-1.1f, 0, 0}) * upright));
  scene.objects.push_back(illum::Object::meshObject(illum::makePlane(2, 1), mapped,
                                                    illum::translation({1.1f, 0, 0}) * upright));
  illum::writePng(illum::to8bit(illum::render(scene, {400, 300})), "13_normal_map.png");
}
