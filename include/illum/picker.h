#pragma once
// Picking: which surface point of a scene a ray meets (the viewer's probe), exactly, in the
// portable core: spheres as spheres, meshes triangle by triangle.

#include <cstddef>
#include <optional>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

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

/// Finds the first surface along rays; built once per scene geometry (the objects in world
/// space, a box per object), then each pick tests the objects whose box the ray meets.
class Picker {
 public:
  explicit Picker(const Scene& scene);
  /// The nearest point along the ray with depth in the camera's [near, far] (depth measured
  /// along the view axis, as the renderers clip), if any.
  std::optional<PickedPoint> pick(const Camera& camera, const Ray& ray) const;

 private:
  struct Part {  // one object in world space
    std::size_t object = 0;
    bool sphere = false;
    glm::dmat4 objectFromWorld{1.0}, worldFromObject{1.0};  // spheres
    glm::dmat3 normalFromObject{1.0};
    std::vector<glm::vec3> positions, normals;  // meshes, world space
    std::vector<glm::uvec3> triangles;
    glm::dvec3 lo{0.0}, hi{0.0};  // the box, world space
  };
  std::vector<Part> parts_;
};

}  // namespace illum
