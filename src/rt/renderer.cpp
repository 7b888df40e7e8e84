// The CPU reference renderer: one primary ray through each pixel centre (SPEC §7), Embree
// for the nearest hit, the scene's model for the colour. Tiles over all cores with TBB.

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <glm/geometric.hpp>

#include "embree_scene.h"
#include "illum/error.h"
#include "illum/render.h"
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
};

// Colour of the primary ray of pixel (i, j).
glm::vec3 shadePixel(const Frame& f, int i, int j) {
  const Camera& cam = f.scene.camera;
  const Ray ray = cam.pixelRay(i, j, f.width, f.height);
  // Clip against the near and far planes as OpenGL does: by depth along the view axis,
  // not by distance along the ray.
  const float cosAxis = glm::dot(ray.direction, f.forward);
  rt::SurfaceHit hit;
  if (cosAxis <= 0.0f || !f.embree.intersect(ray, cam.near / cosAxis, cam.far / cosAxis, hit))
    return f.scene.background;
  const Object& obj = f.scene.objects[hit.object];
  // Light the side facing the viewer (SPEC §7).
  const glm::vec3 N = glm::dot(hit.normal, ray.direction) > 0.0f ? -hit.normal : hit.normal;
  return shadePoint(f.ctx, obj.material, hit.position, N, cam.position, f.scene.lights);
}

}  // namespace

Image render(const Scene& scene, const RenderOptions& options) {
  if (options.width <= 0 || options.height <= 0)
    throw InputError("image size must be positive, got " + std::to_string(options.width) + "x" +
                     std::to_string(options.height));
  const rt::EmbreeScene embree(scene);
  Frame f{scene, embree, {}, scene.camera.forward(), options.width, options.height};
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
                            for (int i = tx; i < x1; ++i) img.at(i, j) = shadePixel(f, i, j);
                          progress.advance();
                        }
                      });
  }
  if (cancelled) throw Interrupted();
  return img;
}

}  // namespace illum
