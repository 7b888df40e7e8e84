#pragma once
// The one headless runner of the front ends that draw without a window (the program API's
// ILLUM_SNAPSHOT / ILLUM_FRAMES, the libg3x layer's G3X_SNAPSHOT / G3X_FRAMES): a headless
// context, an offscreen drawing area, N frames, the picture written as PNG at the end.

#include <functional>
#include <string>

#include "illum/gl/context.h"
#include "illum/gl/framebuffer.h"

namespace illum::window {

/// The largest frame count of a headless run.
constexpr int kMaxHeadlessFrames = 1000000;

/// The frame count of a headless run from the environment variable `name`: `fallback` when it
/// is unset or empty, otherwise a decimal integer from `min` to kMaxHeadlessFrames; throws
/// InputError `NAME must be an integer from MIN to 1000000, got "VALUE"` otherwise.
int headlessFrames(const char* name, int min, int fallback);

/// One headless run.
struct HeadlessRun {
  gl::Profile profile = gl::Profile::Core;
  /// The drawing area: floats for the renderer (illum::Program), bytes for legacy drawing
  /// (libg3x), as its window would keep it.
  gl::ColorFormat area = gl::ColorFormat::Float;
  int width = 0, height = 0;       ///< the drawing area, in pixels (positive)
  int frames = 1;                  ///< how many times frame() is called (at most)
  std::string snapshot;            ///< the PNG written at the end
  std::function<void()> start;     ///< once, the area bound (make GPU objects, init)
  std::function<bool(int)> frame;  ///< draws frame i, the area bound; false: the last one
  std::function<void()> finish;    ///< after the picture is written, the context alive
};

/// Runs it: the context, the drawing area bound, start(), frame(0..frames-1) until one
/// returns false, the area written to `snapshot` (PNG, written whole or not at all), finish().
/// Throws GlError (no context) and InputError (the picture cannot be written).
void runHeadless(const HeadlessRun& run);

}  // namespace illum::window
