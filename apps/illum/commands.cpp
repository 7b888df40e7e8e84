// The `illum` subcommands: render, figure, decompose.

#include "commands.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>

#include "illum/error.h"
#include "illum/figures.h"
#include "illum/gl/context.h"
#include "illum/gl/renderer.h"
#include "illum/image.h"
#include "illum/scene_file.h"

namespace illum::app {
namespace {

std::atomic<bool> gInterrupted{false};

extern "C" void onSignal(int) { gInterrupted = true; }

// Turns the shared options into RenderOptions; throws InputError on bad values.
RenderOptions renderOptions(const ImageArgs& a) {
  RenderOptions o;
  if (a.width <= 0 || a.width > 32768)
    throw InputError("--width must be in [1, 32768], got " + std::to_string(a.width));
  if (a.height <= 0 || a.height > 32768)
    throw InputError("--height must be in [1, 32768], got " + std::to_string(a.height));
  o.width = a.width;
  o.height = a.height;
  if (!a.model.empty()) o.model = parseModel(a.model);
  o.components = parseComponents(a.components);
  o.progress = !a.quiet;
  if (a.spp < 0 || a.spp > 65536) throw InputError("--spp must be in [1, 65536], got " + std::to_string(a.spp));
  if (a.spp > 0) o.samples = a.spp;
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  o.cancelled = [] { return gInterrupted.load(std::memory_order_relaxed); };
  return o;
}

void save(const Image& img, const ImageArgs& a) {
  writePng(to8bit(img, a.srgb), a.output);
  if (!a.quiet && isatty(STDERR_FILENO))
    std::fprintf(stderr, "illum: wrote %s (%dx%d)\n", a.output.c_str(), img.width, img.height);
}

template <class F>
int guarded(F&& f) {
  try {
    f();
    return 0;
  } catch (const Interrupted&) {
    std::fprintf(stderr, "\nillum: interrupted; no output written\n");
    return 130;
  } catch (const gl::GlError& e) {
    std::fprintf(stderr, "illum: %s\n", e.what());
    return 1;
  } catch (const InputError& e) {
    std::fprintf(stderr, "illum: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "illum: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "illum: internal error: %s\n", e.what());
    return 3;
  }
}

}  // namespace

int render(const std::string& scenePath, const ImageArgs& args) {
  return guarded([&] {
    const RenderOptions o = renderOptions(args);
    const bool gl = args.renderer == "gl";
    if (!gl && args.renderer != "cpu" && args.renderer != "rt")
      throw InputError("unknown renderer \"" + args.renderer + "\"; expected one of: cpu, gl");
    const gl::Shading shading = gl::parseShading(args.shading);
    if (!gl && shading != gl::Shading::PerPixel)
      throw InputError("--shading per-vertex needs --renderer gl (the CPU renderer shades per pixel)");
    if (gl && o.samples && *o.samples > 1)
      throw InputError("--spp needs the CPU renderer (the OpenGL renderer draws one sample per pixel)");
    const Scene scene = loadScene(scenePath);
    if (gl && !args.quiet)
      for (const std::string& note : gl::glOmissions(scene)) std::fprintf(stderr, "illum: note: %s\n", note.c_str());
    save(gl ? gl::renderGl(scene, o, shading) : illum::render(scene, o), args);
  });
}

int figure(const std::string& name, const ImageArgs& args) {
  return guarded([&] {
    ImageArgs a = args;
    if (name == "shine") {
      if (!a.widthSet) a.width = 1600;
      if (!a.heightSet) a.height = 600;
      save(shineFigure(renderOptions(a)), a);
    } else if (name == "falloff") {
      if (!a.widthSet) a.width = 900;
      if (!a.heightSet) a.height = 600;
      renderOptions(a);  // validates the size
      save(falloffPlot(a.width, a.height), a);
    } else {
      throw InputError("unknown figure \"" + name + "\"; expected one of: shine, falloff");
    }
  });
}

int decompose(const std::string& scenePath, const ImageArgs& args) {
  return guarded([&] {
    ImageArgs a = args;
    if (!a.widthSet) a.width = 400;
    if (!a.heightSet) a.height = 300;
    const RenderOptions o = renderOptions(a);
    const Scene scene = loadScene(scenePath);
    save(decomposition(scene, o), a);
  });
}

}  // namespace illum::app
