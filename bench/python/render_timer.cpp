// The C++ side of the Python module's overhead benchmark (bench/python/run.sh): the same
// pictures illum.figure("shine") and illum.render(scene) return, made in-process by the C++
// library (the figure or the CPU renderer, then to8bit), timed one by one after a warm-up.
// Usage: render_timer figure|render SCENE|- WIDTH HEIGHT REPEATS
// Prints one line per picture: its wall-clock seconds, and the CPU seconds of the process
// (all threads) it took.

#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "illum/cpu/figures.h"
#include "illum/cpu/render.h"
#include "illum/error.h"
#include "illum/image.h"
#include "illum/io/scene_files.h"

namespace {

// CPU time of the whole process, every thread's (as Python's time.process_time()).
double processSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: render_timer figure|render SCENE|- WIDTH HEIGHT REPEATS\n");
    return 2;
  }
  const std::string mode = argv[1];
  const illum::RenderOptions options(std::atoi(argv[3]), std::atoi(argv[4]));
  const int repeats = std::atoi(argv[5]);
  try {
    const illum::Scene scene = mode == "render" ? illum::loadScene(argv[2]) : illum::Scene();
    // One picture as the module makes it: the float image, then its bytes (model.md §7).
    const auto picture = [&] {
      const illum::Image image =
          mode == "figure" ? illum::shineFigure(options) : illum::render(scene, options);
      return illum::to8bit(image);
    };
    picture();  // warm-up: TBB's threads, Embree, the font
    for (int i = 0; i < repeats; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = processSeconds();
      const illum::Image8 bytes = picture();
      const double cpu = processSeconds() - c0;
      const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
      std::printf("%.6f %.6f\n", dt.count(), cpu);
      std::fflush(stdout);
      if (bytes.rgb.empty()) return 1;
    }
  } catch (const illum::Error& e) {
    std::fprintf(stderr, "render_timer: %s\n", e.what());
    return 1;
  }
  return 0;
}
