// illum_bench: Google Benchmark timings of the CPU renderer on the bench scenes
// (docs/performance.md). Scene files are parsed once, outside the timed loops.
//
//   BM_LoadScene/mesh1m   loadScene: JSON parsing and generation of the 1M-triangle torus
//   BM_BvhBuild/mesh1m    illum::render on a 1x1 image: Embree scene + BVH build, one ray
//   BM_Render/<scene>     illum::render at 1920x1080 (BVH build included, as the CLI does),
//                         Mrays/s = 1920·1080 primary rays per wall-clock second
//   BM_RenderPortable/<scene> the same pixels by illum::renderPortable: the same tracer on
//                         the core's portable BVH instead of Embree (what the web page runs)
//   BM_BoundsSolid/mesh1m boundsSolid, what the OpenGL renderer checks at each upload to cull
//                         the back faces of solids
//   BM_CullTriangles/mesh1m cullTriangles at 1280x720 with back faces culled, what the
//                         OpenGL renderer does per frame before a software rasteriser draws
//
// All timings are wall clock (UseRealTime): the renderer runs on all cores through TBB.

#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "gl/mesh_topology.h"
#include "gl/screen_culling.h"
#include "illum/cpu/render.h"
#include "illum/io/scene_files.h"
#include "illum/portable_render.h"
#include "illum/scene.h"
#include "illum/scene_file.h"

namespace {

constexpr int kWidth = 1920, kHeight = 1080;

std::string scenePath(const std::string& name) {
  return std::string(ILLUM_BENCH_SCENES) + "/" + name + ".json";
}

// Each scene is loaded once and kept for every benchmark that uses it.
const illum::Scene& scene(const std::string& name) {
  static std::map<std::string, illum::Scene> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, illum::loadScene(scenePath(name))).first;
  return it->second;
}

std::size_t triangles(const illum::Scene& s) {
  std::size_t n = 0;
  for (const illum::Object& o : s.objects)
    if (o.kind == illum::Object::Kind::Mesh) n += o.mesh.triangleCount();
  return n;
}

void BM_LoadScene(benchmark::State& state, const std::string& name) {
  for (auto _ : state) {
    illum::Scene s = illum::loadScene(scenePath(name));
    benchmark::DoNotOptimize(s.objects.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles(scene(name)));
}

void BM_BvhBuild(benchmark::State& state, const std::string& name) {
  const illum::Scene& s = scene(name);
  illum::RenderOptions o;
  o.width = 1;
  o.height = 1;
  for (auto _ : state) {
    illum::Image img = illum::render(s, o);
    benchmark::DoNotOptimize(img.pixels.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles(s));
  state.counters["Mtri/s"] = benchmark::Counter(
      static_cast<double>(triangles(s)) * 1e-6 * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}

void BM_Render(benchmark::State& state, const std::string& name) {
  const illum::Scene& s = scene(name);
  illum::RenderOptions o;
  o.width = kWidth;
  o.height = kHeight;
  for (auto _ : state) {
    illum::Image img = illum::render(s, o);
    benchmark::DoNotOptimize(img.pixels.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles(s));
  state.counters["Mrays/s"] =
      benchmark::Counter(double(kWidth) * kHeight * 1e-6 * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

void BM_RenderPortable(benchmark::State& state, const std::string& name) {
  const illum::Scene& s = scene(name);
  illum::RenderOptions o;
  o.width = kWidth;
  o.height = kHeight;
  for (auto _ : state) {
    illum::Image img = illum::renderPortable(s, o);
    benchmark::DoNotOptimize(img.pixels.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles(s));
  state.counters["Mrays/s"] =
      benchmark::Counter(double(kWidth) * kHeight * 1e-6 * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

void BM_BoundsSolid(benchmark::State& state, const std::string& name) {
  const illum::Scene& s = scene(name);
  bool solid = false;
  for (auto _ : state)
    for (const illum::Object& o : s.objects)
      if (o.kind == illum::Object::Kind::Mesh)
        benchmark::DoNotOptimize(solid = illum::boundsSolid(o.mesh));
  if (!solid) state.SkipWithError("the bench mesh should bound a solid");
  state.counters["Mtri/s"] = benchmark::Counter(
      static_cast<double>(triangles(s)) * 1e-6 * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}

void BM_CullTriangles(benchmark::State& state, const std::string& name) {
  const illum::Scene& s = scene(name);
  const illum::Mesh* mesh = nullptr;
  glm::mat4 M(1.0f);
  for (const illum::Object& o : s.objects)
    if (o.kind == illum::Object::Kind::Mesh) mesh = &o.mesh, M = o.worldFromObject;
  if (!mesh) return state.SkipWithError("the bench scene has no mesh");
  illum::ScreenCullOptions o;
  o.width = 1280;
  o.height = 720;
  o.clipFromObject = s.camera.clipFromView(1280.0f / 720.0f) * s.camera.viewFromWorld() * M;
  o.cullWinding = 1;
  illum::ScreenCullScratch scratch;
  std::vector<glm::uvec3> kept(mesh->triangles.size());
  std::size_t n = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        n = illum::cullTriangles(mesh->positions, mesh->triangles, o, scratch, kept.data()));
  state.counters["kept"] = static_cast<double>(n);
  state.counters["Mtri/s"] = benchmark::Counter(
      static_cast<double>(mesh->triangles.size()) * 1e-6 * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK_CAPTURE(BM_LoadScene, mesh1m, std::string("mesh1m"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_BvhBuild, mesh1m, std::string("mesh1m"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Render, shine, std::string("shine"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Render, mesh1m, std::string("mesh1m"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_CAPTURE(BM_RenderPortable, shine, std::string("shine"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_RenderPortable, mesh1m, std::string("mesh1m"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_CAPTURE(BM_BoundsSolid, mesh1m, std::string("mesh1m"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_CAPTURE(BM_CullTriangles, mesh1m, std::string("mesh1m"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
