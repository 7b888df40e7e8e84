// The web page's entry points (docs/web.md), called from web/site/illum-page.js through
// ccall: make the WebGL2 context on the canvas, parse a scene with the core's reader, draw
// it with the OpenGL renderer, and change what the page's controls change. A frame is drawn
// into a float target and written onto the canvas as the command line's to8bit rounds it
// (present.h, docs/model.md §7). No formula lives in the page's JavaScript.

#include <GLES3/gl3.h>
#include <emscripten/emscripten.h>
#include <emscripten/html5.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "assets.h"
#include "core/decimal.h"
#include "core/scene_values.h"  // the scene format's ranges, for the controls' values
#include "illum/error.h"
#include "illum/gl/context.h"
#include "illum/image.h"
#include "illum/scene_file.h"
#include "page_state.h"

namespace illum::web {
namespace {

PageState& s = page();

// The overlay the page adds to the scene's: axes (Ctrl+r), the lights as points while the
// mouse moves them, the probe's vectors as arrows (the desktop viewer's, apps/viewer).
gl::Overlay pageOverlay() {
  gl::Overlay ov;
  const Scene& sc = *s.scene;
  if (s.showAxes) addAxes(ov, glm::vec3(0.0f), 1.0f);
  if (s.mouseMovesLight || s.showAxes)
    for (const PointLight& L : sc.lights) addPoint(ov, L.position, glm::vec3(1.0f, 1.0f, 0.3f));
  if (s.probe.active && !sc.lights.empty()) {
    const PickedPoint& p = s.probe.point;
    const PointLight& L = sc.lights[static_cast<std::size_t>(s.selectedLight)];
    // The vectors as the model computes them (docs/model.md §1), colours as the viewer's.
    const LightTerms t = lightTerms(s.shadingContext(), sc.objects[p.object].material, p.position,
                                    p.normal, sc.camera.position, L);
    const float k = 0.12f * s.dist;
    addArrow(ov, p.position, k * t.N, glm::vec3(0.2f, 1.0f, 0.2f));      // N
    addArrow(ov, p.position, k * t.w, glm::vec3(1.0f, 1.0f, 0.2f));      // w
    addArrow(ov, p.position, k * t.wr, glm::vec3(1.0f, 0.3f, 1.0f));     // w_r
    addArrow(ov, p.position, k * t.toEye, glm::vec3(0.2f, 1.0f, 1.0f));  // −u
    addLine(ov, p.position, L.position, glm::vec3(0.6f, 0.6f, 0.2f));
  }
  return ov;
}

// Draws one view of w x h with a component mask into the canvas at column x0.
void drawView(int components, int x0) {
  gl::DrawOptions d = s.draw;
  d.width = s.width;
  d.height = s.height;
  d.components = components;
  // Directly: the canvas's own colour and depth buffers (RGBA8, 24-bit depth as the float
  // target's), the GPU rounding to the nearest k/255 as it stores (OpenGL ES 3.0 §2.1.6:
  // the same as to8bit but for exact halves, which the tests would see).
  const bool direct = s.present == PageState::Present::Direct && !s.decompose;
  if (direct)
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  else
    s.presenter->bindTarget(s.width, s.height);
  s.renderer->draw(*s.scene, d);
  const gl::Overlay ov = pageOverlay();
  if (!ov.lines.empty() || !ov.points.empty()) s.renderer->drawOverlay(*s.scene, ov, d);
  if (direct) return;
  if (s.present == PageState::Present::Cpu)
    s.presenter->bytesToCanvas(s.presenter->readBack(), x0);
  else
    s.presenter->toCanvas(x0);
}

void setCanvasSize() {
  const int w = s.decompose ? 4 * s.width : s.width;
  emscripten_set_canvas_element_size("#illum-canvas", w, s.height);
}

// A number for a control: finite and within [lo, hi], else InputError naming the field.
float checked(double v, const std::string& field, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi)
    throw InputError(field + ": expected a number from " + shortestDecimal(lo) + " to " +
                     shortestDecimal(hi) + ", got " + shortestDecimal(v));
  return static_cast<float>(v);
}

glm::vec3 checked3(const double* v, const std::string& field, double lo, double hi) {
  glm::vec3 c;
  for (int i = 0; i < 3; ++i) c[i] = checked(v[i], field + "[" + std::to_string(i) + "]", lo, hi);
  return c;
}

Scene& scene() {
  if (!s.scene) throw InputError("no scene loaded");
  return *s.scene;
}

}  // namespace
}  // namespace illum::web

using namespace illum;
using namespace illum::web;

extern "C" {

/// Makes the WebGL2 context on the canvas #illum-canvas (width x height pixels a view) and
/// the renderer; returns 0, or 1 (see illum_error).
EMSCRIPTEN_KEEPALIVE int illum_start(int width, int height) {
  return guarded([&] {
    if (width <= 0 || height <= 0)
      throw InputError("image size must be positive, got " + std::to_string(width) + "x" +
                       std::to_string(height));
    EmscriptenWebGLContextAttributes a;
    emscripten_webgl_init_context_attributes(&a);
    a.majorVersion = 2;
    a.minorVersion = 0;
    a.alpha = false;
    a.depth = true;  // for frames drawn directly (the others have their own)
    a.stencil = false;
    a.antialias = false;  // a blit needs a single-sampled canvas
    a.preserveDrawingBuffer = true;
    s.context = emscripten_webgl_create_context("#illum-canvas", &a);
    if (s.context <= 0) throw gl::GlError("this browser gives no WebGL2 context");
    emscripten_webgl_make_context_current(s.context);
    if (!emscripten_webgl_enable_extension(s.context, "EXT_color_buffer_float"))
      throw gl::GlError(
          "this browser's WebGL2 cannot draw into float framebuffers "
          "(EXT_color_buffer_float)");
    s.width = width;
    s.height = height;
    setCanvasSize();
    s.renderer = std::make_unique<gl::Renderer>();
    s.presenter = std::make_unique<Presenter>();
  });
}

/// Parses scene text (`name` in its messages, as the command line names the file; its mesh
/// and image files under `baseDir` in the page's file system, see illum_asset_paths); keeps
/// it when good — the camera, selection and probe start afresh — else the last good scene
/// stays. Returns 0, or 1 with the located message.
EMSCRIPTEN_KEEPALIVE int illum_load(const char* name, const char* text, const char* baseDir) {
  return guarded([&] {
    auto next = std::make_unique<Scene>(
        parseScene(text, name, baseDir && *baseDir ? baseDir : ".", pageAssets()));
    emscripten_webgl_make_context_current(s.context);
    s.renderer->setScene(*next);
    s.scene = std::move(next);
    s.sceneName = name;
    s.readCamera();
    s.selectedObject = 0;
    s.selectedLight = 0;
    s.probe = Probe{};
    s.picker.reset();
  });
}

/// Sets how frames are drawn: the command line's --model (empty: the scene's), --components
/// (empty: all; "none": no component) and --shading (empty: per-pixel) values, named in
/// messages as those options; returns 0 or 1.
EMSCRIPTEN_KEEPALIVE int illum_set_view(const char* model, const char* components,
                                        const char* shading) {
  return guarded([&] {
    const auto option = [](const char* optionName, auto parse) {
      try {
        return parse();
      } catch (const InputError& e) {
        throw InputError(std::string(optionName) + ": " + e.what());
      }
    };
    gl::DrawOptions d = s.draw;
    d.model.reset();
    if (model && *model) d.model = option("model", [&] { return parseModel(model); });
    // "none" (the page's three boxes unticked) draws black, as the viewer's panel can.
    const std::string list = components && *components ? components : "all";
    d.components = list == "none" ? 0 : option("components", [&] { return parseComponents(list); });
    d.shading = option(
        "shading", [&] { return gl::parseShading(shading && *shading ? shading : "per-pixel"); });
    s.draw = d;
  });
}

/// The decomposition view on (1) or off (0): four views side by side on a canvas four views
/// wide — ambient, diffuse, specular (each alone) and their sum, as `illum decompose`.
EMSCRIPTEN_KEEPALIVE void illum_set_decompose(int on) {
  s.decompose = on != 0;
  setCanvasSize();
}

/// Draws a frame; returns 0 once it is on the canvas, or 1 (see illum_error).
EMSCRIPTEN_KEEPALIVE int illum_draw() {
  return guarded([&] {
    scene();
    emscripten_webgl_make_context_current(s.context);
    if (!s.decompose) return drawView(s.draw.components, 0);
    // illum decompose's panels (src/cpu/figures.cpp): each mask within the chosen components.
    const int masks[4] = {Ambient, Diffuse, Specular, AllComponents};
    for (int k = 0; k < 4; ++k) drawView(masks[k] & s.draw.components, k * s.width);
  });
}

/// Waits until the last frame is complete on the canvas (a one-pixel read: for timings).
EMSCRIPTEN_KEEPALIVE void illum_finish() {
  std::uint8_t pixel[4];
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
}

/// How frames reach the canvas (PageState::Present): 0 drawn directly (default), 1 read back
/// and rounded on the CPU, 2 through the float target and the GPU's to8bit pass (the same
/// bytes: the tests compare them).
EMSCRIPTEN_KEEPALIVE void illum_set_present(int mode) {
  s.present = mode == 1   ? PageState::Present::Cpu
              : mode == 2 ? PageState::Present::Gpu
                          : PageState::Present::Direct;
}

/// The last call's message (empty after a success).
EMSCRIPTEN_KEEPALIVE const char* illum_error() { return s.error.c_str(); }

/// The state as JSON (docs/web.md), valid until the next call.
EMSCRIPTEN_KEEPALIVE const char* illum_state() {
  static std::string text;
  text = stateJson();
  return text.c_str();
}

/// Sets object i's material (the scene format's ranges: every value in [0,1]); returns 0 or 1.
EMSCRIPTEN_KEEPALIVE int illum_set_material(int i, double r, double g, double b, double ambi,
                                            double diff, double spec, double shine, double alpha) {
  return guarded([&] {
    Scene& sc = scene();
    if (i < 0 || i >= static_cast<int>(sc.objects.size()))
      throw InputError("object " + std::to_string(i) + ": the scene has " +
                       std::to_string(sc.objects.size()) + " objects");
    const std::string f = "objects[" + std::to_string(i) + "].material.";
    const double rgb[3] = {r, g, b};
    Material m = sc.objects[static_cast<std::size_t>(i)].material;
    m.color = checked3(rgb, f + "color", 0, 1);
    m.ambi = checked(ambi, f + "ambi", 0, 1);
    m.diff = checked(diff, f + "diff", 0, 1);
    m.spec = checked(spec, f + "spec", 0, 1);
    m.shine = checked(shine, f + "shine", 0, 1);
    m.alpha = checked(alpha, f + "alpha", 0, 1);
    sc.objects[static_cast<std::size_t>(i)].material = m;
    if (s.probe.active) refreshProbe();
  });
}

/// Sets light i: its position and its ambient, diffuse and specular colours (the scene
/// format's ranges); returns 0 or 1.
EMSCRIPTEN_KEEPALIVE int illum_set_light(int i, double x, double y, double z, double ar, double ag,
                                         double ab, double dr, double dg, double db, double sr,
                                         double sg, double sb) {
  return guarded([&] {
    Scene& sc = scene();
    if (i < 0 || i >= static_cast<int>(sc.lights.size()))
      throw InputError("light " + std::to_string(i) + ": the scene has " +
                       std::to_string(sc.lights.size()) + " lights");
    const std::string f = "lights[" + std::to_string(i) + "].";
    const double p[3] = {x, y, z}, a[3] = {ar, ag, ab}, d[3] = {dr, dg, db}, sp[3] = {sr, sg, sb};
    PointLight L = sc.lights[static_cast<std::size_t>(i)];
    L.position = checked3(p, f + "position", -detail::kMaxCoordinate, detail::kMaxCoordinate);
    L.ambient = checked3(a, f + "ambient", 0, detail::kMaxLightValue);
    L.diffuse = checked3(d, f + "diffuse", 0, detail::kMaxLightValue);
    L.specular = checked3(sp, f + "specular", 0, detail::kMaxLightValue);
    sc.lights[static_cast<std::size_t>(i)] = L;
    if (s.probe.active) refreshProbe();
  });
}

/// Places the camera at (theta, phi, dist) about target (tx, ty, tz) (libg3x's spherical
/// coordinates, model.md §6); returns 0 or 1.
EMSCRIPTEN_KEEPALIVE int illum_set_camera(double theta, double phi, double dist, double tx,
                                          double ty, double tz) {
  return guarded([&] {
    Scene& sc = scene();
    const double t[3] = {tx, ty, tz};
    const float th = checked(theta, "camera.theta", -1e6, 1e6);
    const float ph = checked(phi, "camera.phi", -1e6, 1e6);
    const float d = checked(dist, "camera.dist", detail::kMinLength, detail::kMaxLength);
    sc.camera.target =
        checked3(t, "camera.target", -detail::kMaxCoordinate, detail::kMaxCoordinate);
    s.theta = th;
    s.phi = ph;
    s.dist = d;
    s.applyCamera();
    if (s.probe.active) refreshProbe();
  });
}

/// Sets the background colour (each channel in [0,1]); returns 0 or 1.
EMSCRIPTEN_KEEPALIVE int illum_set_background(double r, double g, double b) {
  return guarded([&] {
    const double c[3] = {r, g, b};
    scene().background = checked3(c, "background", 0, 1);
  });
}

/// Selects the object whose material the page's sliders show, and the light that the keys,
/// the mouse in light mode and the probe's arrows use; out-of-range values are clamped.
EMSCRIPTEN_KEEPALIVE void illum_select(int object, int light) {
  if (!s.scene) return;
  const int objects = static_cast<int>(s.scene->objects.size());
  const int lights = static_cast<int>(s.scene->lights.size());
  s.selectedObject = objects ? std::max(0, std::min(object, objects - 1)) : 0;
  s.selectedLight = lights ? std::max(0, std::min(light, lights - 1)) : 0;
}

/// Probes the surface point under canvas pixel position (x, y) (CSS pixels from the canvas's
/// top-left corner; in the decomposition view, within any of the four views); returns 1 when
/// a surface was hit, 0 otherwise (the probe is then off).
EMSCRIPTEN_KEEPALIVE int illum_probe(double x, double y) {
  if (!s.scene) return 0;
  return probeAt(s.decompose ? std::fmod(x, static_cast<double>(s.width)) : x, y) ? 1 : 0;
}

}  // extern "C"
