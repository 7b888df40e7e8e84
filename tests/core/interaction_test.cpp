// libg3x's mouse and key conventions, in numbers.

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "illum/interaction.h"
#include "illum/io/snapshot.h"

using namespace illum;

TEST(Interaction, DragOrbitsByFiveMilliradiansPerPixel) {
  Camera c;
  Orbit o = Orbit::of(c);
  const float t0 = o.theta, p0 = o.phi;
  o.drag(100.0f, 50.0f);
  EXPECT_NEAR(o.theta, t0 - 0.5f, 1e-6f);
  EXPECT_NEAR(o.phi, p0 + 0.25f, 1e-6f);
  o.apply(c);
  EXPECT_NEAR(c.theta(), t0 - 0.5f, 1e-5f);
  EXPECT_NEAR(c.dist(), 5.0f * std::sqrt(3.0f), 1e-4f);
}

TEST(Interaction, WheelScalesTheDistanceBy105PerStep) {
  Orbit o{0.0f, 0.0f, 10.0f};
  o.wheel(1);
  EXPECT_NEAR(o.dist, 10.5f, 1e-5f);
  o.wheel(-2);
  EXPECT_NEAR(o.dist, 10.0f / 1.05f, 1e-4f);
}

TEST(Interaction, PanMovesCameraAndTargetTogether) {
  Camera c;
  const glm::vec3 offset = c.position - c.target;
  panCamera(c, 10.0f, 0.0f, 600);
  EXPECT_NEAR(glm::length(c.position - c.target - offset), 0.0f, 1e-5f);
  EXPECT_GT(glm::length(c.target), 0.0f);
  // Dragging right moves the scene right: the target moves left, along −right.
  glm::vec3 r, u, f;
  c.basis(r, u, f);
  EXPECT_LT(glm::dot(c.target, r), 0.0f);
}

TEST(Interaction, LightOrbitsAboutTheOrigin) {
  PointLight l;
  const float d0 = glm::length(l.position);
  orbitLight(l, 40.0f, -30.0f);
  EXPECT_NEAR(glm::length(l.position), d0, 1e-4f);
  EXPECT_NEAR(std::atan2(l.position.y, l.position.x), 3.14159265f / 4 + 0.2f, 1e-5f);
  wheelLight(l, 1);
  EXPECT_NEAR(glm::length(l.position), d0 * 1.05f, 1e-4f);
}

TEST(Interaction, SnapshotNamesFollowLibg3x) {
  const std::string n = snapshotName("demo", "png");
  EXPECT_TRUE(std::regex_match(n, std::regex(R"(demo-\d{6}-\d{4}\.00\.png)"))) << n;
}
