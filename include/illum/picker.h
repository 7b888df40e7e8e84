#pragma once
// Picking: which surface point of a scene a ray meets (the viewer's probe), exactly, in the
// portable core: spheres as spheres, meshes triangle by triangle, as the CPU renderer meets them.

#include <cstddef>
#include <optional>

#include <glm/vec3.hpp>

#include "illum/bvh_scene.h"
#include "illum/camera.h"
#include "illum/scene.h"

namespace illum {

/// A surface point found by a ray.
struct PickedPoint {
  glm::vec3 position;
  glm::vec3 normal;    ///< unit (the smooth normal of meshes), turned towards the ray's origin
  std::size_t object;  ///< index into Scene::objects
  float t;             ///< distance along the ray, in units of its direction
};

/// Finds the first surface along rays: the CPU renderer's own hits (illum/bvh_scene.h, the
/// portable backend of its tracer), built once per scene geometry.
class Picker {
 public:
  explicit Picker(const Scene& scene);
  /// The nearest point along the ray with depth in the camera's [near, far] (depth measured
  /// along the view axis, as the renderers clip), if any.
  std::optional<PickedPoint> pick(const Camera& camera, const Ray& ray) const;

 private:
  BvhScene bvh_;
};

}  // namespace illum
