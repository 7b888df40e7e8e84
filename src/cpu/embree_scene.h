#pragma once
// The tracer's Embree backend (illum/tracer.h): the scene's world geometry
// (illum/world_geometry.h) in an Embree 3 scene, meshes as triangle geometries and exact
// spheres (ellipsoids under a transform) as one user geometry; hits become surface points
// with the core's functions, as the portable backend's do.

#include <embree3/rtcore.h>

#include "illum/camera.h"
#include "illum/scene.h"
#include "illum/world_geometry.h"

namespace illum::cpu {

/// The Embree scene of an illum::Scene; owns the device and scene handles.
class EmbreeScene {
 public:
  explicit EmbreeScene(const Scene& scene);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene handle() const { return scene_; }
  /// Nearest hit of the ray with t in (tnear, tfar]; false if none.
  bool intersect(const Ray& ray, float tnear, float tfar, SurfaceHit& hit) const;
  /// Whether anything lies along the ray with t in (tnear, tfar] (shadow rays).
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
  WorldGeometry geometry_;
  std::vector<int> meshOfGeom_;  ///< geomID -> index into geometry_.meshes, or -1
  unsigned sphereGeomID_ = RTC_INVALID_GEOMETRY_ID;

  static void sphereBounds(const RTCBoundsFunctionArguments* args);
  static void sphereIntersect(const RTCIntersectFunctionNArguments* args);
  static void sphereOccluded(const RTCOccludedFunctionNArguments* args);
};

}  // namespace illum::cpu
