// The CPU reference renderer: the core's tracer (illum/tracer.h: primary rays through the pixel
// centres, shading, shadows, mirrors, refraction, samples, overlays; tiles over all cores) on
// Embree (embree_scene.h, 8-ray packets for the primary rays), with a progress bar.

#include <utility>

#include "embree_scene.h"
#include "illum/cpu/render.h"
#include "illum/tracer.h"
#include "progress.h"

namespace illum {

void renderBands(const Scene& scene, const RenderOptions& options, int bandRows,
                 const std::function<void(Image& band, int y0)>& sink) {
  const TracePlan plan = planTrace(scene, options, bandRows);
  const cpu::EmbreeScene embree(scene);
  cpu::Progress progress(plan.tiles, options.progress);
  traceBands(
      embree, scene, options, plan, [&progress] { progress.advance(); }, sink);
}

Image render(const Scene& scene, const RenderOptions& options) {
  Image out;
  renderBands(scene, options, options.height, [&out](Image& band, int) { out = std::move(band); });
  return out;
}

}  // namespace illum
