// The triangles that can give a pixel this frame (src/gl/screen_culling.h).
//
// OpenGL produces a fragment for a pixel only where a triangle covers the pixel's centre
// (OpenGL 4.5 core §14.6.1, single-sampled polygon rasterisation), after clipping to
// −w ≤ x, y, z ≤ w (§13.7) and face culling by the sign of the window-space area (§14.6.1).
// Each test below drops a triangle only when that is sure despite float rounding: the
// shader's clip coordinates and ours differ by a few units in the last place of the
// magnitudes that enter them, which is bounded per vertex, and the rasteriser then snaps the
// window positions to 1/256 pixel (llvmpipe; GPUs use 1/256 or finer). Both together stay
// inside the 1/32 pixel by which a triangle is widened.

#include "gl/screen_culling.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <glm/vec4.hpp>

#include "gl/tasks.h"

namespace illum {
namespace {

using Range = tasks::Range;

// Bound on how far our clip coordinates and the shader's can differ, relative to the
// magnitudes summed into them: 16 units in the last place of float (the shader rounds in two
// 4-term products, clipFromWorld · (worldFromObject · p), we in clipFromObject's product and
// one more; each rounds at most a few times per term).
constexpr float kRound = 16.0f / 16777216.0f;
// A window position known to within this is "sure" (snapping adds 1/512 more).
constexpr float kSure = 1.0f / 128.0f;
// How far outside a triangle (and its bounding box) every pixel centre must lie for it to be
// dropped: the rounding above plus the rasteriser's snapping, with room to spare.
constexpr float kMargin = 1.0f / 32.0f;
constexpr std::size_t kChunk = 8192;    // triangles per task; kept in order chunk by chunk
constexpr std::size_t kMaxChunks = 64;  // tasks per parallel pass (their counts on the stack)

ScreenCullScratch::Vertex classify(const glm::vec4& c, const glm::vec4& m, float halfW,
                                   float halfH) {
  // c: clip coordinates; m: bound of the magnitudes summed into each (|A|·|p|).
  const float ex = kRound * m.x, ey = kRound * m.y, ez = kRound * m.z, ew = kRound * m.w;
  ScreenCullScratch::Vertex v{0.0f, 0.0f, 0u, 0u};
  // Outside a plane only when farther than both roundings together.
  if (c.x - c.w > ex + ew) v.out |= 1u;
  if (-c.x - c.w > ex + ew) v.out |= 2u;
  if (c.y - c.w > ey + ew) v.out |= 4u;
  if (-c.y - c.w > ey + ew) v.out |= 8u;
  if (c.z - c.w > ez + ew) v.out |= 16u;
  if (-c.z - c.w > ez + ew) v.out |= 32u;
  if (!(c.w > 2.0f * ew) || !std::isfinite(c.x) || !std::isfinite(c.y)) return v;
  const float nx = c.x / c.w, ny = c.y / c.w;
  // |d(x/w)| ≤ (ex + |x/w|·ew) / (w − ew), in NDC; times half the viewport in pixels.
  const float errX = (ex + std::fabs(nx) * ew) / (c.w - ew) * halfW;
  const float errY = (ey + std::fabs(ny) * ew) / (c.w - ew) * halfH;
  if (!(errX <= kSure && errY <= kSure) || !(std::fabs(nx) <= 16.0f && std::fabs(ny) <= 16.0f))
    return v;
  v.x = (nx + 1.0f) * halfW;  // window coordinates, as glViewport(0, 0, W, H) maps NDC
  v.y = (ny + 1.0f) * halfH;
  v.sure = 1u;
  return v;
}

// floor and ceil for the bounded values of sure vertices (|x| < 2^24), without the libm
// calls that x86-64's baseline instruction set (no SSE4.1 rounding) would make.
inline int floorInt(float x) {
  const int i = static_cast<int>(x);
  return i - (static_cast<float>(i) > x);
}
inline int ceilInt(float x) {
  const int i = static_cast<int>(x);
  return i + (static_cast<float>(i) < x);
}

// Whether a triangle surely gives no fragment.
bool dropped(const ScreenCullScratch::Vertex& a, const ScreenCullScratch::Vertex& b,
             const ScreenCullScratch::Vertex& c, int width, int height, int cullWinding) {
  if (a.out & b.out & c.out) return true;  // outside one clip plane
  if (!(a.sure & b.sure & c.sure)) return false;
  const float x0 = std::min(std::min(a.x, b.x), c.x), x1 = std::max(std::max(a.x, b.x), c.x);
  const float y0 = std::min(std::min(a.y, b.y), c.y), y1 = std::max(std::max(a.y, b.y), c.y);
  // Twice the signed window-space area (counter-clockwise positive, y up, as GL computes
  // it); moving each corner by δ changes it by at most 2δ(|e1| + |e2|) + 4δ² with
  // |e| ≤ (x1 − x0) + (y1 − y0): below the tolerance for δ = 1/128 + 1/512.
  const float area2 = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
  const float tolerance = 0.05f * ((x1 - x0) + (y1 - y0)) + 0.002f;
  if (cullWinding != 0 && static_cast<float>(cullWinding) * area2 < -tolerance) return true;
  // Pixel centres i + 0.5 with 0 ≤ i < W inside [x0 − margin, x1 + margin]: none → no fragment.
  const int i0 = std::max(ceilInt(x0 - kMargin - 0.5f), 0),
            i1 = std::min(floorInt(x1 + kMargin - 0.5f), width - 1);
  const int j0 = std::max(ceilInt(y0 - kMargin - 0.5f), 0),
            j1 = std::min(floorInt(y1 + kMargin - 0.5f), height - 1);
  // The few pixel centres of a small triangle's box: dropped when none lies inside the
  // triangle widened by kMargin (each edge line moved out by that distance: E ≥ −margin·|e|,
  // compared squared). Slivers whose winding is uncertain are kept.
  const bool sliver = !(std::fabs(area2) > tolerance);
  const float s = area2 > 0.0f ? 1.0f : -1.0f;  // oriented counter-clockwise: inside is E ≥ 0
  const float ex[3] = {s * (b.x - a.x), s * (c.x - b.x), s * (a.x - c.x)};
  const float ey[3] = {s * (b.y - a.y), s * (c.y - b.y), s * (a.y - c.y)};
  const float px[3] = {a.x, b.x, c.x}, py[3] = {a.y, b.y, c.y};
  const auto inside = [&](float x, float y) {
    bool in = true;
    for (int k = 0; k < 3; ++k) {
      const float e = ex[k] * (y - py[k]) - ey[k] * (x - px[k]);
      in = in & ((e >= 0.0f) | (e * e <= kMargin * kMargin * (ex[k] * ex[k] + ey[k] * ey[k])));
    }
    return in;
  };
  const bool empty = (i0 > i1) | (j0 > j1);
  if ((i1 > i0) | (j1 > j0)) {  // more than one centre (or an empty box, wide the other way)
    if (empty) return true;
    if ((i1 - i0 + 1) * (j1 - j0 + 1) > 16 || sliver) return false;
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        if (inside(static_cast<float>(i) + 0.5f, static_cast<float>(j) + 0.5f)) return false;
    return true;
  }
  // No centre or one, the usual case where triangles are about a pixel: without branches,
  // since whether a triangle holds its one centre is a coin toss no predictor learns.
  return empty | (!sliver & !inside(static_cast<float>(i0) + 0.5f, static_cast<float>(j0) + 0.5f));
}

}  // namespace

void classifyVertices(const std::vector<glm::vec3>& positions, const ScreenCullOptions& o,
                      ScreenCullScratch& scratch, std::size_t begin, std::size_t end) {
  const glm::mat4& A = o.clipFromObject;
  glm::mat4 absA = o.clipFromObjectAbs;
  bool zero = true;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) zero = zero && absA[c][r] == 0.0f;
  if (zero)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) absA[c][r] = std::fabs(A[c][r]);
  const float halfW = 0.5f * static_cast<float>(o.width),
              halfH = 0.5f * static_cast<float>(o.height);
  if (scratch.vertices.size() != positions.size()) scratch.vertices.resize(positions.size());
  end = std::min(end, positions.size());
  if (begin >= end) return;
  tasks::forRanges(begin, end, 4096, [&](const Range& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const glm::vec4 p(positions[i], 1.0f);
      const glm::vec4 m = absA * glm::vec4(glm::abs(positions[i]), 1.0f);
      scratch.vertices[i] = classify(A * p, m, halfW, halfH);
    }
  });
}

std::size_t keepTriangles(const std::vector<glm::uvec3>& triangles, std::size_t begin,
                          std::size_t end, const ScreenCullOptions& o,
                          const ScreenCullScratch& scratch, glm::uvec3* kept) {
  end = std::min(end, triangles.size());
  if (begin >= end) return 0;
  const std::size_t n = end - begin, chunks = (n + kChunk - 1) / kChunk;
  if (chunks > kMaxChunks) {  // longer ranges: piece by piece, each in parallel
    std::size_t total = 0;
    for (std::size_t b = begin; b < end; b += kMaxChunks * kChunk)
      total += keepTriangles(triangles, b, std::min(end, b + kMaxChunks * kChunk), o, scratch,
                             kept + total);
    return total;
  }
  std::array<std::size_t, kMaxChunks> chunkKept{};
  const std::size_t nv = scratch.vertices.size();
  const ScreenCullScratch::Vertex* v = scratch.vertices.data();
  tasks::forRanges(0, chunks, 1, [&](const Range& r) {
    for (std::size_t k = r.begin(); k != r.end(); ++k) {
      glm::uvec3* out = kept + k * kChunk;
      std::size_t count = 0;
      const std::size_t last = std::min(end, begin + (k + 1) * kChunk);
      for (std::size_t t = begin + k * kChunk; t < last; ++t) {
        const glm::uvec3 tri = triangles[t];
        // An index out of range is left to the driver, untouched (it is validated upstream).
        if (tri.x >= nv || tri.y >= nv || tri.z >= nv ||
            !dropped(v[tri.x], v[tri.y], v[tri.z], o.width, o.height, o.cullWinding))
          out[count++] = tri;
      }
      chunkKept[k] = count;
    }
  });
  // Close the gaps chunk by chunk; each chunk moves left, over space already read.
  std::size_t total = 0;
  for (std::size_t k = 0; k < chunks; ++k) {
    const std::size_t c = chunkKept[k];
    if (total != k * kChunk && c > 0)
      std::memmove(kept + total, kept + k * kChunk, c * sizeof(glm::uvec3));
    total += c;
  }
  return total;
}

std::size_t cullTriangles(const std::vector<glm::vec3>& positions,
                          const std::vector<glm::uvec3>& triangles, const ScreenCullOptions& o,
                          ScreenCullScratch& scratch, glm::uvec3* kept) {
  classifyVertices(positions, o, scratch, 0, positions.size());
  return keepTriangles(triangles, 0, triangles.size(), o, scratch, kept);
}

}  // namespace illum
