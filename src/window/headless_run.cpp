// The one headless runner (illum/window/headless_run.h).

#include "illum/window/headless_run.h"

#include <epoxy/gl.h>

#include <cerrno>
#include <cstdlib>
#include <memory>

#include "illum/error.h"
#include "illum/gl/framebuffer8.h"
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
  std::unique_ptr<gl::Framebuffer> floats;
  std::unique_ptr<gl::Framebuffer8> bytes;
  if (run.area == DrawingArea::Float)
    floats = std::make_unique<gl::Framebuffer>(run.width, run.height);
  else
    bytes = std::make_unique<gl::Framebuffer8>(run.width, run.height);
  auto bind = [&] { floats ? floats->bind() : bytes->bind(); };
  bind();
  if (run.start) run.start();
  for (int i = 0; i < run.frames; ++i) {
    bind();
    if (!run.frame(i)) break;
  }
  glFinish();
  writePng(floats ? to8bit(floats->read()) : bytes->read(), run.snapshot);
  if (run.finish) run.finish();
}

}  // namespace illum::window
