// The CPU renderer never aborts, whatever a program (not the scene reader, which refuses
// them) puts in a Scene: rays Embree would assert on become misses, boxes never vanish, and a
// ray tree that doubles at every level stops at kMaxSecondaryRays per sample.

#include <gtest/gtest.h>

#include <cmath>

#include "illum/cpu/render.h"
#include "illum/scene_file.h"

using namespace illum;

TEST(RobustRender, ACameraBeyondEmbreesRangeSeesTheBackground) {
  Scene s;
  s.background = glm::vec3(0.25f, 0.5f, 0.75f);
  s.objects.push_back(Object::sphere({0, 0, 0}, 1.0f, Material()));
  s.camera.position = glm::vec3(1e19f, 0.0f, 0.0f);  // Embree asserts beyond 1.8e18
  const Image img = render(s, RenderOptions(16, 12));
  for (const glm::vec3& p : img.pixels) ASSERT_EQ(p, s.background);
}

TEST(RobustRender, VanishingSpheresDoNotStopTheBuild) {
  Scene s;
  s.objects.push_back(Object::sphere({0, 0, 0}, 1e-30f, Material()));
  s.objects.push_back(Object::sphere({0, 0, 0}, 1e-30f, Material()));
  s.objects.push_back(Object::sphere({1, 0, 0}, 0.5f, Material({0, 1, 0}, 1.0f, 0.0f, 0.0f, 0.0f)));
  const Image img = render(s, RenderOptions(64, 48));
  // The visible sphere is still drawn: ambient 1 x green at its pixels.
  int green = 0;
  for (const glm::vec3& p : img.pixels) green += p == glm::vec3(0, 1, 0);
  EXPECT_GT(green, 10);
}

TEST(RobustRender, ADeepDoublingRayTreeEnds) {
  // Two glass slabs facing each other, reflecting and refracting, depth 1000: 2^1000 rays
  // without the budget.
  const Scene s = parseScene(R"({"raytrace": {"depth": 1000},
    "camera": {"position": [0, -0.5, 0.2], "target": [0, 1, 0]},
    "objects": [
      {"shape": "cube", "center": [0, 1, 0], "transform": {"scale": [4, 0.1, 4]},
       "material": {"reflection": 0.5, "transparency": 0.5, "ior": 1.5}},
      {"shape": "cube", "center": [0, -1, 0], "transform": {"scale": [4, 0.1, 4]},
       "material": {"reflection": 0.5, "transparency": 0.5, "ior": 1.5}}]})");
  const Image img = render(s, RenderOptions(8, 6));
  for (const glm::vec3& p : img.pixels)
    for (int c = 0; c < 3; ++c) ASSERT_TRUE(std::isfinite(p[c]));
}
