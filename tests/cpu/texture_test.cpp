// Textures, bump and normal maps: sampling in closed form, uv and tangents on spheres,
// a flat normal map reproduces the geometric normal, a checker's pixels by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "cpu/embree_scene.h"
#include "illum/cpu/render.h"
#include "illum/error.h"
#include "illum/io/image_file.h"
#include "illum/io/scene_files.h"
#include "illum/primitives.h"
#include "illum/scene_file.h"

using namespace illum;

namespace {

std::uint8_t byteOf(double v) {
  v = std::min(1.0, std::max(0.0, v));
  return static_cast<std::uint8_t>(std::floor(v * 255.0 + 0.5));
}

Texture imageOf(int w, int h, std::initializer_list<glm::vec3> pixels) {  // rows top to bottom
  auto img = std::make_shared<Image>(w, h);
  std::size_t i = 0;
  for (glm::vec3 p : pixels) img->pixels[i++] = p;
  Texture t;
  t.kind = Texture::Kind::Image;
  t.image = img;
  return t;
}

}  // namespace

TEST(Texture, BilinearSamplingWithRepeatAndBottomLeftOrigin) {
  // 2x2: top row red, green; bottom row blue, white.
  const Texture t = imageOf(2, 2, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}});
  auto near = [](glm::vec3 a, glm::vec3 b) { return glm::length(a - b) < 1e-5f; };
  EXPECT_TRUE(near(t.sample({0.25f, 0.25f}), {0, 0, 1}));          // bottom-left texel centre
  EXPECT_TRUE(near(t.sample({0.75f, 0.75f}), {0, 1, 0}));          // top-right
  EXPECT_TRUE(near(t.sample({0.25f, 0.75f}), {1, 0, 0}));          // top-left
  EXPECT_TRUE(near(t.sample({0.5f, 0.25f}), {0.5f, 0.5f, 1.0f}));  // halfway blue -> white
  EXPECT_TRUE(near(t.sample({1.25f, -0.75f}), {0, 0, 1}));         // repeats
}

TEST(Texture, CheckerAndWaves) {
  Texture c;
  c.kind = Texture::Kind::Checker;
  c.scale = 4.0f;
  c.colorA = glm::vec3(1.0f);
  c.colorB = glm::vec3(0.0f, 0.5f, 0.0f);
  EXPECT_EQ(c.sample({0.1f, 0.1f}), glm::vec3(1.0f));
  EXPECT_EQ(c.sample({0.3f, 0.1f}), c.colorB);
  EXPECT_EQ(c.sample({0.3f, 0.3f}), glm::vec3(1.0f));
  Texture w;
  w.kind = Texture::Kind::Waves;
  w.scale = 3.0f;
  const glm::vec2 uv(0.07f, 0.21f);
  const float k = 6.2831853f * 3.0f;
  EXPECT_NEAR(w.height(uv), std::sin(k * uv.x) * std::sin(k * uv.y), 1e-6f);
  const glm::vec2 g = w.heightGradient(uv);
  EXPECT_NEAR(g.x, k * std::cos(k * uv.x) * std::sin(k * uv.y), 2e-2f);
  EXPECT_NEAR(g.y, k * std::sin(k * uv.x) * std::cos(k * uv.y), 2e-2f);
}

TEST(Texture, SphereUvAndTangentFollowMakeSphere) {
  Scene s;
  s.objects.push_back(Object::sphere(glm::vec3(0.0f), 2.0f, Material()));
  const cpu::EmbreeScene e(s);
  SurfaceHit h;
  ASSERT_TRUE(e.intersect(Ray{{10, 0, 0}, {-1, 0, 0}}, 0.0f, 100.0f, h));  // meets (2,0,0)
  EXPECT_NEAR(h.uv.x, 0.0f, 1e-6f);
  EXPECT_NEAR(h.uv.y, 0.5f, 1e-6f);
  EXPECT_NEAR(glm::length(h.tangent - glm::vec3(0, 1, 0)), 0.0f, 1e-5f);
  ASSERT_TRUE(e.intersect(Ray{{0, 10, 0}, {0, -1, 0}}, 0.0f, 100.0f, h));  // meets (0,2,0)
  EXPECT_NEAR(h.uv.x, 0.25f, 1e-6f);
  ASSERT_TRUE(
      e.intersect(Ray{{0.01f, 0, 10}, {0, 0, -1}}, 0.0f, 100.0f, h));  // near the north pole
  EXPECT_NEAR(h.uv.y, 0.5f + std::asin(std::sqrt(4.0f - 1e-4f) / 2.0f) / 3.14159265f, 1e-4f);
  // A mesh sphere's uvs agree with the exact sphere's at the same point.
  Scene m;
  m.objects.push_back(Object::meshObject(makeSphere(2.0f, 64), Material()));
  const cpu::EmbreeScene em(m);
  ASSERT_TRUE(
      em.intersect(Ray{{10, 3, 1}, glm::normalize(glm::vec3(-10, -3, -1))}, 0.0f, 100.0f, h));
  SurfaceHit he;
  ASSERT_TRUE(
      e.intersect(Ray{{10, 3, 1}, glm::normalize(glm::vec3(-10, -3, -1))}, 0.0f, 100.0f, he));
  EXPECT_NEAR(h.uv.x, he.uv.x, 2e-3f);
  EXPECT_NEAR(h.uv.y, he.uv.y, 2e-3f);
  EXPECT_GT(glm::dot(h.tangent, he.tangent), std::cos(3.14159265f / 64))  // per-facet tangent
      << h.tangent.x << " " << h.tangent.y << " " << h.tangent.z << " vs " << he.tangent.x << " "
      << he.tangent.y << " " << he.tangent.z;
}

TEST(Texture, AFlatNormalMapReproducesTheGeometricNormal) {
  Scene s;
  s.lights[0].position = glm::vec3(3.0f, -2.0f, 6.0f);
  const Material plain(glm::vec3(0.7f, 0.5f, 0.3f), 0.1f, 0.6f, 0.5f, 0.8f);
  s.objects.push_back(Object::meshObject(makePlane(4.0f, 4), plain));
  s.objects.push_back(Object::sphere(glm::vec3(0.0f, 0.0f, 1.0f), 1.0f, plain));
  const Image8 ref = to8bit(render(s, RenderOptions(120, 90)));
  Scene flat = s;
  for (Object& o : flat.objects)
    o.material.normalMap = imageOf(1, 1, {{0.5f, 0.5f, 1.0f}});  // exactly (0,0,1)
  EXPECT_EQ(to8bit(render(flat, RenderOptions(120, 90))).rgb, ref.rgb);
  // The 8-bit flat map (128,128,255) is 0.2° off: within one level almost everywhere.
  Scene png = s;
  const Texture file =
      loadImageTexture(std::string(ILLUM_SOURCE_DIR) + "/scenes/textures/flat-normal.png");
  for (Object& o : png.objects) o.material.normalMap = file;
  const Image8 p = to8bit(render(png, RenderOptions(120, 90)));
  int close = 0;
  for (std::size_t i = 0; i < p.rgb.size(); ++i) close += std::abs(p.rgb[i] - ref.rgb[i]) <= 1;
  EXPECT_GE(close, static_cast<int>(p.rgb.size() * 99 / 100));
  // A bump map of zero height (scale 0) changes nothing either.
  Scene bump = s;
  for (Object& o : bump.objects) {
    o.material.bump.kind = Texture::Kind::Waves;
    o.material.bumpScale = 0.0f;
  }
  EXPECT_EQ(to8bit(render(bump, RenderOptions(120, 90))).rgb, ref.rgb);
  bump.objects[1].material.bumpScale = 0.01f;
  EXPECT_NE(to8bit(render(bump, RenderOptions(120, 90))).rgb, ref.rgb);
}

TEST(Texture, CheckerPixelsByHand) {
  // A 2x2 plane seen from straight above, lit from straight above: each pixel is
  // (ambi + diff·N·w)·checker(uv) with uv = (x + 1, y + 1)/2.
  Scene s;
  s.camera.position = glm::vec3(0.0f, 0.0f, 5.0f);  // top view: +Y up in the picture
  s.lights[0].position = glm::vec3(0.0f, 0.0f, 4.0f);
  Material m(glm::vec3(1.0f), 0.2f, 0.6f, 0.0f, 0.5f);
  m.texture.kind = Texture::Kind::Checker;
  m.texture.scale = 4.0f;
  m.texture.colorA = glm::vec3(0.9f, 0.8f, 0.1f);
  m.texture.colorB = glm::vec3(0.1f, 0.3f, 0.9f);
  s.objects.push_back(Object::meshObject(makePlane(2.0f, 1), m));
  const int W = 81, H = 81;
  const Image8 img = to8bit(render(s, RenderOptions(W, H)));
  int checked = 0;
  for (int j = 2; j < H; j += 4)
    for (int i = 3; i < W; i += 4) {
      const Ray r = s.camera.pixelRay(i, j, W, H);
      const float t = -r.origin.z / r.direction.z;
      const glm::vec3 P = r.origin + t * r.direction;
      if (std::abs(P.x) > 0.99f || std::abs(P.y) > 0.99f) continue;
      const glm::vec2 uv((P.x + 1.0f) / 2.0f, (P.y + 1.0f) / 2.0f);
      const float fu = uv.x * 4.0f, fv = uv.y * 4.0f;
      if (std::abs(fu - std::round(fu)) < 0.05f || std::abs(fv - std::round(fv)) < 0.05f)
        continue;  // edges
      const glm::vec3 col =
          ((static_cast<int>(std::floor(fu)) + static_cast<int>(std::floor(fv))) & 1)
              ? m.texture.colorB
              : m.texture.colorA;
      const double nw = glm::normalize(s.lights[0].position - P).z;
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(img.at(i, j)[k], byteOf((0.2 + 0.6 * nw) * col[k]), 1) << i << "," << j;
      ++checked;
    }
  EXPECT_GT(checked, 60);
}

TEST(Texture, SceneKeysAndErrors) {
  const std::string dir = std::string(ILLUM_SOURCE_DIR) + "/scenes";
  const Scene s = parseScene(R"({"objects": [
    {"shape": "plane", "material": {"texture": "textures/bricks.png", "normal_map": "textures/bricks-normal.png"}},
    {"shape": "sphere", "material": {"texture": {"checker": {"scale": 3, "colors": [[1,0,0],[0,0,1]]}},
                                     "bump": {"waves": 5, "scale": 0.1}}},
    {"shape": "sphere", "material": {"color": [0.5,0.5,0.5], "bump": {"image": "textures/bricks-height.png"}}}]})",
                             "t.json", dir, fileAssets());
  EXPECT_EQ(s.objects[0].material.texture.kind, Texture::Kind::Image);
  EXPECT_EQ(s.objects[0].material.texture.image->width, 256);
  EXPECT_EQ(s.objects[0].material.color, glm::vec3(1.0f));  // textured: white unless tinted
  EXPECT_EQ(s.objects[0].material.normalMap.kind, Texture::Kind::Image);
  EXPECT_EQ(s.objects[1].material.texture.kind, Texture::Kind::Checker);
  EXPECT_EQ(s.objects[1].material.texture.colorB, glm::vec3(0, 0, 1));
  EXPECT_EQ(s.objects[1].material.bump.kind, Texture::Kind::Waves);
  EXPECT_FLOAT_EQ(s.objects[1].material.bumpScale, 0.1f);
  EXPECT_EQ(s.objects[2].material.bump.kind, Texture::Kind::Image);
  try {
    parseScene(R"({"objects": [{"shape": "plane", "material": {"texture": "nope.png"}}]})",
               "t.json", dir, fileAssets());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("t.json:1:57: cannot load texture \"nope.png\"", 0), 0u)
        << e.what();
  }
  EXPECT_THROW(
      parseScene(R"({"objects": [{"shape": "plane", "material": {"bump": {"scale": 1}}}]})"),
      InputError);
}
