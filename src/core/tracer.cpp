// The tracer's parts that do not depend on the intersection backend (illum/tracer.h).

#include "illum/tracer.h"

#include <climits>
#include <string>

namespace illum {

TracePlan planTrace(const Scene& scene, const RenderOptions& options, int bandRows) {
  if (options.width <= 0 || options.height <= 0)
    throw InputError("image size must be positive, got " + std::to_string(options.width) + "x" +
                     std::to_string(options.height));
  TracePlan plan;
  plan.samples = options.samples.value_or(scene.raytrace.samples);
  if (plan.samples < 1 || plan.samples > 65536)
    throw InputError("samples per pixel must be in [1, 65536], got " +
                     std::to_string(plan.samples));
  if (bandRows <= 0) bandRows = options.height;
  plan.bandRows = std::min(bandRows, options.height);
  const int kTile = tracer::kTile;
  const std::size_t tilesX = (static_cast<std::size_t>(options.width) + kTile - 1) / kTile;
  const auto tileRows = [](int rows) {
    return (static_cast<std::size_t>(rows) + kTile - 1) / kTile;
  };
  if (tilesX * tileRows(plan.bandRows) > static_cast<std::size_t>(INT_MAX))
    throw InputError("image too large: " + std::to_string(options.width) + "x" +
                     std::to_string(options.height));
  for (int y0 = 0; y0 < options.height; y0 += plan.bandRows)
    plan.tiles += tilesX * tileRows(std::min(plan.bandRows, options.height - y0));
  return plan;
}

namespace tracer {

bool needsWhitted(const Scene& s) {
  if (s.raytrace.shadows && !s.lights.empty()) return true;
  if (s.raytrace.depth <= 0) return false;
  for (const Object& o : s.objects)
    if (o.material.reflection > 0.0f || o.material.transparency > 0.0f) return true;
  return false;
}

}  // namespace tracer
}  // namespace illum
