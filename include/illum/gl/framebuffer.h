#pragma once
// Offscreen framebuffers: where the OpenGL renderer draws a picture to read it back, or to
// copy it into a window.

#include "illum/image.h"

namespace illum::gl {

/// An offscreen framebuffer (float colour + depth) of the given size, bound while alive.
class Framebuffer {
 public:
  /// Makes and binds a width x height framebuffer; throws GlError when the driver cannot.
  Framebuffer(int width, int height);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;
  /// Binds it as the draw and read framebuffer.
  void bind();
  /// Reads the colour back, row 0 at the top, as linear floats.
  Image read() const;
  /// Copies the colour into the window's framebuffer with its lower-left corner at (x, y).
  void blitToWindow(int x, int y) const;

 private:
  unsigned fbo_ = 0, color_ = 0, depth_ = 0;
  int width_, height_;
};

}  // namespace illum::gl
