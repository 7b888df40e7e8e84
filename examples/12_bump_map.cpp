// Bump mapping: a height field h(u,v) tilts the normal, N' = normalize(N − s (h_u T + h_v B)),
// so the surface looks rough while the geometry stays a smooth sphere (see its silhouette).
// Left: procedural waves; right: the brick height map.
#include <illum/cpu/render.h>
#include <illum/io/image_file.h>

int main() {
  illum::Scene scene;
  scene.camera.position = {0, -6, 1};
  scene.lights[0].position = {3, -5, 5};
  illum::Material waves({0.3f, 0.6f, 0.9f}, 0.1f, 0.6f, 0.6f, 0.85f);
  waves.bump.kind = illum::Texture::Kind::Waves;
  waves.bump.scale = 12;     // waves per unit of uv
  waves.bumpScale = 0.004f;  // height per unit of uv
  illum::Material bricks({0.8f, 0.5f, 0.3f}, 0.1f, 0.6f, 0.4f, 0.7f);
  bricks.bump = illum::loadImageTexture(ILLUM_DATA_DIR "/textures/bricks-height.png");
  bricks.bumpScale = 0.005f;
  scene.objects.push_back(illum::Object::sphere({-1.2f, 0, 0}, 1, waves));
  scene.objects.push_back(illum::Object::sphere({1.2f, 0, 0}, 1, bricks));
  illum::writePng(illum::to8bit(illum::render(scene, {400, 300})), "12_bump_map.png");
}
