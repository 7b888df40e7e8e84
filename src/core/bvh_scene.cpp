// The portable intersection backend (illum/bvh_scene.h): a BVH over every triangle and sphere
// of the scene, walked nearest child first, with exact double-precision tests.

#include "illum/bvh_scene.h"

#include <glm/geometric.hpp>

#include "illum/intersect.h"

namespace illum {
namespace {

// Whether a triangle has an area in float (its normal (p1 − p0) × (p2 − p0) not zero, as the
// surface point computes it): a triangle without one is never hit, as Embree rejects it.
bool hasArea(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 n = glm::cross(b - a, c - a);
  return n.x != 0.0f || n.y != 0.0f || n.z != 0.0f;
}

}  // namespace

BvhScene::BvhScene(const Scene& scene) : geometry_(worldGeometry(scene)) {
  std::vector<Prim> prims;
  std::vector<Box> boxes;
  for (std::uint32_t m = 0; m < geometry_.meshes.size(); ++m) {
    const MeshGeom& g = geometry_.meshes[m];
    for (std::uint32_t k = 0; k < g.triangles.size(); ++k) {
      const glm::uvec3 t = g.triangles[k];
      const glm::vec3 a = g.positions[t.x], b = g.positions[t.y], c = g.positions[t.z];
      if (!triangleInRange(a, b, c) || !hasArea(a, b, c)) continue;
      prims.push_back({m, k});
      boxes.push_back({glm::min(a, glm::min(b, c)), glm::max(a, glm::max(b, c))});
    }
  }
  for (std::uint32_t k = 0; k < geometry_.spheres.size(); ++k) {
    prims.push_back({kSphere, k});
    boxes.push_back({geometry_.spheres[k].boundsLo, geometry_.spheres[k].boundsHi});
  }
  bvh_ = Bvh(boxes);
  prims_.reserve(prims.size());
  for (std::uint32_t i : bvh_.order()) prims_.push_back(prims[i]);
}

template <bool AnyHit>
bool BvhScene::traverse(const Ray& ray, float tnear, float tfar, Found& found) const {
  const std::vector<Bvh::Node>& nodes = bvh_.nodes();
  if (nodes.empty() || !traceable(ray, tnear, tfar)) return false;
  const BoxRay boxRay(ray.origin, ray.direction);
  const glm::dvec3 o(ray.origin), d(ray.direction);
  // Each inner node replaces itself by its two children: the stack holds at most depth + 1.
  std::uint32_t stack[Bvh::kMaxDepth + 2];
  int top = 0;
  stack[top++] = 0;
  bool hit = false;
  while (top > 0) {
    const std::uint32_t index = stack[--top];
    const Bvh::Node& n = nodes[index];
    if (!boxHit(boxRay, n.lo, n.hi, tnear, tfar)) continue;
    if (n.count == 0) {  // the child on the ray's side of the split first
      const bool secondFirst = boxRay.negative[n.axis] != 0;
      stack[top++] = secondFirst ? index + 1 : n.first;
      stack[top++] = secondFirst ? n.first : index + 1;
      continue;
    }
    for (std::uint32_t k = n.first; k < n.first + n.count; ++k) {
      const Prim& p = prims_[k];
      if (p.mesh == kSphere) {
        glm::vec3 ng;
        const double t =
            sphereHit(geometry_.spheres[p.index], o, d, tnear, tfar, AnyHit ? nullptr : &ng);
        if (t < 0.0) continue;
        if (AnyHit) return true;
        tfar = static_cast<float>(t);  // as Embree keeps a hit: the float distance
        found = Found{&p, tfar, 0.0f, 0.0f, ng};
        hit = true;
        continue;
      }
      const MeshGeom& g = geometry_.meshes[p.mesh];
      const glm::uvec3 tri = g.triangles[p.index];
      double t, u, v;
      if (!triangleHit(o, d, glm::dvec3(g.positions[tri.x]), glm::dvec3(g.positions[tri.y]),
                       glm::dvec3(g.positions[tri.z]), tnear, tfar, t, u, v))
        continue;
      if (AnyHit) return true;
      tfar = static_cast<float>(t);
      found = Found{&p, tfar, static_cast<float>(u), static_cast<float>(v), glm::vec3(0.0f)};
      hit = true;
    }
  }
  return hit;
}

bool BvhScene::intersect(const Ray& ray, float tnear, float tfar, SurfaceHit& hit) const {
  Found f;
  if (!traverse<false>(ray, tnear, tfar, f)) return false;
  hit = f.prim->mesh == kSphere
            ? sphereSurface(geometry_.spheres[f.prim->index], ray, f.t, f.ng)
            : meshSurface(geometry_.meshes[f.prim->mesh], f.prim->index, f.u, f.v, f.t);
  return true;
}

bool BvhScene::occluded(const Ray& ray, float tnear, float tfar) const {
  Found f;
  return traverse<true>(ray, tnear, tfar, f);
}

void BvhScene::intersect8(const Ray* rays, const float* tnear, const float* tfar, const int* valid,
                          SurfaceHit* hits, bool* found) const {
  for (int k = 0; k < 8; ++k) found[k] = valid[k] && intersect(rays[k], tnear[k], tfar[k], hits[k]);
}

}  // namespace illum
