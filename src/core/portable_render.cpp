// The tracer on the portable BVH (illum/portable_render.h).

#include "illum/portable_render.h"

#include <utility>

#include "illum/bvh_scene.h"
#include "illum/tracer.h"

namespace illum {

Image renderPortable(const Scene& scene, const RenderOptions& options) {
  const TracePlan plan = planTrace(scene, options, options.height);
  const BvhScene bvh(scene);
  Image out;
  traceBands(
      bvh, scene, options, plan, [] {}, [&out](Image& band, int) { out = std::move(band); });
  return out;
}

}  // namespace illum
