#pragma once
// What the web page holds between calls (docs/web.md): the last good scene, how it is drawn,
// the camera's spherical coordinates, the selection, the probe and the pointer — the web's
// counterpart of the desktop viewer's ViewState (apps/viewer/view_state.h).

#include <emscripten/html5.h>

#include <exception>
#include <memory>
#include <string>

#include "illum/gl/renderer.h"
#include "illum/model.h"
#include "illum/picker.h"
#include "illum/scene.h"
#include "present.h"

namespace illum::web {

/// The probe: a clicked surface point and the model's terms there (summed over the lights).
struct Probe {
  bool active = false;
  PickedPoint point{};
  PointTerms terms{};
};

/// The pointer as the desktop loop tracks it (src/window/loop.cpp): the buttons held, where
/// the press was and whether it has become a drag.
struct Pointer {
  bool left = false, middle = false, dragged = false;
  double x = 0, y = 0, pressX = 0, pressY = 0;
};

struct PageState {
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context = 0;
  int width = 0, height = 0;  ///< one view (the canvas is 4 views wide when decomposed)
  std::unique_ptr<gl::Renderer> renderer;
  std::unique_ptr<Presenter> presenter;  ///< the float target and its way onto the canvas
  /// How a WebGL2 frame reaches the canvas (present.h): drawn into it directly, the GPU
  /// rounding each colour as it stores it (default); through the float target and the
  /// to8bit pass (the decomposition view always); or read back and rounded on the CPU.
  enum class Present { Direct, Gpu, Cpu } present = Present::Direct;
  std::unique_ptr<Scene> scene;  ///< the last good scene
  std::string sceneName;
  std::string error;  ///< the last call's message

  gl::DrawOptions draw;
  bool decompose = false;  ///< four views: ambient | diffuse | specular | sum (illum decompose)
  float theta = 0, phi = 0, dist = 1;  ///< the camera about its target (libg3x, model.md §6)
  int selectedObject = 0, selectedLight = 0;
  bool mouseMovesLight = false, showAxes = false, animate = false;
  float lightSpin = 0.5f;  ///< radians per second about Z while animating (the viewer's)

  Probe probe;
  std::unique_ptr<Picker> picker;  ///< built on the first probe of a scene
  Pointer pointer;

  /// Places the scene's camera at (theta, phi, dist) about its target.
  void applyCamera();
  /// Reads (theta, phi, dist) from the scene's camera.
  void readCamera();
  /// The context the model is evaluated in for the probe (model, components, ambient, viewer).
  ShadingContext shadingContext() const;
};

/// The page's one state.
PageState& page();

/// Runs f for an entry point of the page: returns 0, or 1 with the exception's message kept
/// in page().error for illum_error().
template <class F>
int guarded(F f) {
  try {
    f();
    page().error.clear();
    return 0;
  } catch (const std::exception& e) {
    page().error = e.what();
    return 1;
  }
}

/// Probes the surface point under canvas pixel (x, y) of a view (its top-left corner is
/// (0, 0)); selects the object hit. Returns whether a surface was hit.
bool probeAt(double x, double y);
/// Evaluates the probe's terms again at its point (after a material, light or camera change).
void refreshProbe();

/// The state as JSON text (camera, lights, objects and materials, model, probe, ...), for the
/// page's controls, its share link and the tests (docs/web.md).
std::string stateJson();

}  // namespace illum::web
