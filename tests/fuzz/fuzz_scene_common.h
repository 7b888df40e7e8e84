#pragma once
// The scene harnesses' common path: JSON text -> illum::parseScene -> the work bounded ->
// an 8x8 render (CPU on Embree and on the portable BVH, or OpenGL headless).
//
// The format allows scenes that are slow by design (65536 samples per pixel, 65536 shadow rays
// per light, 4096-segment spheres of 17 M triangles). So that a timeout means a hang and not a
// large legal scene, the harness bounds that work after parsing: at most 16 samples per pixel
// and 16 shadow rays per area light, and no render when the meshes hold more than 2 M
// triangles in all. The reader tessellates while it parses, and a 4096-segment sphere takes
// longer than the fuzzer's 10 s under the sanitizers; texts that ask for a "resolution" above
// 1024 are therefore skipped before parsing (a textual check: it can only skip inputs). The
// recursion depth is left as written (an exponential ray tree there is a finding).
// Everything else the reader accepts is rendered as it is.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_common.h"
#include "illum/cpu/figures.h"
#include "illum/cpu/render.h"
#include "illum/io/scene_files.h"
#include "illum/portable_render.h"
#include "illum/scene.h"
#include "illum/scene_file.h"

#ifndef ILLUM_FUZZ_SCENE_DIR
#define ILLUM_FUZZ_SCENE_DIR "."
#endif

namespace illum_fuzz {

constexpr int kMaxSamples = 16;                 // per pixel and per area light
constexpr std::size_t kMaxTriangles = 2000000;  // in all meshes

/// The folder scene paths (textures, meshes) are relative to: the project's scenes/.
inline const char* sceneDir() { return ILLUM_FUZZ_SCENE_DIR; }

constexpr double kMaxResolution = 1024;  // in the text, see above

/// True when the text has a "resolution" key whose number is above kMaxResolution.
inline bool asksForHugeTessellation(const std::string& text) {
  const std::string key = "\"resolution\"";
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) {
    std::size_t i = at + key.size();
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' ||
                               text[i] == '\r' || text[i] == ':'))
      ++i;
    if (i < text.size() && std::strtod(text.c_str() + i, nullptr) > kMaxResolution) return true;
  }
  return false;
}

/// Parses the text; false when the reader refuses it (InputError) or when it asks for a
/// tessellation too large for the fuzzer's time limit.
inline bool parseSceneText(const std::string& text, illum::Scene& scene) {
  if (asksForHugeTessellation(text)) return false;
  return expectingInputErrors(
      [&] { scene = illum::parseScene(text, "fuzz.json", sceneDir(), illum::fileAssets()); });
}

/// Bounds the work of a parsed scene (see above); false when it is too large to render.
inline bool boundWork(illum::Scene& scene, illum::RenderOptions& options) {
  std::size_t triangles = 0;
  for (const illum::Object& o : scene.objects) triangles += o.mesh.triangles.size();
  if (triangles > kMaxTriangles) return false;
  for (illum::PointLight& l : scene.lights) l.samples = std::min(l.samples, kMaxSamples);
  options.samples = std::min(std::max(scene.raytrace.samples, 1), kMaxSamples);
  return true;
}

/// A small deterministic hash of the input, to vary the secondary choices (model override,
/// components, decomposition) from input to input without spending input bytes on them.
inline std::uint32_t inputHash(const std::uint8_t* data, std::size_t size) {
  std::uint32_t h = 2166136261u;
  for (std::size_t i = 0; i < size; ++i) h = (h ^ data[i]) * 16777619u;
  return h;
}

/// The render options of an input: 8x8, and now and then a model override or a component mask.
inline illum::RenderOptions optionsFor(std::uint32_t hash) {
  illum::RenderOptions o(8, 8);
  if ((hash >> 4) % 4 == 0) o.model = static_cast<illum::Model>((hash >> 6) % 4);
  if ((hash >> 8) % 4 == 0)
    o.components = 1 + static_cast<int>((hash >> 10) % 7);  // a non-empty mask
  return o;
}

/// Parses, bounds and renders with the CPU renderer, on Embree and on the core's portable BVH
/// (the web page's tracer), and, for one input in 16, the decomposition figure (four renders).
/// Prints the text first when ILLUM_FUZZ_PRINT is set.
inline void renderCpu(const std::string& text, std::uint32_t hash) {
  if (envFlag("ILLUM_FUZZ_PRINT")) std::fprintf(stderr, "%s\n", text.c_str());
  illum::Scene scene;
  if (!parseSceneText(text, scene)) return;
  illum::RenderOptions options = optionsFor(hash);
  if (!boundWork(scene, options)) return;
  expectingInputErrors([&] { (void)illum::render(scene, options); });
  expectingInputErrors([&] { (void)illum::renderPortable(scene, options); });
  if (hash % 16 == 0) expectingInputErrors([&] { (void)illum::decomposition(scene, options); });
}

}  // namespace illum_fuzz
