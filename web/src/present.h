#pragma once
// How a frame reaches the canvas (docs/web.md): the renderer draws into a float texture, and
// a pass on the GPU writes each pixel as the command line's to8bit rounds it (docs/model.md
// §7), so the canvas holds the bytes `illum render` would write, without reading the frame
// back. The CPU path (read the floats back, to8bit, copy the bytes up) gives the same bytes;
// the tests compare the two.

#include <GLES3/gl3.h>

#include "illum/image.h"

namespace illum::web {

/// The float target a view is drawn into, and its way onto the canvas.
class Presenter {
 public:
  /// Compiles the conversion pass; throws gl::GlError with the driver's log if it fails.
  Presenter();
  ~Presenter();
  Presenter(const Presenter&) = delete;
  Presenter& operator=(const Presenter&) = delete;

  /// Makes (or keeps) a width x height float target and binds it for the renderer.
  void bindTarget(int width, int height);
  /// Converts the target's pixels on the GPU and writes them into the canvas at column x0.
  void toCanvas(int x0);
  /// The target's pixels through the CPU: read back as floats, to8bit (row 0 at the top).
  Image8 readBack() const;
  /// Writes an 8-bit picture (row 0 at the top) into the canvas at column x0.
  void bytesToCanvas(const Image8& img, int x0);

 private:
  int width_ = 0, height_ = 0;
  GLuint fbo_ = 0, colour_ = 0, depth_ = 0;  // the float target
  GLuint program_ = 0, vao_ = 0;
  GLint offset_ = -1;
  GLuint bytes_ = 0, bytesFbo_ = 0;  // the CPU path's texture
};

}  // namespace illum::web
