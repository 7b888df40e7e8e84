// The Python module's overhead (bench/python/run.sh, docs/performance.md "The Python module"):
// one process makes the same picture both ways, alternately, picture by picture — in C++ with
// the library (the shine figure or the CPU renderer, then to8bit: what the module does under
// the array) and through Python, in an interpreter embedded in this process, calling
// illum.figure("shine", w, h) or illum.render(scene, w, h) — so that both run with the same
// threads, memory and load, and a change of load on the machine hits both sides of a pair.
// The order alternates (C++ first, then Python first) after one warm-up picture of each.
// Usage: render_timer figure|render SCENE|- WIDTH HEIGHT PAIRS
//        (PYTHONPATH must hold the illum package: build/python)
// Prints one line per pair: C++ wall, C++ CPU, Python wall, Python CPU (seconds; CPU is the
// process's, every thread's).

#include <pybind11/embed.h>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

#include "illum/cpu/figures.h"
#include "illum/cpu/render.h"
#include "illum/error.h"
#include "illum/image.h"
#include "illum/io/scene_files.h"

namespace py = pybind11;

namespace {

// CPU time of the whole process, every thread's (as Python's time.process_time()).
double processSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Timing {
  double wall, cpu;
};

Timing timed(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = processSeconds();
  f();
  const double cpu = processSeconds() - c0;
  const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
  return {dt.count(), cpu};
}

// Times `pairs` pairs of pictures; a Python exception ends it (with the interpreter alive).
int run(const std::string& mode, const std::string& path, int width, int height, int pairs) {
  const illum::RenderOptions options(width, height);
  const illum::Scene scene = mode == "render" ? illum::loadScene(path) : illum::Scene();
  // The C++ picture: the float image, then its bytes (model.md §7), freed at once.
  const auto cpp = [&] {
    const illum::Image image =
        mode == "figure" ? illum::shineFigure(options) : illum::render(scene, options);
    const illum::Image8 bytes = illum::to8bit(image);
    if (bytes.rgb.empty()) std::abort();
  };
  try {
    const py::module_ module = py::module_::import("illum");
    const py::object pyScene = mode == "render" ? module.attr("Scene")(path) : py::none();
    // The Python picture: the module's array, dropped at once as the C++ one is.
    const auto viaPython = [&] {
      const py::object img = mode == "figure" ? module.attr("figure")("shine", width, height)
                                              : module.attr("render")(pyScene, width, height);
      if (py::len(img) != static_cast<std::size_t>(height)) std::abort();
    };
    cpp();  // warm-up: TBB's threads, Embree, the font, the module
    viaPython();
    for (int i = 0; i < pairs; ++i) {
      Timing c{}, p{};
      if (i % 2 == 0) {
        c = timed(cpp);
        p = timed(viaPython);
      } else {
        p = timed(viaPython);
        c = timed(cpp);
      }
      std::printf("%.6f %.6f %.6f %.6f\n", c.wall, c.cpu, p.wall, p.cpu);
      std::fflush(stdout);
    }
  } catch (const py::error_already_set& e) {
    std::fprintf(stderr, "render_timer: Python: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: render_timer figure|render SCENE|- WIDTH HEIGHT PAIRS\n");
    return 2;
  }
  try {
    py::scoped_interpreter python;
    return run(argv[1], argv[2], std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]));
  } catch (const illum::Error& e) {
    std::fprintf(stderr, "render_timer: %s\n", e.what());
    return 1;
  }
}
