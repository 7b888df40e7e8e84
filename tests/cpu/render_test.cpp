// Whole images against closed-form pixels: the centre of a sphere seen and lit from the
// same point, the silhouette of a sphere of known projected radius, clipping planes.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "illum/cpu/render.h"
#include "illum/error.h"
#include "illum/primitives.h"

using namespace illum;

namespace {

std::uint8_t byteOf(double v) {  // an independent 8-bit conversion: clamp, round half up
  v = std::min(1.0, std::max(0.0, v));
  return static_cast<std::uint8_t>(std::floor(v * 255.0 + 0.5));
}

Scene oneSphere(const Material& m, Model model = Model::Course) {
  Scene s;
  s.model = model;
  s.objects.push_back(Object::sphere(glm::vec3(0.0f), 1.0f, m));
  return s;
}

RenderOptions size(int w, int h) {
  RenderOptions o;
  o.width = w;
  o.height = h;
  return o;
}

}  // namespace

TEST(Render, CentreOfASphereSeenAndLitFromTheSamePoint) {
  // At the centre pixel of an odd-sized image the ray hits P = (1,1,1)/√3 with N = w = v:
  // course colour = ambi·col + diff·col + spec·shine·Col^L (model.md §2).
  const Material m(glm::vec3(0.6f, 0.3f, 0.15f), 0.1f, 0.5f, 0.45f, 0.8f, 0.0f);
  const Image8 img = to8bit(render(oneSphere(m), size(201, 151)));
  const std::uint8_t* p = img.at(100, 75);
  for (int k = 0; k < 3; ++k) {
    const double col = m.color[k];
    EXPECT_EQ(p[k], byteOf(0.1 * col + 0.5 * col + 0.45 * 0.8)) << "channel " << k;
  }
}

TEST(Render, CentreOfASphereWithTheOpenGlModel) {
  // opengl: 0.2·ambi·col + La·ambi·col + diff·col + spec·col·(N·H)^(128 shine), N·H = 1.
  const Material m(glm::vec3(0.6f, 0.3f, 0.15f), 0.1f, 0.5f, 0.3f, 0.5f, 0.0f);
  const Image8 img = to8bit(render(oneSphere(m, Model::OpenGL), size(201, 151)));
  const std::uint8_t* p = img.at(100, 75);
  for (int k = 0; k < 3; ++k) {
    const double col = m.color[k];
    EXPECT_EQ(p[k], byteOf(1.2 * 0.1 * col + 0.5 * col + 0.3 * col)) << "channel " << k;
  }
}

TEST(Render, ComponentMaskAtTheCentre) {
  const Material m(glm::vec3(0.6f, 0.3f, 0.15f), 0.1f, 0.5f, 0.45f, 0.8f, 0.0f);
  RenderOptions o = size(201, 151);
  o.components = Specular;
  const Image8 spec = to8bit(render(oneSphere(m), o));
  for (int k = 0; k < 3; ++k) EXPECT_EQ(spec.at(100, 75)[k], byteOf(0.45 * 0.8));
  o.components = Ambient;
  const Image8 amb = to8bit(render(oneSphere(m), o));
  // Ambient alone is flat: the same value at the centre and near the rim.
  EXPECT_EQ(amb.at(100, 75)[0], byteOf(0.1 * 0.6));
  EXPECT_EQ(amb.at(100, 75 + 15)[0], byteOf(0.1 * 0.6));
}

TEST(Render, OffCentrePixelMatchesTheFormulaEvaluatedByHand) {
  // A pixel away from the centre: intersect by hand in double precision and apply model.md §2.
  const Material m(glm::vec3(0.2f, 0.7f, 0.4f), 0.1f, 0.6f, 0.5f, 0.5f, 0.0f);
  Scene s = oneSphere(m);
  s.lights[0].position = glm::vec3(4.0f, -2.0f, 6.0f);
  const int W = 160, H = 120, i = 88, j = 52;
  const Image8 img = to8bit(render(s, size(W, H)));
  const Ray ray = s.camera.pixelRay(i, j, W, H);
  const glm::dvec3 o(ray.origin), d(ray.direction);
  const double b = glm::dot(o, d), c = glm::dot(o, o) - 1.0;
  ASSERT_GT(b * b - c, 0.0);
  const double t = -b - std::sqrt(b * b - c);
  const glm::dvec3 P = o + t * d, N = glm::normalize(P);
  const glm::dvec3 w = glm::normalize(glm::dvec3(s.lights[0].position) - P);
  const glm::dvec3 v = -d;
  const double nw = glm::dot(N, w);
  const glm::dvec3 wr = 2.0 * nw * N - w;
  const double rv = std::max(0.0, glm::dot(v, wr));
  for (int k = 0; k < 3; ++k) {
    const double col = m.color[k];
    const double expected =
        0.1 * col + (nw > 0 ? 0.6 * nw * col + 0.5 * 0.5 * std::pow(rv, 2.0) : 0.0);
    EXPECT_NEAR(img.at(i, j)[k], byteOf(expected), 1) << "channel " << k;
  }
}

TEST(Render, SilhouetteOfASphereOfKnownProjectedRadius) {
  // A sphere of radius R at distance D on the view axis projects to a disc of radius
  // tan(asin(R/D)) / tan(fovy/2) · H/2 pixels about the image centre.
  Material m;
  m.color = glm::vec3(1.0f);
  m.ambi = 1.0f;
  Scene s = oneSphere(m);
  const int W = 320, H = 240;
  const double D = 5.0 * std::sqrt(3.0), R = 1.0;
  const double r = std::tan(std::asin(R / D)) / std::tan(glm::radians(20.0)) * H / 2.0;
  const Image8 img = to8bit(render(s, size(W, H)));
  int checked = 0;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const double dx = i + 0.5 - W / 2.0, dy = j + 0.5 - H / 2.0;
      const double rho = std::sqrt(dx * dx + dy * dy);
      if (std::abs(rho - r) < 0.75) continue;  // pixels the edge passes through
      const bool inside = rho < r;
      EXPECT_EQ(img.at(i, j)[0] > 0, inside) << i << "," << j << " rho " << rho << " r " << r;
      ++checked;
    }
  EXPECT_GT(checked, W * H * 9 / 10);
}

TEST(Render, BackgroundWhereNothingIsHit) {
  Scene s;
  s.background = glm::vec3(0.25f, 0.5f, 1.0f);
  const Image8 img = to8bit(render(s, size(8, 6)));
  EXPECT_EQ(img.at(3, 2)[0], byteOf(0.25));
  EXPECT_EQ(img.at(3, 2)[1], byteOf(0.5));
  EXPECT_EQ(img.at(3, 2)[2], 255);
}

TEST(Render, NearAndFarPlanesClipByDepth) {
  Material m;
  m.ambi = 1.0f;
  Scene s = oneSphere(m);
  s.camera.near = 9.0f;  // beyond the whole sphere (its far side is at depth 5√3 + 1 < 9.7)
  Image8 img = to8bit(render(s, size(41, 31)));
  // Centre ray: front face at 5√3-1 ≈ 7.66 is clipped, back face at ≈ 9.66 is seen
  // (from inside, the flipped normal faces the viewer).
  EXPECT_GT(img.at(20, 15)[0], 0);
  s.camera.near = 1.0f;
  s.camera.far = 7.0f;  // in front of the whole sphere
  img = to8bit(render(s, size(41, 31)));
  EXPECT_EQ(img.at(20, 15)[0], 0);
}

TEST(Render, SmoothMeshSphereApproachesTheExactSphere) {
  // A finely tessellated sphere with interpolated normals is within a few levels of the
  // exact sphere wherever both are hit.
  const Material m(glm::vec3(0.8f, 0.4f, 0.2f), 0.1f, 0.5f, 0.5f, 0.5f, 0.0f);
  Scene exact = oneSphere(m), mesh;
  mesh.objects.push_back(Object::meshObject(makeSphere(1.0f, 256), m));
  const Image8 a = to8bit(render(exact, size(160, 120)));
  const Image8 b = to8bit(render(mesh, size(160, 120)));
  int close = 0, total = 0;
  for (int j = 0; j < 120; ++j)
    for (int i = 0; i < 160; ++i) {
      if (a.at(i, j)[0] == 0 || b.at(i, j)[0] == 0) continue;
      ++total;
      int d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(a.at(i, j)[k] - b.at(i, j)[k]));
      close += d <= 2;
    }
  ASSERT_GT(total, 1000);
  EXPECT_GT(close, total * 99 / 100);
}

TEST(Render, SeveralLightsAddUp) {
  const Material m(glm::vec3(0.5f), 0.0f, 0.4f, 0.0f, 0.5f, 0.0f);
  Scene one = oneSphere(m), two = oneSphere(m);
  two.lights.push_back(two.lights[0]);  // a second light at the same place doubles diffuse
  const Image a = render(one, size(51, 41));
  const Image b = render(two, size(51, 41));
  EXPECT_NEAR(b.at(25, 20).x, 2.0f * a.at(25, 20).x, 1e-5f);
  EXPECT_NEAR(a.at(25, 20).x, 0.4f * 0.5f, 1e-4f);
}

TEST(Render, OneSampleIsUnclampedSeveralAreTheMeanOfClampedSamples) {
  // No light: every point of the sphere has the ambient colour ambient·ambi·color =
  // (4, 1, 0.25)·0.5·1 = (2, 0.5, 0.125), a value above 1 in red (model.md §2).
  Material m(glm::vec3(1.0f), 0.5f, 0.5f, 0.5f, 0.5f);
  Scene s = oneSphere(m);
  s.lights.clear();
  s.ambient = glm::vec3(4.0f, 1.0f, 0.25f);
  const glm::vec3 raw(2.0f, 0.5f, 0.125f), clamped(1.0f, 0.5f, 0.125f);
  // One sample, through the pixel centre: the value itself, unclamped (render.h).
  const Image one = render(s, size(41, 31));
  EXPECT_EQ(one.at(20, 15), raw);
  // Four samples: each is clamped to [0,1] first, then the four are averaged, so a pixel is
  // k/4 of the clamped colour where k of its samples meet the sphere (the background is
  // black); averaging the raw values would give k/4 of (2, 0.5, 0.125) instead.
  RenderOptions four = size(41, 31);
  four.samples = 4;
  const Image img = render(s, four);
  EXPECT_EQ(img.at(20, 15), clamped);  // inside the silhouette: all four samples hit
  int partial = 0;
  for (const glm::vec3& p : img.pixels) {
    const float k = p.z / clamped.z * 4.0f;  // hits, from the blue channel (never clamped)
    EXPECT_NEAR(k, std::round(k), 1e-4f);
    EXPECT_NEAR(p.x, std::round(k) / 4.0f * clamped.x, 1e-6f);
    EXPECT_NEAR(p.y, std::round(k) / 4.0f * clamped.y, 1e-6f);
    partial += std::round(k) > 0.0f && std::round(k) < 4.0f;
  }
  EXPECT_GT(partial, 10) << "the silhouette has pixels some samples miss";
}

TEST(Render, CancelledIsPolledFromWorkersAndStopsTheRender) {
  // RenderOptions::cancelled is called by the worker threads at once: an atomic counter.
  std::atomic<int> polls{0};
  RenderOptions o = size(256, 256);  // 256 tiles
  o.cancelled = [&polls] { return polls.fetch_add(1, std::memory_order_relaxed) >= 20; };
  EXPECT_THROW(render(oneSphere(Material()), o), Interrupted);
  EXPECT_GE(polls.load(), 21);
  EXPECT_LT(polls.load(), 256) << "workers stop polling once one saw the request";
  o.cancelled = [] { return false; };
  EXPECT_NO_THROW(render(oneSphere(Material()), o));
}
