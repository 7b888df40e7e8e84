// Exact picking (illum/picker.h): the surfaces the renderers draw — spheres exact under their
// transform, meshes with their smooth normals — found by the CPU renderer's portable backend.

#include "illum/picker.h"

#include <glm/geometric.hpp>

namespace illum {

Picker::Picker(const Scene& scene) : bvh_(scene) {}

std::optional<PickedPoint> Picker::pick(const Camera& camera, const Ray& ray) const {
  const float cosAxis = glm::dot(ray.direction, camera.forward());
  if (!(cosAxis > 0.0f)) return std::nullopt;
  SurfaceHit hit;
  if (!bvh_.intersect(ray, camera.near / cosAxis, camera.far / cosAxis, hit)) return std::nullopt;
  PickedPoint p;
  p.position = hit.position;
  // Turned towards the ray's origin, as the renderers light the side facing the viewer
  // (docs/model.md §7).
  p.normal = glm::dot(hit.normal, ray.direction) > 0.0f ? -hit.normal : hit.normal;
  p.object = hit.object;
  p.t = hit.t;
  return p;
}

}  // namespace illum
