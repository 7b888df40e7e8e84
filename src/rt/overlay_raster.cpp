#include "overlay_raster.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace illum::rt {
namespace {

// A point in screen space (pixels, y down) with its eye-space depth.
struct ScreenPoint {
  float x, y, depth;
};

struct View {
  glm::vec3 r, u, f, eye;
  float tanHalf, aspect;
  int W, H;

  float depthOf(glm::vec3 p) const { return glm::dot(p - eye, f); }
  ScreenPoint project(glm::vec3 p) const {
    const glm::vec3 d = p - eye;
    const float z = glm::dot(d, f);
    const float ndcX = glm::dot(d, r) / (z * tanHalf * aspect);
    const float ndcY = glm::dot(d, u) / (z * tanHalf);
    return {(ndcX + 1.0f) * 0.5f * W, (1.0f - ndcY) * 0.5f * H, z};
  }
};

void plot(Image& img, const std::vector<float>& depth, const OverlayGeometry& o, int x, int y,
          float z, glm::vec3 color) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  const std::size_t k = static_cast<std::size_t>(y) * img.width + x;
  if (!o.onTop && z > depth[k]) return;  // GL_LEQUAL against the surface
  img.pixels[k] = color;
}

}  // namespace

void rasterizeOverlay(Image& img, const std::vector<float>& depth, const Camera& camera,
                      const OverlayGeometry& o) {
  View v;
  camera.basis(v.r, v.u, v.f);
  v.eye = camera.position;
  v.tanHalf = std::tan(glm::radians(camera.fovy) * 0.5f);
  v.W = img.width;
  v.H = img.height;
  v.aspect = static_cast<float>(v.W) / v.H;

  for (std::size_t s = 0; s + 1 < o.lines.size(); s += 2) {
    glm::vec3 a = o.lines[s].position, b = o.lines[s + 1].position;
    const glm::vec3 color = o.lines[s].color;
    // Clip to the near and far planes in eye space.
    float da = v.depthOf(a), db = v.depthOf(b);
    if ((da < camera.near && db < camera.near) || (da > camera.far && db > camera.far)) continue;
    if (da < camera.near) a = a + (b - a) * ((camera.near - da) / (db - da)), da = camera.near;
    if (db < camera.near) b = b + (a - b) * ((camera.near - db) / (da - db)), db = camera.near;
    const ScreenPoint p = v.project(a), q = v.project(b);
    const float dx = q.x - p.x, dy = q.y - p.y;
    const bool xMajor = std::abs(dx) >= std::abs(dy);
    const float len = xMajor ? dx : dy;
    if (len == 0.0f) continue;
    // Pixel centres along the major axis in [start, end), as GL's line rasterisation.
    const float a0 = xMajor ? p.x : p.y, a1 = xMajor ? q.x : q.y;
    const int first = static_cast<int>(std::ceil(std::min(a0, a1) - 0.5f));
    const int last = static_cast<int>(std::ceil(std::max(a0, a1) - 0.5f)) - 1;
    for (int i = first; i <= last; ++i) {
      const float t = (i + 0.5f - a0) / len;
      if (t < 0.0f || t > 1.0f) continue;
      const float minor = xMajor ? p.y + t * dy : p.x + t * dx;
      const int m = static_cast<int>(std::floor(minor));
      // Depth: 1/z is linear in screen space.
      const float z = 1.0f / ((1.0f - t) / p.depth + t / q.depth);
      if (xMajor) plot(img, depth, o, i, m, z, color);
      else plot(img, depth, o, m, i, z, color);
    }
  }
  for (const OverlayVertex& pt : o.points) {
    const float z = v.depthOf(pt.position);
    if (z < camera.near || z > camera.far) continue;
    const ScreenPoint p = v.project(pt.position);
    const float h = 0.5f * o.pointSize;
    // Pixel centres inside the square of side pointSize centred on the point.
    for (int y = static_cast<int>(std::ceil(p.y - h - 0.5f)); y + 0.5f < p.y + h; ++y)
      for (int x = static_cast<int>(std::ceil(p.x - h - 0.5f)); x + 0.5f < p.x + h; ++x)
        plot(img, depth, o, x, y, z, pt.color);
  }
}

}  // namespace illum::rt
