// The web page's ray-traced view (docs/web.md): the page's scene drawn by the CPU renderer's
// own tracer (illum/tracer.h) on the core's portable BVH (illum/portable_render.h), so that what
// only the CPU renderer draws — shadows, soft shadows, mirrors, refraction, textures, bump and
// normal maps, supersampling — is on the page with the pixels of `illum render`. The picture
// is rounded by to8bit (docs/model.md §7) and written onto the canvas as bytes.

#include <emscripten/emscripten.h>
#include <emscripten/html5.h>

#include <exception>

#include "illum/error.h"
#include "illum/image.h"
#include "illum/model.h"
#include "illum/portable_render.h"
#include "illum/render_options.h"
#include "page_state.h"

namespace illum::web {
namespace {

// Traces one view of the page's size with a component mask into the canvas at column x0.
void traceView(int components, int x0) {
  PageState& s = page();
  RenderOptions o(s.width, s.height);
  o.model = s.draw.model;
  o.components = components;
  s.presenter->bytesToCanvas(to8bit(renderPortable(*s.scene, o)), x0);
}

}  // namespace
}  // namespace illum::web

using namespace illum;
using namespace illum::web;

extern "C" {

/// Ray-traces the page's scene as `illum render` does (with the page's model and components,
/// the scene's raytrace settings and overlays; the decomposition view's four panels when it is
/// on) and writes it onto the canvas; blocks until done. Returns 0, or 1 (see illum_error).
EMSCRIPTEN_KEEPALIVE int illum_draw_traced() {
  return guarded([] {
    PageState& s = page();
    if (!s.scene) throw InputError("no scene loaded");
    emscripten_webgl_make_context_current(s.context);
    if (!s.decompose) return traceView(s.draw.components, 0);
    // illum decompose's panels (src/cpu/figures.cpp): each mask within the chosen components.
    const int masks[4] = {Ambient, Diffuse, Specular, AllComponents};
    for (int k = 0; k < 4; ++k) traceView(masks[k] & s.draw.components, k * s.width);
  });
}

}  // extern "C"
