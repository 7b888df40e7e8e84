#pragma once
// The CPU renderer's tracer, on any intersection backend: one primary ray through each pixel
// centre (docs/model.md §7) or stratified samples, shaded with the core's shadePoint; with the
// scene's "raytrace" settings, Whitted's shadows (area lights too), mirrors and refraction
// (§5); textures, bump and normal maps; overlays rasterised over the picture; tiles of 16x16
// pixels spread over the cores by illum::parallelFor. A template on the backend, so that a ray
// costs no virtual call: the cpu layer instantiates it with Embree (cpu::EmbreeScene, 8-ray
// packets), the core with its portable BVH (illum/bvh_scene.h, illum/portable_render.h).
//
// A backend B provides, for rays with t in (tnear, tfar]:
//   bool intersect(const Ray&, float tnear, float tfar, SurfaceHit&) const;  // nearest hit
//   bool occluded(const Ray&, float tnear, float tfar) const;                // any hit
//   void intersect8(const Ray*, const float* tnear, const float* tfar, const int* valid,
//                   SurfaceHit*, bool* found) const;                         // 8 at once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <glm/geometric.hpp>
#include <limits>
#include <optional>
#include <vector>

#include "illum/camera.h"
#include "illum/error.h"
#include "illum/image.h"
#include "illum/material.h"
#include "illum/model.h"
#include "illum/optics.h"
#include "illum/overlay.h"
#include "illum/overlay_raster.h"
#include "illum/parallel.h"
#include "illum/render_options.h"
#include "illum/scene.h"
#include "illum/world_geometry.h"

namespace illum {

/// A picture's checked options: what traceBands needs before the backend is built.
struct TracePlan {
  int samples = 1;        ///< per pixel (RenderOptions::samples, else raytrace.samples)
  int bandRows = 1;       ///< rows of each band handed to the sink (the last may have fewer)
  std::size_t tiles = 0;  ///< 16x16 tiles over all bands (a progress bar's total)
};

/// Checks the picture's size and samples (InputError naming them) and plans bands of
/// `bandRows` rows (0 or less: one band).
TracePlan planTrace(const Scene& scene, const RenderOptions& options, int bandRows);

/// The tracer's parts that do not depend on the backend.
namespace tracer {

constexpr int kTile = 16;
constexpr int kMaxLightsOnStack = 64;  // more lights fall back to a heap buffer
/// Mirror and refraction rays traced for one sample at most. A tree where every hit both
/// reflects and refracts doubles at each level: 4096 rays hold every tree of depth <= 11 whole
/// (the default depth is 5), and keep depth 1000 between two glass panes from running for
/// ever. Beyond it a branch contributes nothing (docs/raytracing.md).
constexpr int kMaxSecondaryRays = 4096;

/// A small deterministic generator (PCG-style hash), seeded per pixel and sample so that an
/// image depends only on the scene and raytrace.seed, not on the thread schedule. It also
/// carries the sample's budget of secondary rays (kMaxSecondaryRays).
struct Rng {
  std::uint64_t state;
  int raysLeft = kMaxSecondaryRays;
  /// The generator of one sample of one pixel.
  Rng(std::uint64_t pixel, std::uint64_t sample, std::uint64_t seed)
      : state((pixel * 0x9E3779B97F4A7C15ull) ^ (sample * 0xBF58476D1CE4E5B9ull) ^
              (seed * 0x94D049BB133111EBull)) {
    next();
  }
  /// The next 32 random bits.
  std::uint32_t next() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    std::uint32_t x = static_cast<std::uint32_t>(((state >> 18u) ^ state) >> 27u);
    const std::uint32_t rot = static_cast<std::uint32_t>(state >> 59u);
    return (x >> rot) | (x << ((32u - rot) & 31u));
  }
  /// Uniform in [0,1).
  float uniform() { return (next() >> 8) * (1.0f / 16777216.0f); }
};

/// The material and normal at a hit once textures, bump maps and normal maps are applied
/// (docs/model.md §5): m (a copy of the object's material) gets its colour textured, N
/// (facing the viewer) is tilted. The texture multiplies the colour; a bump map tilts N by
/// the height's gradient along the tangent frame, N' = normalize(N − s (h_u T + h_v B)); a
/// normal map replaces N by T n_x + B n_y + N n_z with n = 2·rgb − 1 (tangent space,
/// T = ∂P/∂u, B = N × T) (docs/raytracing.md). Inlined into shadeHit, its one caller, as
/// lightVisibility is (as they were when they were the CPU renderer's own static functions:
/// the same speed).
[[gnu::always_inline]] inline void applyDetail(Material& m, const SurfaceHit& hit, glm::vec3& N) {
  if (m.texture.present()) m.color = m.color * m.texture.sample(hit.uv);
  if (!m.bump.present() && !m.normalMap.present()) return;
  glm::vec3 T = hit.tangent - glm::dot(hit.tangent, N) * N;  // Gram-Schmidt against N
  const float lt = glm::length(T);
  if (lt < 1e-6f) return;  // no tangent frame here (a pole): the normal stays
  T /= lt;
  const glm::vec3 B = glm::cross(N, T);
  if (m.normalMap.present()) {
    const glm::vec3 n = 2.0f * m.normalMap.sample(hit.uv) - 1.0f;
    const glm::vec3 p = n.x * T + n.y * B + n.z * N;
    if (glm::length(p) > 0.0f) N = glm::normalize(p);
  }
  if (m.bump.present()) {
    const glm::vec2 g = m.bumpScale * m.bump.heightGradient(hit.uv);
    N = glm::normalize(N - g.x * T - g.y * B);
  }
}

/// Whether the scene needs Whitted's tracer: shadows, or mirrors or refraction somewhere.
bool needsWhitted(const Scene& s);

/// What one picture is traced with, on backend B.
template <class B>
struct Frame {
  const Scene& scene;
  const B& backend;
  ShadingContext ctx;
  PixelRays pixelRays;  ///< the camera's rays through the picture
  glm::vec3 forward;
  int width, height;          ///< of the whole picture
  int y0;                     ///< first row of the band being rendered (img and depth hold it)
  std::vector<float>* depth;  ///< eye-space depth per pixel of the band, for overlays (or null)
  bool whitted;               ///< shadows or mirrors or refraction somewhere in the scene
  int samples;                ///< per pixel
};

/// The visible fraction of each light from P (1 or 0 for a point light, the fraction of
/// unoccluded stratified samples on the disc a spherical light shows to P otherwise). N is the
/// shading normal: a light below its horizon contributes no diffuse or specular term in any
/// model, so no shadow ray is traced towards it.
template <class B>
[[gnu::always_inline]] inline void lightVisibility(const Frame<B>& f, glm::vec3 P, glm::vec3 N,
                                                   glm::vec3 Ng, Rng& rng, float* vis) {
  const std::vector<PointLight>& lights = f.scene.lights;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const PointLight& L = lights[i];
    const int n = L.radius > 0.0f ? std::max(1, L.samples) : 1;
    const glm::vec3 toL = L.position - P;
    const float dist = glm::length(toL);
    if (dist <= 0.0f) {
      vis[i] = 1.0f;
      continue;
    }
    if (glm::dot(N, toL) <= -L.radius) {
      vis[i] = 0.0f;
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
    int seen = 0;
    for (int k = 0; k < n; ++k) {
      glm::vec3 target = L.position;
      if (n > 1) {
        // Stratified over the disc: cell (k % cols, k / cols) of a square, mapped to the
        // disc by polar coordinates (concentric-ish: sqrt for uniform area).
        const float u = ((k % cols) + rng.uniform()) / cols,
                    v = ((k / cols) + rng.uniform()) / cols;
        const float r = L.radius * std::sqrt(u), phi = 6.2831853f * std::min(v, 0.999999f);
        target += r * (std::cos(phi) * a + std::sin(phi) * b);
      }
      const glm::vec3 o = leaveSurface(P, Ng, target - P);
      const glm::vec3 d = target - o;
      const float len = glm::length(d);
      if (len <= 0.0f || !f.backend.occluded(Ray{o, d / len}, 0.0f, len * (1.0f - 1e-6f))) ++seen;
    }
    vis[i] = static_cast<float>(seen) / static_cast<float>(n);
  }
}

template <class B>
glm::vec3 traceRay(const Frame<B>& f, const Ray& ray, int depth, Rng& rng);

/// Colour at a hit: the model's local colour (with shadows when asked), plus kr × (colour
/// seen along the mirror direction) + kt × (colour seen along the refracted direction) —
/// Whitted's formula (docs/model.md §5).
template <class B>
glm::vec3 shadeHit(const Frame<B>& f, const Ray& ray, const SurfaceHit& hit, int depth, Rng& rng) {
  const Object& obj = f.scene.objects[hit.object];
  // Light the side facing the viewer (model.md §7).
  const bool backFacing = glm::dot(hit.normal, ray.direction) > 0.0f;
  glm::vec3 N = backFacing ? -hit.normal : hit.normal;
  std::optional<Material> detailed;  // only materials with surface detail are copied
  if (obj.material.hasDetail()) applyDetail(detailed.emplace(obj.material), hit, N);
  const Material& m = detailed ? *detailed : obj.material;
  if (!f.whitted) return shadePoint(f.ctx, m, hit.position, N, ray.origin, f.scene.lights);

  glm::vec3 color;
  if (f.scene.raytrace.shadows && !f.scene.lights.empty()) {
    float stackVis[kMaxLightsOnStack];
    std::vector<float> heapVis;
    float* vis = stackVis;
    if (f.scene.lights.size() > kMaxLightsOnStack) {
      heapVis.resize(f.scene.lights.size());
      vis = heapVis.data();
    }
    lightVisibility(f, hit.position, N, hit.geometricNormal, rng, vis);
    color = shadePoint(f.ctx, m, hit.position, N, ray.origin, f.scene.lights, vis);
  } else {
    color = shadePoint(f.ctx, m, hit.position, N, ray.origin, f.scene.lights);
  }
  if (depth >= f.scene.raytrace.depth || (m.reflection <= 0.0f && m.transparency <= 0.0f))
    return color;

  const glm::vec3 d = ray.direction;
  const glm::vec3 mirror = mirrorDirection(d, N);
  // Entering the object when the ray meets its outside (geometric normal against the ray);
  // outside is a medium of index 1.
  const bool entering = glm::dot(hit.geometricNormal, d) < 0.0f;
  const float nFrom = entering ? 1.0f : m.ior, nTo = entering ? m.ior : 1.0f;
  glm::vec3 refracted = mirror;  // under total internal reflection, the mirror direction
  const bool tir = !refractDirection(d, N, nFrom / nTo, refracted);
  float kr = m.reflection, kt = m.transparency;
  if (m.fresnel && kt > 0.0f) {
    // Schlick weighting (a documented switch): the reflected share of kt goes to the mirror.
    const float R = tir ? 1.0f : schlick(d, N, nFrom, nTo);
    kr += kt * R;
    kt *= 1.0f - R;
  }
  if (kr > 0.0f && rng.raysLeft > 0) {
    --rng.raysLeft;
    const Ray r{leaveSurface(hit.position, hit.geometricNormal, mirror), mirror};
    color += kr * traceRay(f, r, depth + 1, rng);
  }
  if (kt > 0.0f && rng.raysLeft > 0) {
    --rng.raysLeft;
    const Ray r{leaveSurface(hit.position, hit.geometricNormal, refracted), refracted};
    color += kt * traceRay(f, r, depth + 1, rng);
  }
  return color;
}

/// A secondary ray: the colour of the first surface it meets, or the background.
template <class B>
glm::vec3 traceRay(const Frame<B>& f, const Ray& ray, int depth, Rng& rng) {
  SurfaceHit hit;
  if (!f.backend.intersect(ray, 0.0f, std::numeric_limits<float>::infinity(), hit))
    return f.scene.background;
  return shadeHit(f, ray, hit, depth, rng);
}

/// A primary ray through image point (x, y) (Camera::rayThrough's): clipped by depth along the
/// view axis against the near and far planes, as OpenGL does; false when it looks away from
/// the view axis.
inline bool primaryRay(const Camera& cam, const PixelRays& rays, glm::vec3 forward, float x,
                       float y, Ray& ray, float& tnear, float& tfar) {
  ray = rays.through(x, y);
  const float cosAxis = glm::dot(ray.direction, forward);
  if (cosAxis <= 0.0f) return false;
  tnear = cam.near / cosAxis;
  tfar = cam.far / cosAxis;
  return true;
}

/// Pixels [i0, i0+n) of row j (n <= 8) at one sample through each centre, traced as one
/// packet of 8 rays.
template <class B>
void shadeSpan(const Frame<B>& f, Image& img, int i0, int n, int j) {
  Ray rays[8];
  float tnear[8], tfar[8];
  int valid[8];
  for (int k = 0; k < 8; ++k) {
    valid[k] = 0;
    tnear[k] = 0.0f;
    tfar[k] = -1.0f;
    rays[k] = Ray{f.scene.camera.position, f.forward};
    if (k < n)
      valid[k] = primaryRay(f.scene.camera, f.pixelRays, f.forward, i0 + k + 0.5f, j + 0.5f,
                            rays[k], tnear[k], tfar[k]);
  }
  SurfaceHit hits[8];
  bool found[8];
  f.backend.intersect8(rays, tnear, tfar, valid, hits, found);
  for (int k = 0; k < n; ++k) {
    const std::size_t pixel = static_cast<std::size_t>(j) * f.width + i0 + k;
    Rng rng(pixel, 0, f.scene.raytrace.seed);
    img.at(i0 + k, j - f.y0) =
        found[k] ? shadeHit(f, rays[k], hits[k], 0, rng) : f.scene.background;
    if (f.depth)
      (*f.depth)[pixel - static_cast<std::size_t>(f.y0) * f.width] =
          found[k] ? hits[k].t * glm::dot(rays[k].direction, f.forward)
                   : std::numeric_limits<float>::infinity();
  }
}

/// Pixel (i, j) with several stratified samples: an a × b grid of cells over the pixel, one
/// jittered sample in each of the first `samples` cells; the clamped colours are averaged.
template <class B>
void shadeSupersampled(const Frame<B>& f, Image& img, int i, int j) {
  const int n = f.samples;
  const int a = std::max(1, static_cast<int>(std::floor(std::sqrt(static_cast<float>(n)))));
  const int b = (n + a - 1) / a;
  const std::size_t pixel = static_cast<std::size_t>(j) * f.width + i;
  const Camera& cam = f.scene.camera;
  glm::vec3 sum(0.0f);
  for (int s = 0; s < n; ++s) {
    Rng rng(pixel, static_cast<std::uint64_t>(s) + 1, f.scene.raytrace.seed);
    const float x = i + ((s % a) + rng.uniform()) / a, y = j + ((s / a) + rng.uniform()) / b;
    Ray ray;
    float tnear = 0, tfar = 0;
    SurfaceHit hit;
    glm::vec3 c = f.scene.background;
    if (primaryRay(cam, f.pixelRays, f.forward, x, y, ray, tnear, tfar) &&
        f.backend.intersect(ray, tnear, tfar, hit))
      c = shadeHit(f, ray, hit, 0, rng);
    sum += glm::clamp(c, glm::vec3(0.0f), glm::vec3(1.0f));
  }
  img.at(i, j - f.y0) = sum / static_cast<float>(n);
  if (f.depth) {  // overlays are depth-tested against the surface seen at the pixel centre
    Ray ray;
    float tnear = 0, tfar = 0;
    SurfaceHit hit;
    const bool ok = primaryRay(cam, f.pixelRays, f.forward, i + 0.5f, j + 0.5f, ray, tnear, tfar) &&
                    f.backend.intersect(ray, tnear, tfar, hit);
    (*f.depth)[pixel - static_cast<std::size_t>(f.y0) * f.width] =
        ok ? hit.t * glm::dot(ray.direction, f.forward) : std::numeric_limits<float>::infinity();
  }
}

}  // namespace tracer

/// Traces the scene on `backend` top to bottom in bands of plan.bandRows rows, calls
/// `tileDone()` after each 16x16 tile (from any thread) and hands each finished band (the
/// picture's full width, rows y0 .. y0 + band.height − 1, overlays drawn) to `sink`; the
/// pixels are render()'s (illum/cpu/render.h). Throws Interrupted (RenderOptions::cancelled).
template <class B, class TileDone>
void traceBands(const B& backend, const Scene& scene, const RenderOptions& options,
                const TracePlan& plan, TileDone&& tileDone,
                const std::function<void(Image& band, int y0)>& sink) {
  std::vector<float> depth;
  tracer::Frame<B> f{scene,
                     backend,
                     {},
                     PixelRays(scene.camera, options.width, options.height),
                     scene.camera.forward(),
                     options.width,
                     options.height,
                     0,
                     scene.overlays.empty() ? nullptr : &depth,
                     tracer::needsWhitted(scene),
                     plan.samples};
  f.ctx.model = options.model.value_or(scene.model);
  f.ctx.components = options.components;
  f.ctx.sceneAmbient = scene.ambient;
  f.ctx.infiniteViewer = -f.forward;  // OpenGL's V = (0,0,1) in eye space, in world space

  const int kTile = tracer::kTile;
  const int tilesX = (options.width + kTile - 1) / kTile;
  std::atomic<bool> cancelled{false};
  const OverlayGeometry overlays = overlayGeometry(scene.overlays);
  Image img;
  for (int y0 = 0; y0 < options.height; y0 += plan.bandRows) {
    const int rows = std::min(plan.bandRows, options.height - y0);
    if (img.height != rows || img.pixels.size() != static_cast<std::size_t>(options.width) * rows)
      img = Image(options.width, rows);  // (the sink may have moved the last band away)
    if (f.depth) depth.assign(static_cast<std::size_t>(options.width) * rows, 0.0f);
    f.y0 = y0;
    const int tiles = tilesX * ((rows + kTile - 1) / kTile);
    parallelFor(0, tiles, [&](int t) {
      if (cancelled.load(std::memory_order_relaxed)) return;
      if (options.cancelled && options.cancelled()) {
        cancelled = true;
        return;
      }
      const int tx = (t % tilesX) * kTile;
      const int ty = y0 + (t / tilesX) * kTile;
      const int x1 = std::min(tx + kTile, options.width);
      const int y1 = std::min(ty + kTile, y0 + rows);
      for (int j = ty; j < y1; ++j) {
        if (f.samples > 1) {
          for (int i = tx; i < x1; ++i) tracer::shadeSupersampled(f, img, i, j);
        } else {
          for (int i = tx; i < x1; i += 8) tracer::shadeSpan(f, img, i, std::min(8, x1 - i), j);
        }
      }
      tileDone();
    });
    if (cancelled) throw Interrupted();
    // Overlays over the band, depth-tested against its surfaces (they are clipped to the
    // picture first, so each band costs at most a pass along every line).
    if (!scene.overlays.empty())
      rasterizeOverlay(img, depth, scene.camera, overlays, options.height, y0);
    sink(img, y0);
  }
}

}  // namespace illum
