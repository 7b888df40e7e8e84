// embree_raw: how close illum's Whitted ray tracer stays to Embree's own traversal rate on
// the very rays it traces (docs/performance.md, "Ray tracing: shadows and mirrors").
//
//   embree_raw SCENE.json [--width W] [--height H] [--runs N] [--json]
//
// 1. Replays the ray tree of src/cpu/renderer.cpp for one sample per pixel: a primary ray
//    through each pixel centre (clipped to [near, far] along the view axis), at each hit one
//    shadow ray per light (raytrace.shadows; `samples` rays for an area light), then, while
//    depth < raytrace.depth, a mirror ray (kr > 0) and a refracted ray (kt > 0), with the
//    same leaveSurface offsets, mirrorDirection / refractDirection and Schlick
//    split as the renderer. The rays are stored, by kind, in pixel order.
//    Exact for point lights; for area lights the count is exact but the jitter of the disc
//    samples is this program's own (the renderer's generator is private to it).
// 2. Times Embree alone on the stored rays, on all cores (tbb::parallel_for): rtcIntersect1
//    for primary, mirror and refracted rays, rtcOccluded1 for shadow rays, straight on the
//    scene handle (no shading point recovery), and primary rays also as 8-wide packets
//    (rtcIntersect8, what the renderer uses for them). Median of N runs.
// 3. Times, in the same process, the Embree scene build (cpu::EmbreeScene) and the whole
//    illum::render of the same image (build included, as the CLI), median of N runs.
// Prints the ray counts, the raw Mrays/s, illum's Mrays/s = all rays / render time (and
// without the build) and their ratio. --json prints one JSON object instead.

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <glm/geometric.hpp>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "cpu/embree_scene.h"
#include "illum/cpu/render.h"
#include "illum/io/scene_files.h"
#include "illum/optics.h"
#include "illum/scene.h"
#include "illum/scene_file.h"

namespace {

using illum::Ray;
using Clock = std::chrono::steady_clock;

/// A stored ray: origin, unit direction and the [tnear, tfar] interval it is traced on.
struct StoredRay {
  glm::vec3 org, dir;
  float tnear, tfar;
};

/// The ray tree of some pixels, by kind.
struct RaySet {
  std::vector<StoredRay> primary, shadow, mirror, refracted;
  std::size_t shadowBelowHorizon = 0;  ///< shadow rays skipped: light below the horizon
  int maxDepth = 0;                    ///< deepest bounce reached
  void append(const RaySet& o) {
    primary.insert(primary.end(), o.primary.begin(), o.primary.end());
    shadow.insert(shadow.end(), o.shadow.begin(), o.shadow.end());
    mirror.insert(mirror.end(), o.mirror.begin(), o.mirror.end());
    refracted.insert(refracted.end(), o.refracted.begin(), o.refracted.end());
    shadowBelowHorizon += o.shadowBelowHorizon;
    maxDepth = std::max(maxDepth, o.maxDepth);
  }
  std::size_t total() const {
    return primary.size() + shadow.size() + mirror.size() + refracted.size();
  }
};

/// Whether the renderer takes its Whitted path (its needsWhitted()).
bool whitted(const illum::Scene& s) {
  if (s.raytrace.shadows && !s.lights.empty()) return true;
  if (s.raytrace.depth <= 0) return false;
  for (const illum::Object& o : s.objects)
    if (o.material.reflection > 0.0f || o.material.transparency > 0.0f) return true;
  return false;
}

class TreeBuilder {
 public:
  TreeBuilder(const illum::Scene& s, const illum::cpu::EmbreeScene& e, bool w)
      : scene_(s), embree_(e), whitted_(w) {}

  void pixel(int i, int j, int width, int height, RaySet& out, std::mt19937& rng) const {
    const illum::Camera& cam = scene_.camera;
    const Ray ray = cam.rayThrough(i + 0.5f, j + 0.5f, width, height);
    const float cosAxis = glm::dot(ray.direction, cam.forward());
    if (cosAxis <= 0.0f) return;  // the renderer traces nothing there either
    const float tnear = cam.near / cosAxis, tfar = cam.far / cosAxis;
    out.primary.push_back({ray.origin, ray.direction, tnear, tfar});
    illum::SurfaceHit hit;
    if (embree_.intersect(ray, tnear, tfar, hit)) shade(ray, hit, 0, out, rng);
  }

 private:
  const illum::Scene& scene_;
  const illum::cpu::EmbreeScene& embree_;
  bool whitted_;

  void trace(const Ray& ray, int depth, RaySet& out, std::vector<StoredRay>& kind,
             std::mt19937& rng) const {
    const float inf = std::numeric_limits<float>::infinity();
    kind.push_back({ray.origin, ray.direction, 0.0f, inf});
    out.maxDepth = std::max(out.maxDepth, depth);
    illum::SurfaceHit hit;
    if (embree_.intersect(ray, 0.0f, inf, hit)) shade(ray, hit, depth, out, rng);
  }

  void shadowRays(glm::vec3 P, glm::vec3 Ng, glm::vec3 N, RaySet& out, std::mt19937& rng) const {
    std::uniform_real_distribution<float> uni(0.0f, 1.0f);
    for (const illum::PointLight& L : scene_.lights) {
      const int n = L.radius > 0.0f ? std::max(1, L.samples) : 1;
      const glm::vec3 toL = L.position - P;
      const float dist = glm::length(toL);
      if (dist <= 0.0f) continue;
      // As illum does (src/cpu/renderer.cpp): no shadow rays towards a light below the horizon.
      if (glm::dot(N, toL) <= -L.radius) {
        out.shadowBelowHorizon += static_cast<std::size_t>(n);
        continue;
      }
      const glm::vec3 w = toL / dist;
      glm::vec3 a(0.0f), b(0.0f);
      if (n > 1) {
        const glm::vec3 helper = std::abs(w.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
        a = glm::normalize(glm::cross(w, helper));
        b = glm::cross(w, a);
      }
      const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<float>(n))));
      for (int k = 0; k < n; ++k) {
        glm::vec3 target = L.position;
        if (n > 1) {
          const float u = ((k % cols) + uni(rng)) / cols, v = ((k / cols) + uni(rng)) / cols;
          const float r = L.radius * std::sqrt(u), phi = 6.2831853f * std::min(v, 0.999999f);
          target += r * (std::cos(phi) * a + std::sin(phi) * b);
        }
        const glm::vec3 o = illum::leaveSurface(P, Ng, target - P);
        const glm::vec3 d = target - o;
        const float len = glm::length(d);
        if (len <= 0.0f) continue;
        out.shadow.push_back({o, d / len, 0.0f, len * (1.0f - 1e-6f)});
      }
    }
  }

  void shade(const Ray& ray, const illum::SurfaceHit& hit, int depth, RaySet& out,
             std::mt19937& rng) const {
    if (!whitted_) return;
    const illum::Material& m = scene_.objects[hit.object].material;
    const bool backFacing = glm::dot(hit.normal, ray.direction) > 0.0f;
    const glm::vec3 N = backFacing ? -hit.normal : hit.normal;
    if (scene_.raytrace.shadows && !scene_.lights.empty())
      shadowRays(hit.position, hit.geometricNormal, N, out, rng);
    if (depth >= scene_.raytrace.depth || (m.reflection <= 0.0f && m.transparency <= 0.0f)) return;
    const glm::vec3 d = ray.direction;
    const glm::vec3 mirror = illum::mirrorDirection(d, N);
    const bool entering = glm::dot(hit.geometricNormal, d) < 0.0f;
    const float nFrom = entering ? 1.0f : m.ior, nTo = entering ? m.ior : 1.0f;
    glm::vec3 refracted = mirror;
    const bool tir = !illum::refractDirection(d, N, nFrom / nTo, refracted);
    float kr = m.reflection, kt = m.transparency;
    if (m.fresnel && kt > 0.0f) {
      const float R = tir ? 1.0f : illum::schlick(d, N, nFrom, nTo);
      kr += kt * R;
      kt *= 1.0f - R;
    }
    if (kr > 0.0f)
      trace(Ray{illum::leaveSurface(hit.position, hit.geometricNormal, mirror), mirror}, depth + 1,
            out, out.mirror, rng);
    if (kt > 0.0f)
      trace(Ray{illum::leaveSurface(hit.position, hit.geometricNormal, refracted), refracted},
            depth + 1, out, out.refracted, rng);
  }
};

RTCRay toRTC(const StoredRay& s) {
  RTCRay r;
  r.org_x = s.org.x;
  r.org_y = s.org.y;
  r.org_z = s.org.z;
  r.dir_x = s.dir.x;
  r.dir_y = s.dir.y;
  r.dir_z = s.dir.z;
  r.tnear = s.tnear;
  r.tfar = s.tfar;
  r.time = 0.0f;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
  return r;
}

constexpr std::size_t kGrain = 1024;

// Nearest hits of all rays, one at a time; returns the number that hit (so the work is used).
std::size_t intersectAll(RTCScene scene, const std::vector<StoredRay>& rays) {
  std::vector<unsigned char> hitFlags(rays.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.size(), kGrain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      RTCIntersectContext ctx;
                      rtcInitIntersectContext(&ctx);
                      for (std::size_t k = r.begin(); k != r.end(); ++k) {
                        RTCRayHit rh;
                        rh.ray = toRTC(rays[k]);
                        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                        rtcIntersect1(scene, &ctx, &rh);
                        hitFlags[k] = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
                      }
                    });
  return static_cast<std::size_t>(std::count(hitFlags.begin(), hitFlags.end(), 1));
}

// The same as 8-wide coherent packets of consecutive rays (the renderer's primary rays).
std::size_t intersectAll8(RTCScene scene, const std::vector<StoredRay>& rays) {
  std::vector<unsigned char> hitFlags(rays.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, (rays.size() + 7) / 8, kGrain / 8),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      RTCIntersectContext ctx;
                      rtcInitIntersectContext(&ctx);
                      ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
                      for (std::size_t p = r.begin(); p != r.end(); ++p) {
                        alignas(32) RTCRayHit8 rh;
                        alignas(32) int valid[8];
                        for (int k = 0; k < 8; ++k) {
                          const std::size_t i = p * 8 + k;
                          valid[k] = i < rays.size() ? -1 : 0;
                          const StoredRay& s = rays[std::min(i, rays.size() - 1)];
                          rh.ray.org_x[k] = s.org.x;
                          rh.ray.org_y[k] = s.org.y;
                          rh.ray.org_z[k] = s.org.z;
                          rh.ray.dir_x[k] = s.dir.x;
                          rh.ray.dir_y[k] = s.dir.y;
                          rh.ray.dir_z[k] = s.dir.z;
                          rh.ray.tnear[k] = s.tnear;
                          rh.ray.tfar[k] = s.tfar;
                          rh.ray.time[k] = 0.0f;
                          rh.ray.mask[k] = 0xFFFFFFFFu;
                          rh.ray.id[k] = static_cast<unsigned>(k);
                          rh.ray.flags[k] = 0;
                          rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
                          rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
                        }
                        rtcIntersect8(valid, scene, &ctx, &rh);
                        for (int k = 0; k < 8; ++k)
                          if (valid[k])
                            hitFlags[p * 8 + k] = rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
                      }
                    });
  return static_cast<std::size_t>(std::count(hitFlags.begin(), hitFlags.end(), 1));
}

std::size_t occludedAll(RTCScene scene, const std::vector<StoredRay>& rays) {
  std::vector<unsigned char> hitFlags(rays.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.size(), kGrain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      RTCIntersectContext ctx;
                      rtcInitIntersectContext(&ctx);
                      for (std::size_t k = r.begin(); k != r.end(); ++k) {
                        RTCRay ray = toRTC(rays[k]);
                        rtcOccluded1(scene, &ctx, &ray);
                        hitFlags[k] = ray.tfar < 0.0f;
                      }
                    });
  return static_cast<std::size_t>(std::count(hitFlags.begin(), hitFlags.end(), 1));
}

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Median wall time of `runs` calls of f (after one warm-up call).
double medianTime(int runs, const std::function<void()>& f) {
  f();
  std::vector<double> t;
  for (int r = 0; r < runs; ++r) {
    const auto a = Clock::now();
    f();
    t.push_back(seconds(a, Clock::now()));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

int usage(const char* argv0) {
  std::fprintf(stderr, "usage: %s SCENE.json [--width W] [--height H] [--runs N] [--json]\n",
               argv0);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path;
  int width = 1920, height = 1080, runs = 5;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--width" || a == "--height" || a == "--runs") && i + 1 < argc) {
      const int v = std::atoi(argv[++i]);
      if (v <= 0) return usage(argv[0]);
      (a == "--width" ? width : a == "--height" ? height : runs) = v;
    } else if (a == "--json") {
      json = true;
    } else if (a == "-h" || a == "--help") {
      usage(argv[0]);
      return 0;
    } else if (path.empty()) {
      path = a;
    } else {
      return usage(argv[0]);
    }
  }
  if (path.empty()) return usage(argv[0]);

  try {
    const illum::Scene scene = illum::loadScene(path);
    const bool w = whitted(scene);
    const illum::cpu::EmbreeScene embree(scene);
    const RTCScene handle = embree.handle();

    // 1. The ray tree, one row per task, concatenated in row order.
    std::vector<RaySet> rows(static_cast<std::size_t>(height));
    const TreeBuilder builder(scene, embree, w);
    tbb::parallel_for(0, height, [&](int j) {
      std::mt19937 rng(static_cast<unsigned>(j));
      for (int i = 0; i < width; ++i) builder.pixel(i, j, width, height, rows[j], rng);
    });
    RaySet rays;
    for (const RaySet& r : rows) rays.append(r);
    rows.clear();
    rows.shrink_to_fit();

    // 2. Embree alone.
    std::size_t hitsPrimary = 0, hitsShadow = 0, hitsMirror = 0, hitsRefracted = 0;
    const double tPrimary =
        medianTime(runs, [&] { hitsPrimary = intersectAll(handle, rays.primary); });
    const double tPrimary8 = medianTime(runs, [&] { intersectAll8(handle, rays.primary); });
    const double tShadow = medianTime(runs, [&] { hitsShadow = occludedAll(handle, rays.shadow); });
    const double tMirror =
        medianTime(runs, [&] { hitsMirror = intersectAll(handle, rays.mirror); });
    const double tRefracted =
        medianTime(runs, [&] { hitsRefracted = intersectAll(handle, rays.refracted); });
    const double tRaw = tPrimary + tShadow + tMirror + tRefracted;
    const double tRaw8 = tPrimary8 + tShadow + tMirror + tRefracted;

    // 3. The whole renderer, and its Embree scene build alone.
    const double tBuild = medianTime(runs, [&] { const illum::cpu::EmbreeScene again(scene); });
    const illum::RenderOptions options(width, height);
    const double tRender =
        medianTime(runs, [&] { const illum::Image img = illum::render(scene, options); });

    const double total = static_cast<double>(rays.total());
    const double rawRate = total / tRaw / 1e6, raw8Rate = total / tRaw8 / 1e6;
    const double illumRate = total / tRender / 1e6;
    const double traceRate = tRender > tBuild ? total / (tRender - tBuild) / 1e6 : 0.0;
    const int threads = tbb::this_task_arena::max_concurrency();
    if (json) {
      std::printf(
          "{\"scene\": \"%s\", \"width\": %d, \"height\": %d, \"threads\": %d, \"runs\": %d,\n"
          " \"rays\": {\"primary\": %zu, \"shadow\": %zu, \"mirror\": %zu, \"refracted\": %zu, "
          "\"total\": %zu, \"shadow_below_horizon\": %zu},\n"
          " \"hits\": {\"primary\": %zu, \"shadow_occluded\": %zu, \"mirror\": %zu, \"refracted\": "
          "%zu},\n"
          " \"max_depth\": %d,\n"
          " \"seconds\": {\"primary\": %.6f, \"primary_packets8\": %.6f, \"shadow\": %.6f, "
          "\"mirror\": %.6f, \"refracted\": %.6f, \"raw\": %.6f, \"raw_packets8\": %.6f, "
          "\"build\": %.6f, \"render\": %.6f},\n"
          " \"mrays_per_s\": {\"raw\": %.3f, \"raw_packets8\": %.3f, \"illum_render\": %.3f, "
          "\"illum_render_minus_build\": %.3f}}\n",
          path.c_str(), width, height, threads, runs, rays.primary.size(), rays.shadow.size(),
          rays.mirror.size(), rays.refracted.size(), rays.total(), rays.shadowBelowHorizon,
          hitsPrimary, hitsShadow, hitsMirror, hitsRefracted, rays.maxDepth, tPrimary, tPrimary8,
          tShadow, tMirror, tRefracted, tRaw, tRaw8, tBuild, tRender, rawRate, raw8Rate, illumRate,
          traceRate);
      return 0;
    }
    std::printf("%s at %dx%d, %d threads, medians of %d runs\n", path.c_str(), width, height,
                threads, runs);
    std::printf("%-28s %12s %12s %10s %10s\n", "rays", "count", "hit", "time (s)", "Mrays/s");
    auto line = [](const char* name, std::size_t n, std::size_t hits, double t) {
      std::printf("%-28s %12zu %12zu %10.4f %10.2f\n", name, n, hits, t,
                  t > 0.0 ? static_cast<double>(n) / t / 1e6 : 0.0);
    };
    line("primary (rtcIntersect1)", rays.primary.size(), hitsPrimary, tPrimary);
    line("primary (rtcIntersect8)", rays.primary.size(), hitsPrimary, tPrimary8);
    line("shadow (rtcOccluded1)", rays.shadow.size(), hitsShadow, tShadow);
    line("mirror (rtcIntersect1)", rays.mirror.size(), hitsMirror, tMirror);
    line("refracted (rtcIntersect1)", rays.refracted.size(), hitsRefracted, tRefracted);
    line("all, raw (1-ray primaries)", rays.total(), 0, tRaw);
    line("all, raw (8-wide primaries)", rays.total(), 0, tRaw8);
    std::printf("shadow rays not traced, light below the horizon (N.w <= 0): %zu\n",
                rays.shadowBelowHorizon);
    std::printf("deepest bounce: %d (raytrace.depth %d)\n", rays.maxDepth, scene.raytrace.depth);
    std::printf("Embree scene build: %.4f s\n", tBuild);
    std::printf(
        "illum::render (build included): %.4f s -> %.2f Mrays/s = %.0f %% of raw "
        "(%.0f %% of raw with 8-wide primaries)\n",
        tRender, illumRate, 100.0 * illumRate / rawRate, 100.0 * illumRate / raw8Rate);
    std::printf("illum::render minus build: %.4f s -> %.2f Mrays/s = %.0f %% of raw\n",
                tRender - tBuild, traceRate, 100.0 * traceRate / rawRate);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "embree_raw: %s\n", e.what());
    return 1;
  }
  return 0;
}
