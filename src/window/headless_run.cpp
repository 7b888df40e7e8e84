// The one headless runner (illum/window/headless_run.h).

#include "illum/window/headless_run.h"

#include <epoxy/gl.h>

#include <cerrno>
#include <cstdlib>
#include <memory>

#include "illum/error.h"
#include "illum/gl/renderer.h"  // gl::Framebuffer
#include "illum/io/image_file.h"

namespace illum::window {

int headlessFrames(const char* name, int min, int fallback) {
  const char* f = std::getenv(name);
  if (!f || !*f) return fallback;
  char* end = nullptr;
  errno = 0;
  const long n = std::strtol(f, &end, 10);
  if (*end || errno || n < min || n > kMaxHeadlessFrames)
    throw InputError(std::string(name) + " must be an integer from " + std::to_string(min) +
                     " to " + std::to_string(kMaxHeadlessFrames) + ", got \"" + f + "\"");
  return static_cast<int>(n);
}

void runHeadless(const HeadlessRun& run) {
  auto context = gl::createHeadlessContext(run.profile);
  gl::Framebuffer fb(run.width, run.height, run.area);
  if (run.start) run.start();
  for (int i = 0; i < run.frames; ++i) {
    fb.bind();
    if (!run.frame(i)) break;
  }
  glFinish();
  writePng(run.area == gl::ColorFormat::Float ? to8bit(fb.read()) : fb.read8(), run.snapshot);
  if (run.finish) run.finish();
}

}  // namespace illum::window
