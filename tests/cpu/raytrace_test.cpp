// The ray tracer in closed form: shadows keep the ambient term only, a perfect mirror shows
// the background, a slab of glass keeps rays parallel, total internal reflection, and rays
// leaving a surface never meet it again, at grazing angles and at every scale.

#include <gtest/gtest.h>

#include <cmath>
#include <glm/trigonometric.hpp>
#include <random>

#include "cpu/embree_scene.h"
#include "illum/cpu/render.h"
#include "illum/optics.h"
#include "illum/primitives.h"
#include "illum/transform.h"

using namespace illum;

namespace {

std::uint8_t byteOf(double v) {
  v = std::min(1.0, std::max(0.0, v));
  return static_cast<std::uint8_t>(std::floor(v * 255.0 + 0.5));
}

// A ground plane z = 0, a sphere above the origin, a light straight above both; the camera
// looks at the origin, which lies in the sphere's shadow.
Scene shadowScene(Model model) {
  Scene s;
  s.model = model;
  s.camera.position = glm::vec3(3.0f, 0.0f, 2.0f);
  s.lights[0].position = glm::vec3(0.0f, 0.0f, 5.0f);
  s.raytrace.shadows = true;
  s.objects.push_back(Object::meshObject(
      makePlane(10.0f, 1), Material(glm::vec3(0.8f, 0.6f, 0.4f), 0.2f, 0.7f, 0.3f, 0.5f)));
  s.objects.push_back(Object::sphere(glm::vec3(0.0f, 0.0f, 1.0f), 0.5f, Material()));
  return s;
}

}  // namespace

TEST(Raytrace, APointInShadowKeepsOnlyTheAmbientTerm) {
  for (Model model : {Model::Course, Model::OpenGL}) {
    const Scene s = shadowScene(model);
    const Image8 img = to8bit(render(s, RenderOptions(41, 31)));
    const std::uint8_t* p = img.at(20, 15);  // the centre ray meets the origin, in shadow
    const glm::vec3 col(0.8f, 0.6f, 0.4f);
    for (int k = 0; k < 3; ++k) {
      // course: ambi·col; opengl: 0.2·ambi·col + La·ambi·col (the light's ambient stays).
      const double expected = (model == Model::Course ? 1.0 : 1.2) * 0.2 * col[k];
      EXPECT_EQ(p[k], byteOf(expected)) << modelName(model) << " channel " << k;
    }
    // Without shadows the same point is lit: N·w = 1 there.
    Scene lit = s;
    lit.raytrace.shadows = false;
    EXPECT_GT(to8bit(render(lit, RenderOptions(41, 31))).at(20, 15)[0], p[0] + 100);
  }
}

TEST(Raytrace, APerfectMirrorFacingTheBackgroundShowsTheBackground) {
  Scene s;
  s.background = glm::vec3(0.2f, 0.4f, 0.6f);
  Material mirror(glm::vec3(1.0f), 0.0f, 0.0f, 0.0f, 0.5f);
  mirror.reflection = 1.0f;
  s.objects.push_back(Object::sphere(glm::vec3(0.0f), 1.0f, mirror));
  const Image8 img = to8bit(render(s, RenderOptions(64, 48)));
  for (std::size_t i = 0; i < img.rgb.size(); i += 3) {
    ASSERT_EQ(img.rgb[i], byteOf(0.2));
    ASSERT_EQ(img.rgb[i + 1], byteOf(0.4));
    ASSERT_EQ(img.rgb[i + 2], byteOf(0.6));
  }
}

TEST(Raytrace, GlassSlabKeepsARayParallelToItself) {
  // Optics alone: in through one face, out through the parallel one.
  const glm::vec3 n(0.0f, 0.0f, 1.0f);
  for (float deg : {0.0f, 15.0f, 40.0f, 70.0f, 85.0f}) {
    const float a = glm::radians(deg);
    const glm::vec3 d(std::sin(a), 0.0f, -std::cos(a));
    glm::vec3 inside, out;
    ASSERT_TRUE(refractDirection(d, n, 1.0f / 1.5f, inside));
    ASSERT_TRUE(refractDirection(inside, n, 1.5f, out));  // the lower face, normal facing up
    EXPECT_NEAR(glm::length(out - d), 0.0f, 1e-5f) << deg;
    EXPECT_NEAR(std::sin(std::acos(-inside.z)), std::sin(a) / 1.5f, 1e-5f);  // Snell
  }
  // The same through real geometry: a slab 0.2 thick, hit, refracted, left, hit, refracted.
  Scene s;
  Object slab = Object::meshObject(makeCube(1.0f, 1), Material());
  slab.worldFromObject = scaling(glm::vec3(10.0f, 10.0f, 0.2f));
  s.objects.push_back(slab);
  const cpu::EmbreeScene embree(s);
  const glm::vec3 d = glm::normalize(glm::vec3(0.6f, 0.1f, -1.0f));
  Ray ray{glm::vec3(0.0f, 0.0f, 3.0f), d};
  SurfaceHit h1, h2;
  ASSERT_TRUE(embree.intersect(ray, 0.0f, 100.0f, h1));
  glm::vec3 t1, t2;
  ASSERT_TRUE(refractDirection(d, h1.geometricNormal, 1.0f / 1.5f, t1));
  ASSERT_TRUE(embree.intersect(Ray{leaveSurface(h1.position, h1.geometricNormal, t1), t1}, 0.0f,
                               100.0f, h2));
  EXPECT_NEAR(h2.position.z, -0.1f, 1e-5f);  // the lower face, not the upper one again
  ASSERT_TRUE(refractDirection(t1, -h2.geometricNormal, 1.5f, t2));
  EXPECT_NEAR(glm::length(t2 - d), 0.0f, 1e-5f);
}

TEST(Raytrace, TotalInternalReflectionBeyondTheCriticalAngle) {
  const glm::vec3 n(0.0f, 0.0f, 1.0f);  // leaving glass (1.5) into air, normal facing the ray
  const float critical = std::asin(1.0f / 1.5f);
  glm::vec3 t;
  for (float a : {critical - 0.01f, critical - 0.2f}) {
    const glm::vec3 d(std::sin(a), 0.0f, -std::cos(a));
    EXPECT_TRUE(refractDirection(d, n, 1.5f, t)) << a;
  }
  for (float a : {critical + 0.01f, critical + 0.3f}) {
    const glm::vec3 d(std::sin(a), 0.0f, -std::cos(a));
    EXPECT_FALSE(refractDirection(d, n, 1.5f, t)) << a;
    EXPECT_FLOAT_EQ(schlick(d, n, 1.5f, 1.0f), 1.0f);
  }
  // Schlick at normal incidence: R0 = ((1 − 1.5)/(1 + 1.5))² = 0.04.
  EXPECT_NEAR(schlick(glm::vec3(0, 0, -1), n, 1.0f, 1.5f), 0.04f, 1e-6f);
}

TEST(Raytrace, WithTheEffectsOffTheImageIsTheFirstRenderersImage) {
  Scene s = shadowScene(Model::Course);
  s.raytrace.shadows = false;
  const Image8 plain = to8bit(render(s, RenderOptions(80, 60)));
  // Shadows on but nothing between the lights and the surfaces: the same picture.
  Scene open = s;
  open.objects.pop_back();
  Scene openShadows = open;
  openShadows.raytrace.shadows = true;
  EXPECT_EQ(to8bit(render(open, RenderOptions(80, 60))).rgb,
            to8bit(render(openShadows, RenderOptions(80, 60))).rgb);
  // A mirror at depth 0 is its local colour only.
  Scene mirror = s;
  mirror.objects[1].material.reflection = 0.7f;
  mirror.raytrace.depth = 0;
  EXPECT_EQ(to8bit(render(mirror, RenderOptions(80, 60))).rgb, plain.rgb);
  // One sample per pixel, through the centre, is the default.
  RenderOptions one(80, 60);
  one.samples = 1;
  EXPECT_EQ(to8bit(render(s, one)).rgb, plain.rgb);
}

TEST(Raytrace, RaysLeavingASphereNeverMeetItAgainAtAnyScale) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (float scale : {1e-3f, 1.0f, 1e4f}) {
    Scene s;
    const glm::vec3 c = scale * glm::vec3(3.0f, -2.0f, 1.0f);
    s.objects.push_back(Object::sphere(c, scale, Material()));
    const cpu::EmbreeScene embree(s);
    int grazing = 0;
    for (int k = 0; k < 2000; ++k) {
      // A point seen by a ray from outside, then a new direction leaving it outwards, often
      // almost tangent to the surface.
      const glm::vec3 target = c + scale * glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
      const glm::vec3 from =
          c + 5.0f * scale *
                  glm::normalize(target - c + 0.3f * scale * glm::vec3(u(rng), u(rng), u(rng)));
      SurfaceHit h;
      if (!embree.intersect(Ray{from, glm::normalize(target - from)}, 0.0f, 1e30f, h)) continue;
      glm::vec3 tangent =
          glm::normalize(glm::cross(h.geometricNormal, glm::vec3(u(rng), u(rng), u(rng))));
      const float lift = k % 2 ? 1e-4f : 0.3f * (u(rng) + 1.0f);
      const glm::vec3 out = glm::normalize(tangent + lift * h.geometricNormal);
      grazing += lift < 1e-3f;
      SurfaceHit again;
      EXPECT_FALSE(embree.intersect(Ray{leaveSurface(h.position, h.geometricNormal, out), out},
                                    0.0f, 1e30f, again))
          << "scale " << scale << " sample " << k;
      // Into the sphere: the next hit is the far side, not the same point.
      const glm::vec3 in = -h.geometricNormal;
      ASSERT_TRUE(embree.intersect(Ray{leaveSurface(h.position, h.geometricNormal, in), in}, 0.0f,
                                   1e30f, again));
      EXPECT_NEAR(again.t, 2.0f * scale, 1e-3f * scale);
    }
    EXPECT_GT(grazing, 500);
  }
}

TEST(Raytrace, RaysLeavingATriangleNeverMeetItAgain) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (float scale : {1e-3f, 1.0f, 1e4f}) {
    Scene s;
    Object plane = Object::meshObject(makePlane(2.0f, 8), Material());
    plane.worldFromObject = translation(glm::vec3(scale * 5.0f, 0.0f, scale)) *
                            rotation(17.0f, glm::vec3(1, 2, 3)) * scaling(glm::vec3(scale));
    s.objects.push_back(plane);
    const cpu::EmbreeScene embree(s);
    const glm::vec3 n = glm::normalize(glm::mat3(plane.worldFromObject) * glm::vec3(0, 0, 1));
    const glm::vec3 centre(plane.worldFromObject[3]);
    for (int k = 0; k < 2000; ++k) {
      const glm::vec3 p0 =
          glm::vec3(plane.worldFromObject *
                    glm::vec4(1.8f * u(rng) - 0.9f, 1.8f * u(rng) - 0.9f, 0.0f, 1.0f));
      const glm::vec3 from =
          p0 + scale * (n + 0.5f * glm::vec3(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f));
      SurfaceHit h;
      if (!embree.intersect(Ray{from, glm::normalize(p0 - from)}, 0.0f, 1e30f, h)) continue;
      // Leave almost in the plane, on the side the ray came from.
      const glm::vec3 along =
          glm::normalize(glm::cross(n, glm::vec3(u(rng), u(rng), u(rng)) - 0.5f));
      const float side = glm::dot(from - centre, n) > 0.0f ? 1.0f : -1.0f;
      const glm::vec3 out = glm::normalize(along + side * 1e-4f * n);
      SurfaceHit again;
      EXPECT_FALSE(embree.intersect(Ray{leaveSurface(h.position, h.geometricNormal, out), out},
                                    0.0f, 1e30f, again))
          << "scale " << scale << " sample " << k;
    }
  }
}

TEST(Raytrace, FacingMirrorsAtDepthZeroAndAtLargeDepth) {
  Scene s;
  s.camera.position = glm::vec3(0.0f, -0.5f, 0.3f);
  s.camera.target = glm::vec3(0.0f, 3.0f, 0.0f);
  Material m(glm::vec3(0.5f, 0.7f, 0.9f), 0.1f, 0.4f, 0.3f, 0.6f);
  m.reflection = 0.9f;
  for (float y : {-1.0f, 3.0f}) {  // two parallel mirrors facing each other
    Object wall = Object::meshObject(makePlane(20.0f, 1), m);
    wall.worldFromObject =
        translation(glm::vec3(0.0f, y, 0.0f)) * rotation(90.0f, glm::vec3(1, 0, 0));
    s.objects.push_back(wall);
  }
  s.lights[0].position = glm::vec3(0.0f, 1.0f, 2.0f);
  for (int depth : {0, 1, 5, 200}) {
    s.raytrace.depth = depth;
    const Image img = render(s, RenderOptions(32, 24));
    for (const glm::vec3& c : img.pixels)
      ASSERT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z));
  }
}

TEST(Raytrace, SoftShadowsAndSupersamplingAreDeterministic) {
  Scene s = shadowScene(Model::Course);
  s.lights[0].radius = 1.5f;
  s.lights[0].samples = 16;
  const Image a = render(s, RenderOptions(60, 45));
  const Image b = render(s, RenderOptions(60, 45));
  EXPECT_EQ(to8bit(a).rgb, to8bit(b).rgb);
  // A penumbra: some pixels between full shadow and full light.
  Scene hard = s;
  hard.lights[0].radius = 0.0f;
  const Image h = render(hard, RenderOptions(60, 45));
  int differ = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    differ += std::abs(a.pixels[i].x - h.pixels[i].x) > 0.02f;
  EXPECT_GT(differ, 20);
  RenderOptions ss(60, 45);
  ss.samples = 9;
  EXPECT_EQ(to8bit(render(s, ss)).rgb, to8bit(render(s, ss)).rgb);
  Scene seeded = s;
  seeded.raytrace.seed = 99;
  EXPECT_NE(to8bit(render(seeded, ss)).rgb, to8bit(render(s, ss)).rgb);
}

TEST(Raytrace, HugeAndTinyScenesGiveTheSamePicture) {
  // The same scene with shadows and mirrors, scaled by 1e-3 and 1e4 (camera, lights, objects,
  // near and far): offsets that scale with the scene keep the picture the same.
  auto scaled = [](float k) {
    Scene s = shadowScene(Model::Course);
    s.objects[1].material.reflection = 0.5f;
    s.objects[0].material.reflection = 0.3f;
    s.camera.position *= k;
    s.camera.near *= k;
    s.camera.far *= k;
    s.lights[0].position *= k;
    for (Object& o : s.objects) o.worldFromObject = scaling(glm::vec3(k)) * o.worldFromObject;
    return to8bit(render(s, RenderOptions(96, 72)));
  };
  const Image8 unit = scaled(1.0f);
  for (float k : {1e-3f, 1e4f}) {
    const Image8 img = scaled(k);
    int close = 0;
    for (std::size_t i = 0; i < img.rgb.size(); i += 3) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(img.rgb[i + c] - unit.rgb[i + c]));
      close += d <= 2;
    }
    EXPECT_GE(close, static_cast<int>(img.rgb.size() / 3 * 995 / 1000)) << "scale " << k;
  }
}
