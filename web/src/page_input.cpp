// The page's keys, mouse and touch (docs/web.md): libg3x's, through the desktop viewer's rows
// of the one table (illum/window/actions.h, front end kViewer), so that the page does what
// `illum view` does. The page's script turns DOM events into GLFW key codes, characters and
// button numbers; what the page itself must do (help, full screen, snapshots) is returned
// to it by name.

#include <emscripten/emscripten.h>

#include <cmath>
#include <string>

#include "illum/interaction.h"
#include "illum/shading/shading.h"
#include "illum/window/actions.h"
#include "page_state.h"

namespace illum::web {
namespace {

using window::Action;
using window::Input;
using window::Match;

constexpr unsigned kFrontEnd = window::kViewer;

// What an action leaves the page's script to do, or "done" (redraw) when it is done here.
const char* perform(Action a, float dx = 0, float dy = 0, double x = 0, double y = 0,
                    double steps = 0) {
  PageState& s = page();
  if (!s.scene) return "";
  Scene& sc = *s.scene;
  PointLight* light =
      sc.lights.empty() ? nullptr : &sc.lights[static_cast<std::size_t>(s.selectedLight)];
  const auto moveLight = [&](glm::vec3 d) {
    if (light) light->position += d;
    refreshProbe();
  };
  switch (a) {
    case Action::Quit:
      return "quit";
    case Action::Help:
      return "help";
    case Action::Fullscreen:
      return "fullscreen";
    case Action::SnapshotPng:
      return "snapshot-png";
    case Action::SnapshotJpg:
      return "snapshot-jpg";
    case Action::Axes:
      s.showAxes = !s.showAxes;
      break;
    case Action::Background:
      sc.background = window::toggledBackground(sc.background);
      break;
    case Action::LightXMinus:
      moveLight({-kLightKeyStep, 0, 0});
      break;
    case Action::LightXPlus:
      moveLight({kLightKeyStep, 0, 0});
      break;
    case Action::LightYMinus:
      moveLight({0, -kLightKeyStep, 0});
      break;
    case Action::LightYPlus:
      moveLight({0, kLightKeyStep, 0});
      break;
    case Action::LightZMinus:
      moveLight({0, 0, -kLightKeyStep});
      break;
    case Action::LightZPlus:
      moveLight({0, 0, kLightKeyStep});
      break;
    case Action::Animate:
      s.animate = !s.animate;
      break;
    case Action::Wireframe:
      s.draw.wireframe = !s.draw.wireframe;
      break;
    case Action::MouseMode:  // libg3x's right-click menu: mouse -> cam | light
      s.mouseMovesLight = !s.mouseMovesLight;
      break;
    case Action::Orbit:  // the viewer's orbitDrag (apps/viewer/input.cpp)
      if (s.mouseMovesLight && light) {
        orbitLight(*light, dx, dy);
      } else {
        Orbit o{s.theta, s.phi, s.dist};
        o.drag(dx, dy);
        s.theta = o.theta;
        s.phi = o.phi;
        s.applyCamera();
      }
      refreshProbe();
      break;
    case Action::Pan:
      panCamera(sc.camera, dx, dy, s.height);
      refreshProbe();
      break;
    case Action::Zoom:
      if (s.mouseMovesLight && light) {
        wheelLight(*light, steps);
      } else {
        Orbit o{s.theta, s.phi, s.dist};
        o.wheel(steps);
        s.dist = o.dist;
        s.applyCamera();
      }
      refreshProbe();
      break;
    case Action::Probe:
      probeAt(s.decompose ? std::fmod(x, static_cast<double>(s.width)) : x, y);
      break;
    default:
      return "";
  }
  return "done";
}

}  // namespace
}  // namespace illum::web

using namespace illum;
using namespace illum::web;

extern "C" {

/// A key pressed (GLFW key code, Ctrl held or not; `repeat`: held down): "" when the table
/// has no such key for the viewer, "done" when done (redraw), else what the page must do:
/// "help", "fullscreen", "snapshot-png", "snapshot-jpg", "quit".
EMSCRIPTEN_KEEPALIVE const char* illum_key(int key, int ctrl, int repeat) {
  Match m;
  if (!window::findKey(key, ctrl != 0, kFrontEnd, m)) return "";
  if (repeat && !m.repeats) return "done";  // held toggles do not repeat (the desktop loop's)
  return perform(m.action);
}

/// A character typed (Unicode code point), as illum_key.
EMSCRIPTEN_KEEPALIVE const char* illum_char(unsigned codepoint, int repeat) {
  Match m;
  if (!window::findChar(codepoint, kFrontEnd, m)) return "";
  if (repeat && !m.repeats) return "done";
  return perform(m.action);
}

/// A mouse event at (x, y) CSS pixels from the canvas's corner: kind 0 press, 1 move, 2
/// release, 3 cancel (the press ends without a click), of GLFW button 0 left, 1 right, 2 middle
/// (the DOM's 0 left, 1 middle, 2 right are mapped by the page). Presses, drags and clicks (a
/// release less than 3 pixels from its press, Manhattan) as the desktop loop tells them apart
/// (src/window/loop.cpp). Returns as illum_key.
EMSCRIPTEN_KEEPALIVE const char* illum_pointer(int kind, int button, double x, double y) {
  PageState& s = page();
  Pointer& p = s.pointer;
  Match m;
  const char* result = "";
  if (kind == 1) {  // move
    const float dx = static_cast<float>(x - p.x), dy = static_cast<float>(y - p.y);
    p.x = x;
    p.y = y;
    if (!p.left && !p.middle) return "";
    if (std::abs(x - p.pressX) + std::abs(y - p.pressY) > 2.0) p.dragged = true;
    const int held = p.left ? 0 : 2;
    if (window::findMouse(Input::Drag, held, kFrontEnd, m)) result = perform(m.action, dx, dy);
    return result;
  }
  if (kind == 3) {  // cancelled (a second finger: the page pinches): no click, no drag
    p.left = p.middle = false;
    return "";
  }
  const bool down = kind == 0;
  p.x = x;
  p.y = y;
  if (button == 0) {
    if (!down && p.left && !p.dragged && window::findMouse(Input::Click, 0, kFrontEnd, m))
      result = perform(m.action, 0, 0, x, y);
    p.left = down;
  } else if (button == 2) {
    p.middle = down;
  }
  if (!down) return result;
  p.pressX = x;
  p.pressY = y;
  p.dragged = false;
  if (window::findMouse(Input::Press, button, kFrontEnd, m)) result = perform(m.action);
  return result;
}

/// The wheel turned by `steps` (positive up; fractions allowed: a pinch gives the steps of
/// its zoom ratio). Returns as illum_key.
EMSCRIPTEN_KEEPALIVE const char* illum_wheel(double steps) {
  Match m;
  if (!std::isfinite(steps) || !window::findMouse(Input::Wheel, 0, kFrontEnd, m)) return "";
  return perform(m.action, 0, 0, 0, 0, steps);
}

/// Advances the animation by dt seconds (SPACE: the selected light turns about Z at the
/// viewer's 0.5 radian a second); returns 1 while animating.
EMSCRIPTEN_KEEPALIVE int illum_tick(double dt) {
  PageState& s = page();
  if (!s.animate || !s.scene || s.scene->lights.empty() || !std::isfinite(dt)) return s.animate;
  glm::vec3& p = s.scene->lights[static_cast<std::size_t>(s.selectedLight)].position;
  const float a = s.lightSpin * static_cast<float>(dt), c = std::cos(a), sn = std::sin(a);
  p = glm::vec3(c * p.x - sn * p.y, sn * p.x + c * p.y, p.z);
  refreshProbe();
  return 1;
}

/// The viewer's keys and mouse, one per line (generated from the table).
EMSCRIPTEN_KEEPALIVE const char* illum_help() {
  static const std::string text = window::helpText(kFrontEnd);
  return text.c_str();
}

/// The highlight's falloff for a shininess, for the page's plot: JSON {"exponent": e (null
/// when shine is 1), "values": [(cos a)^e for a = 0..90 degrees]} computed by the shaders'
/// own functions (illumination.glsl through illum/shading/shading.h).
EMSCRIPTEN_KEEPALIVE const char* illum_falloff(double shine) {
  static std::string text;
  const float sh = std::isfinite(shine) ? glm::clamp(static_cast<float>(shine), 0.0f, 1.0f) : 0.8f;
  char buf[40];
  if (sh < 1.0f) std::snprintf(buf, sizeof buf, "%.9g", glsl::illum_course_exponent(sh));
  text = std::string("{\"exponent\": ") + (sh < 1.0f ? buf : "null") + ", \"values\": [";
  for (int deg = 0; deg <= 90; ++deg) {
    std::snprintf(
        buf, sizeof buf, "%s%.6g", deg ? ", " : "",
        glsl::illum_course_highlight(std::cos(glm::radians(static_cast<float>(deg))), sh));
    text += buf;
  }
  text += "]}";
  return text.c_str();
}

}  // extern "C"
