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

// The texture multiplies the colour; a bump map tilts N by the height's gradient along the
// tangent frame, N' = normalize(N − s (h_u T + h_v B)); a normal map replaces N by
// T n_x + B n_y + N n_z with n = 2·rgb − 1 (tangent space, T = ∂P/∂u, B = N × T)
// (docs/model.md §5, docs/raytracing.md).
void applyDetail(const Material& m, const SurfaceHit& hit, Material& out, glm::vec3& N) {
  out = m;
  if (m.texture.present()) out.color = m.color * m.texture.sample(hit.uv);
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

bool needsWhitted(const Scene& s) {
  if (s.raytrace.shadows && !s.lights.empty()) return true;
  if (s.raytrace.depth <= 0) return false;
  for (const Object& o : s.objects)
    if (o.material.reflection > 0.0f || o.material.transparency > 0.0f) return true;
  return false;
}

}  // namespace tracer
}  // namespace illum
