// Textures: the object's colour Col^Ω read from an image (PNG/JPEG) or a procedural checker
// at the point's uv coordinates, then lit by the same model.
#include <illum/cpu/render.h>
#include <illum/io/image_file.h>
#include <illum/primitives.h>
#include <illum/transform.h>

int main() {
  illum::Scene scene;
  scene.camera.position = {0, -7, 3.5f};
  scene.camera.target = {0, 0, 1};
  scene.lights[0].position = {3, -5, 6};
  illum::Material floor({1, 1, 1}, 0.15f, 0.7f, 0.1f, 0.3f);
  floor.texture.kind = illum::Texture::Kind::Checker;  // procedural
  floor.texture.scale = 8;
  floor.texture.colorA = {0.85f, 0.85f, 0.8f};
  floor.texture.colorB = {0.25f, 0.25f, 0.3f};
  scene.objects.push_back(illum::Object::meshObject(illum::makePlane(10, 1), floor));
  illum::Material bricks({1, 1, 1}, 0.15f, 0.75f, 0.1f, 0.3f);
  bricks.texture = illum::loadImageTexture(ILLUM_DATA_DIR "/textures/bricks.png");  // an image
  scene.objects.push_back(
      illum::Object::meshObject(illum::makePlane(3, 1), bricks,
                                illum::translation({0, 1, 1.5f}) * illum::rotation(90, {1, 0, 0})));
  illum::writePng(illum::to8bit(illum::render(scene, {400, 300})), "11_texture.png");
}
