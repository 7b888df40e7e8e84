// The CPU reference renderer: one primary ray through each pixel centre (SPEC §7), Embree
// for the nearest hit, the scene's model for the colour. Tiles over all cores with TBB.

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <glm/geometric.hpp>

#include "embree_scene.h"
#include "illum/error.h"
#include "illum/render.h"
#include "overlay_raster.h"
#include "progress.h"

namespace illum {
namespace {

constexpr int kTile = 16;

struct Frame {
  const Scene& scene;
  const rt::EmbreeScene& embree;
  ShadingContext ctx;
  glm::vec3 forward;
  int width, height;
  std::vector<float>* depth;  ///< eye-space depth per pixel, for overlays (or nullptr)
};

// Colour of a primary ray's hit (SPEC §2 at the hit point).
glm::vec3 shadeHit(const Frame& f, const Ray& ray, const rt::SurfaceHit& hit) {
  const Object& obj = f.scene.objects[hit.object];
  // Light the side facing the viewer (SPEC §7).
  const glm::vec3 N = glm::dot(hit.normal, ray.direction) > 0.0f ? -hit.normal : hit.normal;
  return shadePoint(f.ctx, obj.material, hit.position, N, f.scene.camera.position, f.scene.lights);
}

// Pixels [i0, i0+n) of row j (n <= 8), traced as one Embree packet.
void shadeSpan(const Frame& f, Image& img, int i0, int n, int j) {
  const Camera& cam = f.scene.camera;
  Ray rays[8];
  float tnear[8], tfar[8];
  int valid[8];
  for (int k = 0; k < 8; ++k) {
    valid[k] = 0;
    tnear[k] = 0.0f;
    tfar[k] = -1.0f;
    rays[k] = Ray{cam.position, f.forward};
    if (k >= n) continue;
    rays[k] = cam.pixelRay(i0 + k, j, f.width, f.height);
    // Clip against the near and far planes as OpenGL does: by depth along the view axis,
    // not by distance along the ray.
    const float cosAxis = glm::dot(rays[k].direction, f.forward);
    if (cosAxis <= 0.0f) continue;
    valid[k] = 1;
    tnear[k] = cam.near / cosAxis;
    tfar[k] = cam.far / cosAxis;
  }
  rt::SurfaceHit hits[8];
  bool found[8];
  f.embree.intersect8(rays, tnear, tfar, valid, hits, found);
  for (int k = 0; k < n; ++k) {
    img.at(i0 + k, j) = found[k] ? shadeHit(f, rays[k], hits[k]) : f.scene.background;
    if (f.depth)
      (*f.depth)[static_cast<std::size_t>(j) * f.width + i0 + k] =
          found[k] ? hits[k].t * glm::dot(rays[k].direction, f.forward)
                   : std::numeric_limits<float>::infinity();
  }
}

}  // namespace

Image render(const Scene& scene, const RenderOptions& options) {
  if (options.width <= 0 || options.height <= 0)
    throw InputError("image size must be positive, got " + std::to_string(options.width) + "x" +
                     std::to_string(options.height));
  const rt::EmbreeScene embree(scene);
  std::vector<float> depth;
  if (!scene.overlays.empty()) depth.resize(static_cast<std::size_t>(options.width) * options.height);
  Frame f{scene, embree, {}, scene.camera.forward(), options.width, options.height,
          scene.overlays.empty() ? nullptr : &depth};
  f.ctx.model = options.model.value_or(scene.model);
  f.ctx.components = options.components;
  f.ctx.sceneAmbient = scene.ambient;
  f.ctx.infiniteViewer = -f.forward;  // OpenGL's V = (0,0,1) in eye space, in world space

  Image img(options.width, options.height);
  const int tilesX = (options.width + kTile - 1) / kTile;
  const int tilesY = (options.height + kTile - 1) / kTile;
  const std::size_t tiles = static_cast<std::size_t>(tilesX) * tilesY;
  std::atomic<bool> cancelled{false};
  {
    rt::Progress progress(tiles, options.progress);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tiles, 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t t = r.begin(); t != r.end(); ++t) {
                          if (cancelled.load(std::memory_order_relaxed)) return;
                          if (options.cancelled && options.cancelled()) {
                            cancelled = true;
                            return;
                          }
                          const int tx = static_cast<int>(t % tilesX) * kTile;
                          const int ty = static_cast<int>(t / tilesX) * kTile;
                          const int x1 = std::min(tx + kTile, options.width);
                          const int y1 = std::min(ty + kTile, options.height);
                          for (int j = ty; j < y1; ++j)
                            for (int i = tx; i < x1; i += 8)
                              shadeSpan(f, img, i, std::min(8, x1 - i), j);
                          progress.advance();
                        }
                      });
  }
  if (cancelled) throw Interrupted();
  if (!scene.overlays.empty())
    rt::rasterizeOverlay(img, depth, scene.camera, overlayGeometry(scene.overlays));
  return img;
}

}  // namespace illum
