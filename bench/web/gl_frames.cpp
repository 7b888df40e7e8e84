// gl_frames: the native frame time of illum's OpenGL renderer on a scene file, for the web
// page's comparison (bench/web/frame_times.mjs, docs/performance.md "The web page"). One
// headless context (EGL: llvmpipe here, a GPU where there is one), the scene uploaded once,
// then frames timed one by one in interleaved rounds:
//   draw       Renderer::draw into the float framebuffer, then glFinish()
//   page       the web page's frame (web/src/page.cpp): draw, read the float framebuffer back
//              and convert it with to8bit (the page then copies the bytes onto its canvas)
//   no-cpu     draw with DrawOptions::cpuCulling = Never, then glFinish() (what the page
//              draws: WebGL hides the rasteriser's name, so CpuCulling::Auto never culls
//              there; the same as `draw` for scenes without meshes of 20,000 triangles)
// Prints one line of JSON: medians and minima in milliseconds, frame counts, GL_RENDERER.
//
//   gl_frames SCENE.json [--width W] [--height H] [--frames N] [--warmup N]

#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "illum/error.h"
#include "illum/gl/context.h"
#include "illum/gl/framebuffer.h"
#include "illum/gl/renderer.h"
#include "illum/image.h"
#include "illum/io/scene_files.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::string scene;
  int width = 800, height = 600, frames = 30, warmup = 3;
};

[[noreturn]] void usage(const char* message) {
  std::fprintf(stderr,
               "gl_frames: %s\nusage: gl_frames SCENE.json [--width W] [--height H] "
               "[--frames N] [--warmup N]\n",
               message);
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto number = [&](int lo, int hi) {
      if (i + 1 >= argc) usage(("missing value after " + a).c_str());
      char* end = nullptr;
      const long n = std::strtol(argv[++i], &end, 10);
      if (*end || n < lo || n > hi)
        usage((a + " must be from " + std::to_string(lo) + " to " + std::to_string(hi)).c_str());
      return static_cast<int>(n);
    };
    if (a == "--width")
      o.width = number(1, 16384);
    else if (a == "--height")
      o.height = number(1, 16384);
    else if (a == "--frames")
      o.frames = number(1, 100000);
    else if (a == "--warmup")
      o.warmup = number(0, 1000);
    else if (!a.empty() && a[0] == '-')
      usage(("unknown option " + a).c_str());
    else if (o.scene.empty())
      o.scene = a;
    else
      usage("one scene file only");
  }
  if (o.scene.empty()) usage("no scene file");
  return o;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + "\"";
}

}  // namespace

int main(int argc, char** argv) {
  const Options opt = parse(argc, argv);
  try {
    illum::gl::keepFrameMemory();  // as the viewer does (docs/performance.md, "frame memory")
    const illum::Scene scene = illum::loadScene(opt.scene);
    auto context = illum::gl::createHeadlessContext();
    const std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    illum::gl::Framebuffer fb(opt.width, opt.height);
    illum::gl::Renderer r;
    const auto t0 = Clock::now();
    r.setScene(scene);
    glFinish();
    const double uploadMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();

    illum::gl::DrawOptions d, never;
    d.width = never.width = opt.width;
    d.height = never.height = opt.height;
    never.cpuCulling = illum::gl::CpuCulling::Never;
    std::size_t checksum = 0;   // keeps the page variant's conversion from being optimised out
    std::size_t submitted = 0;  // triangles handed to OpenGL by the default draw
    const std::vector<std::function<void()>> variants = {
        [&] {
          r.draw(scene, d);
          glFinish();
          submitted = r.submittedTriangles();
        },
        [&] {
          r.draw(scene, d);
          const illum::Image8 img = illum::to8bit(fb.read());
          checksum += img.rgb[img.rgb.size() / 2];
        },
        [&] {
          r.draw(scene, never);
          glFinish();
        },
    };
    std::vector<std::vector<double>> ms(variants.size());
    for (int round = 0; round < opt.warmup + opt.frames; ++round)
      for (std::size_t k = 0; k < variants.size(); ++k) {
        // The order alternates from round to round, so that a change of load hits all alike.
        const std::size_t v = round % 2 ? variants.size() - 1 - k : k;
        fb.bind();
        const auto s = Clock::now();
        variants[v]();
        const double t = std::chrono::duration<double, std::milli>(Clock::now() - s).count();
        if (round >= opt.warmup) ms[v].push_back(t);
      }
    const char* names[] = {"draw", "page", "no_cpu_culling"};
    std::printf(
        "{\"scene\": %s, \"width\": %d, \"height\": %d, \"frames\": %d, \"renderer\": %s, "
        "\"upload_ms\": %.3f",
        jsonString(opt.scene).c_str(), opt.width, opt.height, opt.frames,
        jsonString(renderer).c_str(), uploadMs);
    for (std::size_t v = 0; v < variants.size(); ++v)
      std::printf(", \"%s_ms\": %.3f, \"%s_min_ms\": %.3f", names[v], median(ms[v]), names[v],
                  *std::min_element(ms[v].begin(), ms[v].end()));
    std::printf(", \"submitted_triangles\": %zu, \"checksum\": %zu}\n", submitted, checksum);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gl_frames: %s\n", e.what());
    return 1;
  }
}
