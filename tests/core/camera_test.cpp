// The camera of model.md §4 and §7: defaults, spherical <-> cartesian, pixel-centre rays,
// matrices equal to gluLookAt/gluPerspective.

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "illum/camera.h"

using illum::Camera;

namespace {
void expectVec(glm::vec3 a, glm::vec3 b, float eps = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}
const float kPi = 3.14159265358979f;
}  // namespace

TEST(Camera, DefaultsOfTheCourse) {
  const Camera c;
  expectVec(c.position, glm::vec3(5.0f));
  expectVec(c.target, glm::vec3(0.0f));
  EXPECT_FLOAT_EQ(c.fovy, 40.0f);
  EXPECT_FLOAT_EQ(c.near, 1.0f);
  EXPECT_FLOAT_EQ(c.far, 100.0f);
  // θ = π/4, φ = asin(1/√3), dist = 5√3 (model.md §4).
  EXPECT_NEAR(c.theta(), kPi / 4, 1e-6f);
  EXPECT_NEAR(c.phi(), std::asin(1.0f / std::sqrt(3.0f)), 1e-6f);
  EXPECT_NEAR(c.dist(), 5.0f * std::sqrt(3.0f), 1e-5f);
  // Looking at the origin, +Z up on screen, +X... the right axis is (−1,1,0)/√2.
  glm::vec3 r, u, f;
  c.basis(r, u, f);
  expectVec(f, -glm::normalize(glm::vec3(1.0f)));
  expectVec(r, glm::normalize(glm::vec3(-1.0f, 1.0f, 0.0f)));
  EXPECT_GT(u.z, 0.0f);
  expectVec(u, glm::normalize(glm::vec3(-1.0f, -1.0f, 2.0f)));
}

TEST(Camera, SphericalGivesTheDefaultPosition) {
  const Camera c =
      Camera::spherical(kPi / 4, std::asin(1.0f / std::sqrt(3.0f)), 5.0f * std::sqrt(3.0f));
  expectVec(c.position, glm::vec3(5.0f), 1e-5f);
  expectVec(c.up, glm::vec3(0, 0, 1));
}

TEST(Camera, SphericalAboutATarget) {
  const glm::vec3 t(1.0f, 2.0f, 3.0f);
  const Camera c = Camera::spherical(0.0f, 0.0f, 4.0f, t);
  expectVec(c.position, t + glm::vec3(4.0f, 0.0f, 0.0f));
  const Camera d = Camera::spherical(kPi / 2, kPi / 6, 2.0f, t);
  expectVec(d.position, t + glm::vec3(0.0f, 2.0f * std::cos(kPi / 6), 1.0f));
}

TEST(Camera, SphericalCartesianRoundTrips) {
  for (float theta : {-3.0f, -1.0f, 0.0f, 0.5f, 2.0f, 3.1f})
    for (float phi : {-1.5f, -0.7f, 0.0f, 0.3f, 1.2f, 1.5f})
      for (float dist : {0.5f, 3.0f, 40.0f}) {
        const Camera c = Camera::spherical(theta, phi, dist, glm::vec3(0.5f, -1.0f, 2.0f));
        EXPECT_NEAR(c.theta(), theta, 1e-4f) << theta << " " << phi;
        EXPECT_NEAR(c.phi(), phi, 1e-4f);
        EXPECT_NEAR(c.dist(), dist, 1e-4f * dist);
        Camera back;
        back.target = c.target;
        back.setSpherical(c.theta(), c.phi(), c.dist());
        expectVec(back.position, c.position, 1e-4f * dist);
      }
}

TEST(Camera, PastTheZenithTheUpAxisFlips) {
  // cos φ < 0: up = -Z (model.md §4), and the angles survive the round trip.
  const Camera c = Camera::spherical(0.3f, 2.0f, 5.0f);
  EXPECT_FLOAT_EQ(c.up.z, -1.0f);
  EXPECT_NEAR(c.phi(), 2.0f, 1e-5f);
  EXPECT_NEAR(c.theta(), 0.3f, 1e-5f);
}

TEST(Camera, CentreRayOfAnOddImageIsTheViewAxis) {
  const Camera c;
  const illum::Ray r = c.pixelRay(400, 300, 801, 601);
  expectVec(r.origin, c.position);
  expectVec(r.direction, c.forward(), 1e-6f);
}

TEST(Camera, RayThroughTheTopLeftPixelCentre) {
  // Pixel (0,0) of W×H has its centre at (0.5, 0.5): NDC (-1 + 1/W, 1 - 1/H).
  Camera c;
  c.position = glm::vec3(0.0f);
  c.target = glm::vec3(0.0f, 1.0f, 0.0f);  // looking along +Y, right = +X, up = +Z
  const int W = 100, H = 50;
  const float t = std::tan(glm::radians(20.0f));
  const glm::vec3 expected =
      glm::normalize(glm::vec3((-1.0f + 1.0f / W) * t * 2.0f, 1.0f, (1.0f - 1.0f / H) * t));
  expectVec(c.pixelRay(0, 0, W, H).direction, expected, 1e-6f);
  // Bottom-right pixel mirrors it.
  const glm::vec3 br = c.pixelRay(W - 1, H - 1, W, H).direction;
  expectVec(br, glm::vec3(-expected.x, expected.y, -expected.z), 1e-6f);
}

TEST(Camera, MatricesMatchGluLookAtAndPerspective) {
  const Camera c;
  const glm::mat4 V = c.viewFromWorld();
  // The eye goes to the origin, the target onto -Z at distance 5√3.
  const glm::vec4 e = V * glm::vec4(c.position, 1.0f);
  const glm::vec4 t = V * glm::vec4(c.target, 1.0f);
  expectVec(glm::vec3(e), glm::vec3(0.0f), 1e-5f);
  expectVec(glm::vec3(t), glm::vec3(0.0f, 0.0f, -5.0f * std::sqrt(3.0f)), 1e-5f);
  const glm::mat4 P = c.clipFromView(2.0f);
  const float f = 1.0f / std::tan(glm::radians(20.0f));
  EXPECT_NEAR(P[0][0], f / 2.0f, 1e-5f);
  EXPECT_NEAR(P[1][1], f, 1e-5f);
  EXPECT_NEAR(P[2][2], -(100.0f + 1.0f) / (100.0f - 1.0f), 1e-5f);
  EXPECT_NEAR(P[3][2], -2.0f * 100.0f * 1.0f / (100.0f - 1.0f), 1e-5f);
  EXPECT_NEAR(P[2][3], -1.0f, 1e-6f);
  // A pixel's ray projects back onto that pixel's centre.
  const illum::Ray r = c.pixelRay(123, 45, 640, 480);
  float x = 0, y = 0;
  ASSERT_TRUE(c.project(r.origin + 7.0f * r.direction, 640, 480, x, y));
  EXPECT_NEAR(x, 123.5f, 1e-3f);
  EXPECT_NEAR(y, 45.5f, 1e-3f);
}

TEST(Camera, TopViewFallsBackToYUp) {
  Camera c;
  c.position = glm::vec3(0.0f, 0.0f, 5.0f);  // straight above the target, along the up hint
  glm::vec3 r, u, f;
  c.basis(r, u, f);
  expectVec(f, glm::vec3(0, 0, -1));
  expectVec(r, glm::vec3(1, 0, 0));
  expectVec(u, glm::vec3(0, 1, 0));
  float x = 0, y = 0;
  ASSERT_TRUE(c.project(glm::vec3(0.0f, 1.0f, 0.0f), 100, 100, x, y));
  EXPECT_LT(y, 50.0f);  // +Y is towards the top of the picture
}
