// The portable backend's BVH (illum/bvh_scene.h) against testing every primitive: on random
// triangles and spheres, for random rays and for rays along the axes (zero direction
// components) and through vertices, the nearest hit is the same primitive at the same
// distance, and shadow rays agree; the tree stays within its depth.

#include <gtest/gtest.h>

#include <functional>
#include <glm/geometric.hpp>
#include <limits>
#include <random>

#include "illum/bvh.h"
#include "illum/bvh_scene.h"
#include "illum/intersect.h"
#include "illum/primitives.h"
#include "illum/transform.h"

namespace illum {
namespace {

// The nearest hit by testing every primitive, with the backend's conventions.
struct BruteHit {
  bool found = false;
  unsigned object = 0;
  float t = 0;
};

BruteHit brute(const WorldGeometry& g, const Ray& ray, float tnear, float tfar) {
  BruteHit h;
  const glm::dvec3 o(ray.origin), d(ray.direction);
  for (const MeshGeom& m : g.meshes)
    for (const glm::uvec3& tri : m.triangles) {
      const glm::vec3 a = m.positions[tri.x], b = m.positions[tri.y], c = m.positions[tri.z];
      if (glm::length(glm::cross(b - a, c - a)) == 0.0f) continue;
      double t, u, v;
      if (triangleHit(o, d, glm::dvec3(a), glm::dvec3(b), glm::dvec3(c), tnear, tfar, t, u, v))
        tfar = static_cast<float>(t), h = {true, m.object, tfar};
    }
  for (const SphereGeom& s : g.spheres) {
    const double t = sphereHit(s, o, d, tnear, tfar, nullptr);
    if (t >= 0.0) tfar = static_cast<float>(t), h = {true, s.object, tfar};
  }
  return h;
}

Scene randomScene(std::mt19937& rng) {
  std::uniform_real_distribution<float> pos(-5.0f, 5.0f), size(0.05f, 1.0f);
  Scene s;
  Mesh soup;
  for (int k = 0; k < 600; ++k) {
    const glm::vec3 c(pos(rng), pos(rng), pos(rng));
    const float r = size(rng);
    for (int v = 0; v < 3; ++v)
      soup.positions.push_back(c + r * glm::vec3(pos(rng), pos(rng), pos(rng)) / 5.0f);
    const unsigned i = static_cast<unsigned>(soup.positions.size()) - 3;
    soup.triangles.push_back({i, i + 1, i + 2});
  }
  s.objects.push_back(Object::meshObject(soup, Material{}));
  // Axis-aligned faces (boxes of no thickness) and shared edges.
  s.objects.push_back(Object::meshObject(makeCube(2.0f, 3), Material{}, translation({1, 1, 1.5f})));
  s.objects.push_back(Object::meshObject(makePlane(6.0f, 5), Material{}));
  for (int k = 0; k < 40; ++k)
    s.objects.push_back(Object::sphere({pos(rng), pos(rng), pos(rng)}, size(rng), Material{}));
  return s;
}

TEST(BvhScene, NearestHitsAsTestingEveryPrimitive) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> pos(-8.0f, 8.0f), unit(-1.0f, 1.0f);
  const Scene s = randomScene(rng);
  const BvhScene bvh(s);
  const WorldGeometry& g = bvh.geometry();
  int hits = 0, rays = 0;
  const auto check = [&](const Ray& ray, float tnear, float tfar) {
    ++rays;
    const BruteHit b = brute(g, ray, tnear, tfar);
    SurfaceHit h;
    const bool found = bvh.intersect(ray, tnear, tfar, h);
    ASSERT_EQ(found, b.found) << "ray " << rays;
    EXPECT_EQ(found, bvh.occluded(ray, tnear, tfar)) << "ray " << rays;
    if (!found) return;
    ++hits;
    EXPECT_EQ(h.object, b.object) << "ray " << rays;
    // (A ray through an edge or a vertex meets several triangles: the same t to rounding.)
    EXPECT_NEAR(h.t, b.t, 1e-6f * b.t) << "ray " << rays;
  };
  for (int k = 0; k < 4000; ++k) {
    const glm::vec3 o(pos(rng), pos(rng), pos(rng));
    glm::vec3 d(unit(rng), unit(rng), unit(rng));
    if (k % 4 == 1) d = glm::vec3(0.0f), d[k % 3] = unit(rng) < 0 ? -1.0f : 1.0f;  // along an axis
    if (k % 4 == 2) d[k % 3] = 0.0f;                                               // in a plane
    if (glm::length(d) == 0.0f) continue;
    check(Ray{o, glm::normalize(d)}, 0.0f, std::numeric_limits<float>::infinity());
    check(Ray{o, glm::normalize(d)}, 1.0f, 6.0f);
  }
  // Rays at the vertices of the cube and the plane (the edges of boxes of no thickness).
  for (const MeshGeom& m : g.meshes)
    for (std::size_t v = 0; v + 1 < m.positions.size(); v += 7) {
      const glm::vec3 o(pos(rng), pos(rng), 9.0f);
      check(Ray{o, glm::normalize(m.positions[v] - o)}, 0.0f, 100.0f);
    }
  EXPECT_GT(hits, 1000) << "of " << rays << " rays";
}

TEST(BvhScene, EmptySceneAndUntraceableRaysMiss) {
  Scene empty;
  const BvhScene none(empty);
  SurfaceHit h;
  EXPECT_FALSE(none.intersect(Ray{{0, 0, 5}, {0, 0, -1}}, 0.0f, 100.0f, h));
  Scene one;
  one.objects.push_back(Object::sphere({0, 0, 0}, 1.0f, Material{}));
  const BvhScene bvh(one);
  EXPECT_TRUE(bvh.intersect(Ray{{0, 0, 5}, {0, 0, -1}}, 0.0f, 100.0f, h));
  EXPECT_FLOAT_EQ(h.t, 4.0f);
  EXPECT_FLOAT_EQ(h.normal.z, 1.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(bvh.intersect(Ray{{0, 0, nan}, {0, 0, -1}}, 0.0f, 100.0f, h));
  EXPECT_FALSE(bvh.intersect(Ray{{0, 0, 5}, {0, 0, -1}}, nan, 100.0f, h));
  EXPECT_FALSE(bvh.occluded(Ray{{0, 0, 2e18f}, {0, 0, -1}}, 0.0f, 1e30f));
}

TEST(Bvh, DepthBoundedOnCoincidentAndExponentialBoxes) {
  std::vector<Box> boxes;
  for (int k = 0; k < 5000; ++k) boxes.push_back({glm::vec3(1.0f), glm::vec3(2.0f)});  // coincide
  for (int k = 0; k < 120; ++k) {  // exponentially spaced: SAH peels one off at a time
    const float x = std::ldexp(1.0f, k - 60);
    boxes.push_back({glm::vec3(x), glm::vec3(x * 1.01f)});
  }
  const Bvh bvh(boxes);
  std::function<int(std::uint32_t)> depth = [&](std::uint32_t n) -> int {
    const Bvh::Node& node = bvh.nodes()[n];
    if (node.count > 0) return 1;
    return 1 + std::max(depth(n + 1), depth(node.first));
  };
  EXPECT_LE(depth(0), Bvh::kMaxDepth);
  std::vector<int> seen(boxes.size(), 0);
  for (std::uint32_t i : bvh.order()) ++seen[i];
  for (int c : seen) EXPECT_EQ(c, 1);
}

}  // namespace
}  // namespace illum
