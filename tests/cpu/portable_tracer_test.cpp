// The tracer on the portable BVH (illum/portable_render.h, what the web page ray-traces with)
// against the CPU renderer on Embree (illum::render): the same 8-bit pixels on every scene of
// scenes/, a few of bench/scenes/, and hostile ones (degenerate triangles, grazing rays, a
// camera inside a sphere, mirrored and non-uniform transforms, soft shadows, supersampling).
//
// Tolerance: at least 99.9 % of the pixels identical, and at least 99.98 % within 1/255 in
// every channel. Measured here at 200x150: every picture identical but one pixel (by 1/255)
// of the degenerate mesh; at 800x600, 0 to 18 pixels of 480 000 differ a scene. Why a pixel
// may differ at all: the two backends meet triangles with different arithmetic (Embree's
// watertight test in float, the portable one Möller–Trumbore in double; spheres go through
// the same double-precision code in both). So a hit's barycentrics, hence its point and
// normal, may differ in the last bit of a float, and a colour within that of a rounding
// boundary rounds the other way (1/255); and a ray that passes within float rounding (~1e-7
// relative) of a mesh's outer edge may hit in one and miss in the other, so one sample of a
// pixel on a silhouette, or seen through a mirror, changes (rare: 3 to 7 pixels beyond 1/255
// in 30 renders of 200x150 at 4 samples with other seeds; none at the default seed).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "illum/cpu/render.h"
#include "illum/io/scene_files.h"
#include "illum/portable_render.h"
#include "illum/primitives.h"
#include "illum/transform.h"

namespace illum {
namespace {

constexpr int kWidth = 200, kHeight = 150;

struct Agreement {
  std::size_t pixels = 0, identical = 0, beyondOne = 0, differentFromBackground = 0;
  int maxDiff = 0;  // in 1/255, over the channels
  int worstX = -1, worstY = -1;
  double identicalShare() const { return pixels ? double(identical) / double(pixels) : 0.0; }
};

Agreement compare(const Image8& a, const Image8& b, glm::vec3 background) {
  Agreement r;
  if (a.width != b.width || a.height != b.height) return r;
  const std::uint8_t bg[3] = {toByte(background.r), toByte(background.g), toByte(background.b)};
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const std::uint8_t *p = a.at(x, y), *q = b.at(x, y);
      int d = 0;
      bool isBackground = true;
      for (int k = 0; k < 3; ++k) {
        d = std::max(d, std::abs(int(p[k]) - int(q[k])));
        isBackground = isBackground && p[k] == bg[k];
      }
      ++r.pixels;
      if (d == 0) ++r.identical;
      if (d > 1) ++r.beyondOne;
      if (!isBackground) ++r.differentFromBackground;
      if (d > r.maxDiff) r.maxDiff = d, r.worstX = x, r.worstY = y;
    }
  return r;
}

RenderOptions options(int samples = 0) {
  RenderOptions o(kWidth, kHeight);
  if (samples > 0) o.samples = samples;
  return o;
}

void expectSamePicture(const Scene& s, const RenderOptions& o, const std::string& name) {
  const Image8 embree = to8bit(render(s, o));
  const Image8 portable = to8bit(renderPortable(s, o));
  const Agreement a = compare(embree, portable, s.background);
  std::printf("%-30s %zu of %zu pixels differ, by %d/255 at most; %4.1f %% not background\n",
              name.c_str(), a.pixels - a.identical, a.pixels, a.maxDiff,
              100.0 * a.differentFromBackground / a.pixels);
  EXPECT_EQ(a.pixels, std::size_t(kWidth) * kHeight) << name;
  // The scene must show something, or agreeing would prove nothing.
  EXPECT_GE(a.differentFromBackground, a.pixels / 20) << name;
  EXPECT_GE(a.identicalShare(), 0.999) << name;
  EXPECT_LE(a.beyondOne, a.pixels / 5000)
      << name << ": worst pixel " << a.worstX << "," << a.worstY << " by " << a.maxDiff << "/255";
}

std::vector<std::string> sceneFiles() {
  std::vector<std::string> files;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(ILLUM_SOURCE_DIR) + "/scenes"))
    if (e.path().extension() == ".json") files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

Material plain(glm::vec3 c, float reflection = 0.0f) {
  Material m(c, 0.1f, 0.6f, 0.5f, 0.8f, 0.0f);
  m.reflection = reflection;
  return m;
}

TEST(PortableTracer, MatchesEmbreeOnEverySceneFile) {
  const std::vector<std::string> files = sceneFiles();
  ASSERT_GE(files.size(), 7u);
  for (const std::string& f : files) {
    const Scene s = loadScene(std::string(ILLUM_SOURCE_DIR) + "/scenes/" + f);
    expectSamePicture(s, options(), f);
    if (s.raytrace.shadows) expectSamePicture(s, options(4), f + " --spp 4");
  }
}

TEST(PortableTracer, MatchesEmbreeOnBenchScenes) {
  for (const char* f : {"rt_spheres.json", "shine.json", "mesh100k.json"}) {
    const std::string path = std::string(ILLUM_SOURCE_DIR) + "/bench/scenes/" + f;
    if (!std::filesystem::exists(path)) continue;
    expectSamePicture(loadScene(path), options(), f);
  }
}

// A mesh of good and degenerate triangles: duplicated vertices, collinear vertices, a sliver,
// a triangle with zero vertex normals; lit with shadows so that shadow rays cross it too.
TEST(PortableTracer, MatchesEmbreeOnDegenerateTriangles) {
  Scene s;
  s.raytrace.shadows = true;
  s.camera.position = {3, -4, 3};
  s.camera.target = {0, 0, 0.3f};
  Mesh m;
  const auto vertex = [&m](glm::vec3 p, glm::vec3 n) {
    m.positions.push_back(p);
    m.normals.push_back(n);
    return static_cast<unsigned>(m.positions.size() - 1);
  };
  const glm::vec3 up(0, 0, 1);
  // A 10x10 grid on z = 0 (shared edges everywhere), with a bump of smooth normals.
  const int n = 10;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float x = -2.0f + 4.0f * i / n, y = -2.0f + 4.0f * j / n;
      vertex({x, y, 0.0f}, glm::normalize(glm::vec3(0.3f * x, 0.2f * y, 1.0f)));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const unsigned a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  // Degenerate ones standing above the grid.
  const unsigned p = vertex({0, 0, 1}, up), q = vertex({1, 0, 1}, up), r = vertex({2, 0, 1}, up);
  m.triangles.push_back({p, p, q});  // two vertices the same
  m.triangles.push_back({p, p, p});  // a point
  m.triangles.push_back({p, q, r});  // collinear
  const unsigned s0 = vertex({-1, 0.5f, 0.2f}, up), s1 = vertex({1, 0.5f, 1.2f}, up),
                 s2 = vertex({0, 0.5f + 1e-6f, 0.7f}, up);
  m.triangles.push_back({s0, s1, s2});  // a sliver
  const unsigned z0 = vertex({-1.5f, -1, 0.5f}, glm::vec3(0)),
                 z1 = vertex({-0.5f, -1, 0.5f}, glm::vec3(0)),
                 z2 = vertex({-1, -1, 1.5f}, glm::vec3(0));
  m.triangles.push_back({z0, z1, z2});  // zero vertex normals: the triangle's own is used
  s.objects.push_back(Object::meshObject(m, plain({0.8f, 0.7f, 0.5f}, 0.3f)));
  s.objects.push_back(Object::sphere({0.5f, 0.8f, 0.5f}, 0.4f, plain({0.2f, 0.4f, 0.9f})));
  expectSamePicture(s, options(), "degenerate triangles");
}

// Rays that graze: the eye in the plane of a plane (its rays run along it), a cube seen
// edge-on, an exact and a tessellated sphere side by side (every silhouette ray grazes one),
// mirrors between them.
TEST(PortableTracer, MatchesEmbreeOnGrazingRays) {
  Scene s;
  s.raytrace.shadows = true;
  s.camera.position = {6, 0, 0};
  s.camera.target = {0, 0, 0};
  s.objects.push_back(Object::meshObject(makePlane(8, 4), plain({0.7f, 0.7f, 0.7f}, 0.4f)));
  s.objects.push_back(Object::meshObject(makeCube(1, 2), plain({0.9f, 0.3f, 0.2f}, 0.2f),
                                         translation({0, 1.5f, 0.5f}) * rotation(45, {0, 0, 1})));
  s.objects.push_back(Object::sphere({0, -1.2f, 0.6f}, 0.6f, plain({0.2f, 0.8f, 0.3f}, 0.5f)));
  s.objects.push_back(Object::meshObject(makeSphere(0.6f, 24), plain({0.2f, 0.3f, 0.9f}, 0.5f),
                                         translation({-1.5f, 0, 0.6f})));
  expectSamePicture(s, options(), "grazing, eye in the plane");
  s.camera.position = {6, 0.3f, 1e-4f};  // just above it
  expectSamePicture(s, options(), "grazing, eye above the plane");
}

// The eye inside an exact sphere (every ray leaves it from inside: back faces lit), with a
// glass sphere and a mirrored (negative determinant) torus inside, and inside a glass sphere.
TEST(PortableTracer, MatchesEmbreeWithTheCameraInsideASphere) {
  Scene s;
  s.raytrace.shadows = true;
  s.camera.position = {2, 1, 0.5f};
  s.camera.target = {0, 0, 0};
  s.lights[0].position = {-1, -2, 3};
  s.objects.push_back(Object::sphere({0, 0, 0}, 5.0f, plain({0.8f, 0.8f, 0.6f}, 0.3f)));
  Material glass = plain({1, 1, 1});
  glass.transparency = 0.9f;
  glass.ior = 1.5f;
  glass.fresnel = true;
  s.objects.push_back(Object::sphere({-1, 0.5f, 0}, 0.7f, glass));
  s.objects.push_back(Object::meshObject(makeTorus(0.8f, 0.25f, 32), plain({0.9f, 0.2f, 0.2f}),
                                         translation({-0.5f, -1.5f, 0}) * scaling({-1, 1, 0.5f})));
  expectSamePicture(s, options(), "inside a sphere");
  s.camera.position = {-1.1f, 0.4f, 0.1f};  // inside the glass sphere: total internal reflection
  s.camera.target = {0, -1.5f, 0};
  expectSamePicture(s, options(), "inside a glass sphere");
}

// Ellipsoids (exact spheres under non-uniform and sheared transforms), a soft shadow from an
// area light, 4 samples a pixel.
TEST(PortableTracer, MatchesEmbreeOnEllipsoidsAndSoftShadows) {
  Scene s;
  s.raytrace.shadows = true;
  s.camera.position = {5, 3, 3};
  s.lights[0].position = {2, 3, 6};
  s.lights[0].radius = 1.2f;
  s.lights[0].samples = 16;
  s.objects.push_back(Object::meshObject(makePlane(12, 1), plain({0.8f, 0.8f, 0.75f})));
  Object e = Object::sphere({0, 0, 0}, 1.0f, plain({0.9f, 0.2f, 0.1f}, 0.3f));
  e.worldFromObject =
      translation({0, 0, 1}) * rotation(30, {1, 1, 0}) * scaling({1.5f, 0.6f, 0.9f});
  s.objects.push_back(e);
  Object f = Object::sphere({0, 0, 0}, 1.0f, plain({0.1f, 0.5f, 0.9f}));
  glm::mat4 shear(1.0f);
  shear[1][0] = 0.7f;
  f.worldFromObject = translation({-1.5f, 1.5f, 0.5f}) * shear * scaling(glm::vec3(0.5f));
  s.objects.push_back(f);
  expectSamePicture(s, options(4), "ellipsoids, soft shadows");
}

// The comparison can fail: a light moved by a tenth changes far more than 0.1 % of the pixels.
TEST(PortableTracer, TheComparisonSeesADifferentPicture) {
  Scene s = loadScene(std::string(ILLUM_SOURCE_DIR) + "/scenes/mirrors.json");
  const Image8 a = to8bit(render(s, options()));
  s.lights[0].position += glm::vec3(0.1f, 0.0f, 0.0f);
  const Image8 b = to8bit(renderPortable(s, options()));
  const Agreement d = compare(a, b, s.background);
  EXPECT_LT(d.identicalShare(), 0.999);
  EXPECT_GT(d.maxDiff, 1);
}

}  // namespace
}  // namespace illum
