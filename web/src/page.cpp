// The web page's entry points (docs/web.md), called from web/site/illum-page.js: make the
// WebGL2 context on the canvas, parse a scene with the core's reader, draw it with the OpenGL
// renderer. A frame is drawn into a float framebuffer, converted to 8 bits by the same
// to8bit as the command line (docs/model.md §7), and copied onto the canvas.

#include <GLES3/gl3.h>
#include <emscripten/emscripten.h>
#include <emscripten/html5.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "illum/error.h"
#include "illum/gl/context.h"
#include "illum/gl/framebuffer.h"
#include "illum/gl/renderer.h"
#include "illum/image.h"
#include "illum/model.h"
#include "illum/scene_file.h"

namespace {

// What the page holds between calls.
struct Page {
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context = 0;
  int width = 0, height = 0;
  std::unique_ptr<illum::gl::Renderer> renderer;
  std::unique_ptr<illum::Scene> scene;  // the last good scene
  std::string error;                    // the last call's message
  GLuint texture = 0, readFbo = 0;      // the 8-bit picture, copied onto the canvas
};
Page page;

// Runs f; returns 0, or 1 with the message kept for illum_error().
template <class F>
int guarded(F f) {
  try {
    f();
    page.error.clear();
    return 0;
  } catch (const std::exception& e) {
    page.error = e.what();
    return 1;
  }
}

// Copies an 8-bit picture (row 0 at the top) onto the canvas through an RGBA8 texture.
void present(const illum::Image8& img) {
  const std::size_t w = static_cast<std::size_t>(img.width),
                    h = static_cast<std::size_t>(img.height);
  std::vector<std::uint8_t> rgba(w * h * 4);
  for (std::size_t y = 0; y < h; ++y)  // OpenGL's row 0 is the bottom
    for (std::size_t x = 0; x < w; ++x) {
      const std::uint8_t* p = &img.rgb[((h - 1 - y) * w + x) * 3];
      std::uint8_t* q = &rgba[(y * w + x) * 4];
      q[0] = p[0], q[1] = p[1], q[2] = p[2], q[3] = 255;
    }
  if (page.texture == 0) {
    glGenTextures(1, &page.texture);
    glGenFramebuffers(1, &page.readFbo);
  }
  glBindTexture(GL_TEXTURE_2D, page.texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               rgba.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, page.readFbo);
  glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, page.texture, 0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, img.width, img.height, 0, 0, img.width, img.height, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace

extern "C" {

/// Makes the WebGL2 context on the canvas #illum-canvas (width x height pixels, kept between
/// frames) and the renderer; returns 0, or 1 (see illum_error).
EMSCRIPTEN_KEEPALIVE int illum_start(int width, int height) {
  return guarded([&] {
    if (width <= 0 || height <= 0)
      throw illum::InputError("image size must be positive, got " + std::to_string(width) + "x" +
                              std::to_string(height));
    EmscriptenWebGLContextAttributes a;
    emscripten_webgl_init_context_attributes(&a);
    a.majorVersion = 2;
    a.minorVersion = 0;
    a.alpha = false;
    a.depth = false;      // the renderer draws into its own framebuffer
    a.antialias = false;  // a blit needs a single-sampled canvas
    a.preserveDrawingBuffer = true;
    page.context = emscripten_webgl_create_context("#illum-canvas", &a);
    if (page.context <= 0) throw illum::gl::GlError("this browser gives no WebGL2 context");
    emscripten_webgl_make_context_current(page.context);
    if (!emscripten_webgl_enable_extension(page.context, "EXT_color_buffer_float"))
      throw illum::gl::GlError(
          "this browser's WebGL2 cannot draw into float framebuffers "
          "(EXT_color_buffer_float)");
    emscripten_set_canvas_element_size("#illum-canvas", width, height);
    page.width = width;
    page.height = height;
    page.renderer = std::make_unique<illum::gl::Renderer>();
  });
}

/// Parses scene text (`name` in its messages, as the command line names the file); keeps it
/// when good, else the last good scene stays. Returns 0, or 1 with the located message.
EMSCRIPTEN_KEEPALIVE int illum_load(const char* name, const char* text) {
  return guarded([&] {
    auto scene = std::make_unique<illum::Scene>(illum::parseScene(text, name, "."));
    page.renderer->setScene(*scene);
    page.scene = std::move(scene);
  });
}

/// Draws the scene with the command line's --model (empty: the scene's), --components and
/// --shading values; returns 0 once the frame is on the canvas, or 1 (see illum_error).
EMSCRIPTEN_KEEPALIVE int illum_draw(const char* model, const char* components,
                                    const char* shading) {
  return guarded([&] {
    if (!page.scene) throw illum::InputError("no scene loaded");
    illum::gl::DrawOptions d;
    d.width = page.width;
    d.height = page.height;
    // The URL's parameters, named in their messages as the command line names its options.
    const auto option = [](const char* name, auto parse) {
      try {
        return parse();
      } catch (const illum::InputError& e) {
        throw illum::InputError(std::string(name) + ": " + e.what());
      }
    };
    if (model && *model) d.model = option("model", [&] { return illum::parseModel(model); });
    d.components = option("components", [&] {
      return illum::parseComponents(components && *components ? components : "all");
    });
    d.shading = option("shading", [&] {
      return illum::gl::parseShading(shading && *shading ? shading : "per-pixel");
    });
    emscripten_webgl_make_context_current(page.context);
    illum::gl::Framebuffer fb(page.width, page.height);
    fb.bind();
    page.renderer->draw(*page.scene, d);
    present(illum::to8bit(fb.read()));
  });
}

/// The last call's message (empty after a success).
EMSCRIPTEN_KEEPALIVE const char* illum_error() { return page.error.c_str(); }

}  // extern "C"
