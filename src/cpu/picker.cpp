#include "illum/cpu/picker.h"

#include <glm/geometric.hpp>

#include "embree_scene.h"

namespace illum {

Picker::Picker(const Scene& scene) : embree_(std::make_unique<cpu::EmbreeScene>(scene)) {}
Picker::~Picker() = default;

std::optional<PickedPoint> Picker::pick(const Camera& camera, const Ray& ray) const {
  const float cosAxis = glm::dot(ray.direction, camera.forward());
  if (cosAxis <= 0.0f) return std::nullopt;
  cpu::SurfaceHit hit;
  if (!embree_->intersect(ray, camera.near / cosAxis, camera.far / cosAxis, hit)) return std::nullopt;
  PickedPoint p;
  p.position = hit.position;
  p.normal = glm::dot(hit.normal, ray.direction) > 0.0f ? -hit.normal : hit.normal;
  p.object = hit.object;
  p.t = hit.t;
  return p;
}

}  // namespace illum
