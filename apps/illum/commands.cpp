// The `illum` subcommands: render, figure, decompose.

#include "commands.h"

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "illum/cpu/figures.h"
#include "illum/cpu/render.h"
#include "illum/error.h"
#include "illum/gl/context.h"
#include "illum/gl/headless.h"
#include "illum/gl/renderer.h"
#include "illum/image.h"
#include "illum/io/image_file.h"
#include "illum/io/output_file.h"
#include "illum/io/scene_files.h"
#include "illum/scene_file.h"

namespace illum::app {
namespace {

// A usage error: a bad option value or a bad combination of options (exit code 2).
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& m) : std::runtime_error(m) {}
};

extern "C" void onSignal(int) {
  // Async-signal-safe only: unlink, write, _exit. The picture being written has no name yet
  // (or its temporary name is removed here), so nothing is left behind.
  discardUnfinishedOutputs();
  static const char msg[] = "\nillum: interrupted; no output written\n";
  ssize_t ignored = ::write(STDERR_FILENO, msg, sizeof msg - 1);
  (void)ignored;
  _exit(130);
}

// Bytes a picture of w x h takes at `perPixel` bytes each, against --max-memory.
void checkMemory(const ImageArgs& a, double perPixel, const char* what) {
  const double bytes = perPixel * a.width * a.height;
  const double limit = static_cast<double>(a.maxMemoryMiB) * (1 << 20);
  if (bytes > limit) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%s of %dx%d needs about %.0f MiB of memory, more than --max-memory (%lld MiB)",
                  what, a.width, a.height, bytes / (1 << 20), a.maxMemoryMiB);
    throw UsageError(buf);
  }
}

// Turns the shared options into RenderOptions (CLI11 has checked each value's range).
RenderOptions renderOptions(const ImageArgs& a) {
  RenderOptions o;
  o.width = a.width;
  o.height = a.height;
  if (!a.model.empty()) o.model = parseModel(a.model);
  o.components = parseComponents(a.components);
  o.progress = !a.quiet;
  if (a.spp > 0) o.samples = a.spp;
  return o;
}

void wrote(const ImageArgs& a, int w, int h) {
  if (!a.quiet && isatty(STDERR_FILENO) && a.output != "-")
    std::fprintf(stderr, "illum: wrote %s (%dx%d)\n", a.output.c_str(), w, h);
}

void save(const Image& img, const ImageArgs& a) {
  writePng(to8bit(img, a.srgb), a.output);
  wrote(a, img.width, img.height);
}

// Refuses an output that would replace one of the command's own inputs.
void checkOutputIsNotInput(const ImageArgs& a, const std::vector<std::string>& inputs) {
  for (const std::string& in : inputs)
    if (sameFile(a.output, in))
      throw UsageError(
          "-o " + a.output + " is " +
          (in == inputs.front() ? "the scene file" : "a file the scene reads (" + in + ")") +
          " itself; choose another output name");
}

Scene load(const std::string& path, const ImageArgs& a) {
  if (sameFile(a.output, path))
    throw UsageError("-o " + a.output + " is the scene file itself; choose another output name");
  Scene scene = loadScene(path, static_cast<std::size_t>(a.maxInputMiB) << 20);
  checkOutputIsNotInput(a, scene.sourceFiles);
  return scene;
}

// The CPU renderer's picture, written as it is rendered (illum::renderPng): a poster of
// 32768 x 32768 needs one band of memory, not 13 GB.
void renderStreaming(const Scene& scene, const RenderOptions& o, const ImageArgs& a) {
  renderPng(scene, o, a.output, a.srgb);
  wrote(a, a.width, a.height);
}

template <class F>
int guarded(F&& f) {
  try {
    f();
    return 0;
  } catch (const Interrupted&) {
    std::fprintf(stderr, "\nillum: interrupted; no output written\n");
    return 130;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "illum: %s\n", e.what());
    return 2;
  } catch (const Error& e) {  // bad input, no OpenGL, a back end's failure (illum/error.h)
    std::fprintf(stderr, "illum: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "illum: out of memory\n");
    return 1;
  } catch (const std::exception& e) {  // not illum's own: a bug (README, "Exit codes")
    std::fprintf(stderr, "illum: internal error: %s\n", e.what());
    return 3;
  }
}

}  // namespace

void installSignalHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
  signal(SIGXFSZ, SIG_IGN);
}

int render(const std::string& scenePath, const ImageArgs& args) {
  return guarded([&] {
    const RenderOptions o = renderOptions(args);
    const bool gl = args.renderer == "gl";
    const gl::Shading shading = gl::parseShading(args.shading);
    if (!gl && shading != gl::Shading::PerPixel)
      throw UsageError(
          "--shading per-vertex needs --renderer gl (the CPU renderer shades per pixel)");
    if (gl && o.samples && *o.samples > 1)
      throw UsageError(
          "--spp needs the CPU renderer (the OpenGL renderer draws one sample per pixel)");
    // OpenGL draws the whole picture at once: RGBA and depth in GL, floats and bytes here.
    if (gl) checkMemory(args, 23.0, "an OpenGL picture");
    const Scene scene = load(scenePath, args);
    if (gl && !args.quiet)
      for (const std::string& note : gl::glOmissions(scene))
        std::fprintf(stderr, "illum: note: %s\n", note.c_str());
    if (gl)
      save(gl::renderGl(scene, o, shading), args);  // one picture: a context for it
    else
      renderStreaming(scene, o, args);
  });
}

int figure(const std::string& name, const ImageArgs& args) {
  return guarded([&] {
    ImageArgs a = args;
    if (name == "shine") {
      if (!a.widthSet) a.width = 1600;
      if (!a.heightSet) a.height = 600;
      checkMemory(a, 15.0, "the shine figure");
      save(shineFigure(renderOptions(a)), a);
    } else if (name == "falloff") {
      if (!a.widthSet) a.width = 900;
      if (!a.heightSet) a.height = 600;
      checkMemory(a, 15.0, "the falloff plot");
      save(falloffPlot(a.width, a.height), a);
    } else {
      throw UsageError("unknown figure \"" + name + "\"; expected one of: shine, falloff");
    }
  });
}

int decompose(const std::string& scenePath, const ImageArgs& args) {
  return guarded([&] {
    ImageArgs a = args;
    if (!a.widthSet) a.width = 400;
    if (!a.heightSet) a.height = 300;
    // Four panels of w x h, each rendered whole, and the picture that holds them.
    checkMemory(a, 4 * (12.0 + 4.0) + 4 * 15.0, "a decomposition");
    const RenderOptions o = renderOptions(a);
    const Scene scene = load(scenePath, a);
    save(decomposition(scene, o), a);
  });
}

}  // namespace illum::app
