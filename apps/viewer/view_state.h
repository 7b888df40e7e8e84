#pragma once
// Everything the viewer knows: the scene, how it is drawn, the mouse, the probe.

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "illum/gl/renderer.h"
#include "illum/picker.h"
#include "illum/scene.h"

namespace illum::viewer {

/// The probe: a clicked surface point and the terms of the model there.
struct Probe {
  bool active = false;
  PickedPoint point{};
  glm::vec3 ambient{0}, diffuse{0}, specular{0};  ///< summed over the lights
};

struct ViewState {
  std::string scenePath, sceneName;
  Scene scene;
  bool geometryChanged = true;  ///< meshes must be uploaded again
  std::string loadError;        ///< last reload's error, shown in the panel
  std::chrono::steady_clock::time_point lastCheck{};
  long long sceneMtime = 0;

  // Camera in libg3x's spherical coordinates about the target (φ may pass the poles).
  float theta = 0, phi = 0, dist = 1;

  gl::DrawOptions draw;
  int selectedObject = 0, selectedLight = 0;
  bool mouseMovesLight = false;  ///< libg3x's "mouse: cam | light" switch
  bool showHelp = false, showAxes = false, animate = false, showPanels = true;
  bool showNormals = false;  ///< overlay arrows along the surfaces' normals
  float lightSpin = 0.5f;    ///< radians per second about Z while animating

  // Asked by Ctrl+p / Ctrl+j, written after the next frame is drawn (the mouse and the other
  // keys are the window loop's: illum/window/loop.h).
  bool pendingPng = false, pendingJpg = false;

  Probe probe;
  std::unique_ptr<Picker> picker;  ///< rebuilt when the geometry changes

  int viewWidth = 800, viewHeight = 600;
  std::string status;  ///< last message (snapshot written, ...)

  // Shown in the scene panel: the frame time (smoothed), the meshes' size, how many mesh
  // draws culled their back faces (solids seen from outside), and how many triangles the
  // frame handed to GL after culling on the CPU (a software rasteriser's large meshes).
  float frameMs = 0;
  std::size_t triangles = 0, submittedTriangles = 0;
  int meshes = 0, culledMeshes = 0;

  /// Applies (theta, phi, dist) to the scene camera.
  void applyCamera();
  /// Reads the camera's spherical coordinates from the scene camera.
  void readCamera();
};

}  // namespace illum::viewer
