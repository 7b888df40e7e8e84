// The course's figures: the shine figure's scene, the decomposition's panels.

#include <gtest/gtest.h>

#include "illum/cpu/figures.h"

using namespace illum;

TEST(Figures, ShineFigureSceneIsTheSourcesFigure) {
  const Scene s = shineFigureScene();
  ASSERT_EQ(s.objects.size(), 4u);
  const float shines[4] = {0.2f, 0.5f, 0.8f, 0.99f};
  for (int k = 0; k < 4; ++k) {
    const Material& m = s.objects[k].material;
    EXPECT_EQ(s.objects[k].kind, Object::Kind::Sphere);
    EXPECT_FLOAT_EQ(m.diff, 0.5f);
    EXPECT_FLOAT_EQ(m.spec, 0.5f);
    EXPECT_FLOAT_EQ(m.shine, shines[k]);
  }
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].position, glm::vec3(5.0f));
  EXPECT_EQ(s.camera.position, glm::vec3(5.0f));
  // Left to right on screen, in increasing shine.
  float prev = -1.0f;
  for (int k = 0; k < 4; ++k) {
    float x = 0, y = 0;
    ASSERT_TRUE(s.camera.project(glm::vec3(s.objects[k].worldFromObject[3]), 1600, 600, x, y));
    EXPECT_GT(x, prev);
    EXPECT_NEAR(y, 300.0f, 1.0f);
    prev = x;
  }
}

TEST(Figures, DecompositionPanelsAreTheMaskedRenders) {
  Scene s;
  s.objects.push_back(Object::sphere(glm::vec3(0.0f), 1.0f, Material()));
  RenderOptions o(60, 80);
  const Image dec = decomposition(s, o);
  ASSERT_EQ(dec.width, 240);
  ASSERT_EQ(dec.height, 80);
  const int masks[4] = {Ambient, Diffuse, Specular, AllComponents};
  for (int k = 0; k < 4; ++k) {
    RenderOptions m = o;
    m.components = masks[k];
    const Image ref = render(s, m);
    // Compare the upper half (the label sits at the bottom of each panel).
    for (int j = 0; j < 40; ++j)
      for (int i = 1; i < 60; ++i)
        ASSERT_EQ(dec.at(k * 60 + i, j), ref.at(i, j)) << "panel " << k << " at " << i << "," << j;
  }
}
