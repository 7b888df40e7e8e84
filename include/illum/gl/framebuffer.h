#pragma once
// Offscreen framebuffers: where the OpenGL renderer draws a picture to read it back, or to
// copy it into a window.

#include "illum/image.h"

namespace illum::gl {

/// How a framebuffer keeps its colour.
enum class ColorFormat {
  Float,  ///< RGBA32F: the renderer's own, unclamped until the 8-bit conversion (to8bit)
  Rgba8,  ///< RGBA8: as a window keeps legacy OpenGL 1.x drawing (libg3x: the same rounding
          ///< and blending as in its window)
};

/// An offscreen framebuffer (colour in `format`, 24-bit depth) of the given size.
class Framebuffer {
 public:
  /// Makes and binds a width x height framebuffer; throws GlError when the driver cannot.
  Framebuffer(int width, int height, ColorFormat format = ColorFormat::Float);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;
  /// Binds it as the draw and read framebuffer.
  void bind();
  /// Reads the colour back, row 0 at the top, as linear floats.
  Image read() const;
  /// Reads the colour back, row 0 at the top, in 8 bits as the driver converts it (for an Rgba8
  /// framebuffer: its bytes as they are).
  Image8 read8() const;
  /// Copies the colour into the window's framebuffer with its lower-left corner at (x, y).
  void blitToWindow(int x, int y) const;

 private:
  unsigned fbo_ = 0, color_ = 0, depth_ = 0;
  int width_, height_;
};

/// The lower-left width x height pixels of the framebuffer bound for reading, as 8-bit RGB,
/// row 0 at the top.
Image8 readPixels8(int width, int height);

}  // namespace illum::gl
