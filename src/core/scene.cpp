#include "illum/scene.h"

#include "illum/transform.h"

namespace illum {

Object Object::sphere(glm::vec3 center, float radius, const Material& m) {
  Object o;
  o.kind = Kind::Sphere;
  o.name = "sphere";
  o.worldFromObject = translation(center) * scaling(glm::vec3(radius));
  o.material = m;
  return o;
}

Object Object::meshObject(Mesh mesh, const Material& m, const glm::mat4& worldFromObject) {
  Object o;
  o.kind = Kind::Mesh;
  o.name = "mesh";
  o.mesh = std::move(mesh);
  o.material = m;
  o.worldFromObject = worldFromObject;
  return o;
}

}  // namespace illum
