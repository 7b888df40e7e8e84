// Fuzz harness: the OpenGL renderer, headless through EGL (one illum::gl::HeadlessRenderer,
// its context and shaders, for the whole run). An input that starts with '{' (after blanks) is JSON
// text; any other input is read as choices of the scene generator (scene_generator.h). The scene is
// parsed, its work bounded (fuzz_scene_common.h) and drawn at 8x8, per pixel or per vertex (from
// the input's hash), as `illum render --renderer gl` does.
//
// When no OpenGL context can be made at all (no EGL), the harness says so once and accepts
// every input: that is the machine, not a finding. A GlError after a first successful frame
// is a finding.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "fuzz_scene_common.h"
#include "illum/gl/context.h"
#include "illum/gl/headless.h"
#include "illum/gl/renderer.h"
#include "scene_generator.h"

namespace {

bool looksLikeJson(const std::uint8_t* data, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == ' ' || data[i] == '\t' || data[i] == '\n' || data[i] == '\r') continue;
    return data[i] == '{';
  }
  return false;
}

// The harness's renderer, made once per process; null when OpenGL does not work here.
illum::gl::HeadlessRenderer* headless() {
  static const std::unique_ptr<illum::gl::HeadlessRenderer> renderer =
      []() -> std::unique_ptr<illum::gl::HeadlessRenderer> {
    try {
      auto r = std::make_unique<illum::gl::HeadlessRenderer>();
      (void)r->render(illum::Scene{}, illum::RenderOptions(8, 8));
      return r;
    } catch (const illum::gl::GlError& e) {
      std::fprintf(stderr, "fuzz_scene_gl: no OpenGL context (%s); every input is accepted\n",
                   e.what());
      return nullptr;
    }
  }();
  return renderer.get();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  illum::gl::HeadlessRenderer* renderer = headless();
  if (size > (1u << 20) || !renderer) return 0;
  const std::string text = looksLikeJson(data, size)
                               ? std::string(reinterpret_cast<const char*>(data), size)
                               : illum_fuzz::generateScene(data, size < 4096 ? size : 4096);
  if (illum_fuzz::envFlag("ILLUM_FUZZ_PRINT")) std::fprintf(stderr, "%s\n", text.c_str());
  const std::uint32_t hash = illum_fuzz::inputHash(data, size);
  illum::Scene scene;
  if (!illum_fuzz::parseSceneText(text, scene)) return 0;
  illum::RenderOptions options = illum_fuzz::optionsFor(hash);
  if (!illum_fuzz::boundWork(scene, options)) return 0;
  options.samples.reset();  // the OpenGL renderer draws one sample per pixel
  const illum::gl::Shading shading =
      (hash >> 12) % 2 ? illum::gl::Shading::PerVertex : illum::gl::Shading::PerPixel;
  illum_fuzz::expectingInputErrors([&] {
    (void)illum::gl::glOmissions(scene);
    (void)renderer->render(scene, options, shading);
  });
  return 0;
}
