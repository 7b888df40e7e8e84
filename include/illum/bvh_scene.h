#pragma once
// The portable intersection backend of the ray tracer (illum/tracer.h): the scene's world
// geometry (illum/world_geometry.h) under one BVH (illum/bvh.h) of its triangles and spheres,
// intersected exactly in double (illum/intersect.h), with the hit conventions of the cpu
// layer's Embree backend: the same surface points, normals and ray ranges, so that the two
// draw the same pictures (tests/cpu/portable_tracer_test.cpp). GLM and the standard library
// only: it builds for WebAssembly.

#include <cstdint>
#include <vector>

#include "illum/bvh.h"
#include "illum/camera.h"
#include "illum/scene.h"
#include "illum/world_geometry.h"

namespace illum {

/// A scene ready for rays, without an acceleration library.
class BvhScene {
 public:
  /// Puts the scene's traceable surfaces in world space under one BVH.
  explicit BvhScene(const Scene& scene);

  /// Nearest hit of the ray with t in (tnear, tfar]; false if none (or the ray is not
  /// traceable).
  bool intersect(const Ray& ray, float tnear, float tfar, SurfaceHit& hit) const;
  /// Whether anything lies along the ray with t in (tnear, tfar] (shadow rays).
  bool occluded(const Ray& ray, float tnear, float tfar) const;
  /// intersect for up to 8 rays (one by one); rays with valid[k] == 0 are ignored, found[k]
  /// tells whether ray k hit.
  void intersect8(const Ray* rays, const float* tnear, const float* tfar, const int* valid,
                  SurfaceHit* hits, bool* found) const;

  /// The surfaces it holds.
  const WorldGeometry& geometry() const { return geometry_; }

 private:
  // One primitive: triangle `index` of meshes[mesh], or spheres[index] where mesh is kSphere.
  struct Prim {
    std::uint32_t mesh, index;
  };
  static constexpr std::uint32_t kSphere = 0xFFFFFFFFu;
  // The nearest hit so far during a traversal.
  struct Found {
    const Prim* prim = nullptr;
    float t = 0, u = 0, v = 0;
    glm::vec3 ng{0.0f};
  };
  template <bool AnyHit>
  bool traverse(const Ray& ray, float tnear, float tfar, Found& found) const;

  WorldGeometry geometry_;
  std::vector<Prim> prims_;  ///< in the BVH's leaf order
  Bvh bvh_;
};

}  // namespace illum
