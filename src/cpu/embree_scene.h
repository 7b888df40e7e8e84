#pragma once
// An illum::Scene turned into an Embree 3 scene: meshes as triangle geometries in world
// space, exact spheres (ellipsoids under a transform) as one user geometry, and what is
// needed to recover the shading point and its smooth normal from a hit.

#include <embree3/rtcore.h>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "illum/camera.h"
#include "illum/scene.h"

namespace illum::cpu {

/// One exact sphere: the unit sphere mapped by worldFromObject.
struct SphereGeom {
  glm::dmat4 worldFromObject;
  glm::dmat4 objectFromWorld;
  glm::dmat3 normalFromObject;  ///< inverse transpose of worldFromObject's 3x3 block
  glm::vec3 boundsLo, boundsHi;
  unsigned object;  ///< index into Scene::objects
};

/// One world-space triangle mesh.
struct MeshGeom {
  std::vector<glm::vec3> positions;  ///< world space, padded by one float for Embree
  std::vector<glm::vec3> normals;    ///< world-space unit vertex normals
  std::vector<glm::vec2> uvs;        ///< per-vertex uvs, or empty
  std::vector<glm::uvec3> triangles;
  unsigned object;
};

/// A surface point found by a ray.
struct SurfaceHit {
  glm::vec3 position;
  glm::vec3 normal;           ///< unit, interpolated (meshes) or exact (spheres); not yet flipped
  glm::vec3 geometricNormal;  ///< unit normal of the surface itself (triangle, or sphere's)
  glm::vec2 uv{0.0f};         ///< texture coordinates (mesh uvs; spheres: longitude, latitude)
  glm::vec3 tangent{0.0f};    ///< unit ∂P/∂u, or zero where undefined
  unsigned object;
  float t;
};

/// The Embree scene of an illum::Scene; owns the device and scene handles.
class EmbreeScene {
 public:
  explicit EmbreeScene(const Scene& scene);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene handle() const { return scene_; }
  /// Nearest hit of the ray with t in [tnear, tfar]; false if none.
  bool intersect(const Ray& ray, float tnear, float tfar, SurfaceHit& hit) const;
  /// Whether anything lies along the ray with t in [tnear, tfar] (shadow rays).
  bool occluded(const Ray& ray, float tnear, float tfar) const;
  /// Shading point of a filled-in Embree hit.
  SurfaceHit surface(const RTCRayHit& rh) const;
  /// Nearest hits of up to 8 coherent rays at once (Embree's packet traversal); rays with
  /// valid[k] == 0 are ignored. found[k] tells whether ray k hit.
  void intersect8(const Ray* rays, const float* tnear, const float* tfar, const int* valid,
                  SurfaceHit* hits, bool* found) const;

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::vector<MeshGeom> meshes_;
  std::vector<SphereGeom> spheres_;
  std::vector<int> meshOfGeom_;  ///< geomID -> index into meshes_, or -1
  unsigned sphereGeomID_ = RTC_INVALID_GEOMETRY_ID;

  static void sphereBounds(const RTCBoundsFunctionArguments* args);
  static void sphereIntersect(const RTCIntersectFunctionNArguments* args);
  static void sphereOccluded(const RTCOccludedFunctionNArguments* args);
};

}  // namespace illum::cpu
