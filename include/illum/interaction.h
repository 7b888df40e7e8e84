#pragma once
// libg3x's mouse and key conventions for the camera and the light (docs/model.md §6),
// shared by the viewer and the program API.

#include <string>

#include "illum/camera.h"
#include "illum/light.h"

namespace illum {

constexpr float kMouseRadiansPerPixel = 0.005f;  ///< libg3x's orbit speed
constexpr float kWheelZoomFactor = 1.05f;        ///< libg3x 6e: dist ×/÷ 1.05 per wheel step
constexpr float kLightKeyStep = 0.125f;          ///< x/X, y/Y, z/Z move the light by ∓/± this

/// The camera in libg3x's spherical coordinates about its target (φ may pass the poles: the
/// up axis flips, as in libg3x).
struct Orbit {
  float theta = 0, phi = 0, dist = 1;

  /// Reads the coordinates of a camera.
  static Orbit of(const Camera& c);
  /// Places the camera at these coordinates about its target.
  void apply(Camera& c) const;
  /// Left-drag by (dx, dy) pixels: θ −= 0.005·dx, φ += 0.005·dy.
  void drag(float dx, float dy);
  /// Wheel by `steps` (positive up): dist ×= 1.05^steps.
  void wheel(double steps);
};

/// Middle-drag by (dx, dy) pixels: moves camera and target across the view so that the point
/// under the cursor at the target's depth follows it.
void panCamera(Camera& c, float dx, float dy, int viewHeight);
/// Left-drag in light mode: θ += 0.005·dx, φ −= 0.005·dy about the origin (φ kept in ±π/2).
void orbitLight(PointLight& light, float dx, float dy);
/// Wheel in light mode: the light's distance to the origin ×= 1.05^steps.
void wheelLight(PointLight& light, double steps);
}  // namespace illum
