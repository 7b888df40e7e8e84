#pragma once
// Picking: which surface point of a scene a ray meets (the viewer's probe).

#include <memory>
#include <optional>

#include "illum/camera.h"
#include "illum/scene.h"

namespace illum {

namespace cpu {
class EmbreeScene;
}

/// A surface point found by a ray.
struct PickedPoint {
  glm::vec3 position;
  glm::vec3 normal;    ///< unit, turned towards the ray's origin
  std::size_t object;  ///< index into Scene::objects
  float t;             ///< distance along the ray
};

/// Finds the first surface along rays; built once per scene geometry.
class Picker {
 public:
  explicit Picker(const Scene& scene);
  ~Picker();
  /// The nearest point along the ray with depth in the camera's [near, far], if any.
  std::optional<PickedPoint> pick(const Camera& camera, const Ray& ray) const;

 private:
  std::unique_ptr<cpu::EmbreeScene> embree_;
};

}  // namespace illum
