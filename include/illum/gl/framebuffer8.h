#pragma once
// An 8-bit drawing area (RGBA8 colour + depth), as a window's framebuffer holds a legacy
// OpenGL 1.x drawing (the libg3x layer: the same rounding and blending as in a window), and
// the 8-bit readback of the bound framebuffer. The renderer's own is gl::Framebuffer (floats).

#include "illum/image.h"

namespace illum::gl {

/// An offscreen RGBA8 + 24-bit depth framebuffer, bound when made.
class Framebuffer8 {
 public:
  /// Makes and binds a width x height framebuffer; throws GlError when the driver cannot.
  Framebuffer8(int width, int height);
  ~Framebuffer8();
  Framebuffer8(const Framebuffer8&) = delete;
  Framebuffer8& operator=(const Framebuffer8&) = delete;
  /// Binds it as the draw and read framebuffer.
  void bind();
  /// Its colour, row 0 at the top.
  Image8 read() const;

 private:
  unsigned fbo_ = 0, color_ = 0, depth_ = 0;
  int width_, height_;
};

/// The lower-left width x height pixels of the framebuffer bound for reading, as 8-bit RGB,
/// row 0 at the top.
Image8 readPixels8(int width, int height);

}  // namespace illum::gl
