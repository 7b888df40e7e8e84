#pragma once
// The pinhole camera of model.md §4 and §7: position/target (up = +Z) or spherical coordinates
// (θ, φ, dist) about the target, gluLookAt/gluPerspective matrices, one ray per pixel centre.

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace illum {

/// A ray: origin and unit direction.
struct Ray {
  glm::vec3 origin;
  glm::vec3 direction;
};

/// Camera. Default: (5,5,5) looking at the origin, fovy 40°, near 1, far 100 (model.md §4).
struct Camera {
  glm::vec3 position{5.0f, 5.0f, 5.0f};  ///< eye A
  glm::vec3 target{0.0f, 0.0f, 0.0f};    ///< aimed point
  glm::vec3 up{0.0f, 0.0f, 1.0f};        ///< up hint: +Z, or -Z when cos φ < 0
  float fovy = 40.0f;                    ///< vertical field of view in degrees
  float near = 1.0f;                     ///< near clipping distance (along the view axis)
  float far = 100.0f;                    ///< far clipping distance (along the view axis)

  /// Camera at target + dist·(cosθ cosφ, sinθ cosφ, sinφ), up = (0,0,sign cos φ) (model.md §4).
  static Camera spherical(float theta, float phi, float dist, glm::vec3 target = glm::vec3(0.0f));
  /// Moves the camera to the given spherical coordinates about its target.
  void setSpherical(float theta, float phi, float dist);
  /// θ of the position about the target, in (-π, π].
  float theta() const;
  /// φ of the position about the target, in [-π/2, π/2] (flipped cameras report π - φ).
  float phi() const;
  /// Distance from the position to the target.
  float dist() const;

  /// Unit forward axis (target - position).
  glm::vec3 forward() const;
  /// Orthonormal right and true-up axes of the view (as gluLookAt builds them).
  void basis(glm::vec3& right, glm::vec3& trueUp, glm::vec3& fwd) const;
  /// gluLookAt(position, target, up).
  glm::mat4 viewFromWorld() const;
  /// gluPerspective(fovy, aspect, near, far).
  glm::mat4 clipFromView(float aspect) const;
  /// Ray through image point (x, y) in pixels, (0,0) the top-left corner of the image.
  Ray rayThrough(float x, float y, int width, int height) const;
  /// Ray through the centre (i + 0.5, j + 0.5) of pixel column i, row j (row 0 at the top).
  Ray pixelRay(int i, int j, int width, int height) const {
    return rayThrough(static_cast<float>(i) + 0.5f, static_cast<float>(j) + 0.5f, width, height);
  }
  /// Projects a world point to image coordinates in pixels (x right, y down); returns
  /// false if the point is behind the eye.
  bool project(glm::vec3 p, int width, int height, float& x, float& y) const;
};

/// The rays of a width x height picture (model.md §7) with the camera's basis and field of
/// view worked out once: through(x, y) is camera.rayThrough(x, y, width, height), bit for bit
/// (rayThrough is made of it), for renderers that shoot a ray per pixel.
struct PixelRays {
  glm::vec3 origin, right, trueUp, forward;  ///< the eye and the view's axes (Camera::basis)
  double tanHalf;                            ///< tan(fovy / 2)
  double aspect;                             ///< width / height
  int width, height;                         ///< of the picture, in pixels
  /// The rays of `camera` for a width x height picture.
  PixelRays(const Camera& camera, int width, int height);
  /// Ray through image point (x, y) in pixels, (0,0) the top-left corner of the image.
  Ray through(float x, float y) const {
    // Normalised device coordinates of the image point: x right, y up, in [-1,1].
    const double ndcX = 2.0 * x / width - 1.0;
    const double ndcY = 1.0 - 2.0 * y / height;
    const glm::vec3 d = forward + static_cast<float>(ndcX * tanHalf * aspect) * right +
                        static_cast<float>(ndcY * tanHalf) * trueUp;
    return Ray{origin, glm::normalize(d)};
  }
};

}  // namespace illum
