#pragma once
// A scene: camera, lights, model, background and objects (the scene-file keys of model.md §8).

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "illum/camera.h"
#include "illum/light.h"
#include "illum/material.h"
#include "illum/mesh.h"
#include "illum/model.h"
#include "illum/overlay.h"

namespace illum {

/// One object: an exact sphere (the unit sphere mapped by worldFromObject) or a mesh
/// (object-space vertices mapped by worldFromObject).
struct Object {
  enum class Kind { Sphere, Mesh };
  Kind kind = Kind::Sphere;
  std::string name;                 ///< for messages and panels
  glm::mat4 worldFromObject{1.0f};  ///< object placement
  Mesh mesh;                        ///< object-space mesh (Kind::Mesh only)
  Material material;

  /// An exact sphere of the given centre and radius.
  static Object sphere(glm::vec3 center, float radius, const Material& m);
  /// A mesh placed by worldFromObject.
  static Object meshObject(Mesh mesh, const Material& m,
                           const glm::mat4& worldFromObject = glm::mat4(1.0f));
};

/// Settings of the ray tracer (scene key "raytrace"); used by later effects.
struct RaytraceSettings {
  bool shadows = false;  ///< shadow rays towards each light (default off)
  int depth = 5;         ///< recursion depth for mirrors and refraction (default 5)
  int samples = 1;       ///< samples per pixel (default 1: one ray through each pixel centre)
  unsigned seed = 0;     ///< seed of the sample positions (default 0; same seed, same image)
};

/// A whole scene. Defaults are model.md §4's: default camera, one white light at (5,5,5),
/// the course model, black background, white ambient light, no objects.
struct Scene {
  Camera camera;
  std::vector<PointLight> lights = std::vector<PointLight>(1);  ///< one default light
  Model model = Model::Course;
  glm::vec3 background{0.0f};
  glm::vec3 ambient{1.0f};  ///< scene ambient light (course, phong, blinn-phong)
  std::vector<Object> objects;
  std::vector<OverlayItem> overlays;  ///< unlit lines, arrows, points, axes (default none)
  RaytraceSettings raytrace;
  /// The files the scene was read from: the scene file, its meshes and textures (default
  /// none; loadScene fills it so that a command can refuse to overwrite its own input).
  std::vector<std::string> sourceFiles;
};

}  // namespace illum
