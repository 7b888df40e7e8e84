#pragma once
// Which triangles of a mesh can give a pixel this frame: the triangles outside the view, those
// too small to cover a pixel centre and (for solids) the back faces produce no fragment when
// OpenGL rasterises them, so dropping them first changes no pixel. The OpenGL renderer does
// this on the CPU, on all cores, before a software rasteriser (llvmpipe, whose geometry stage
// runs on one thread) sees the mesh: docs/performance.md.

#include <cstddef>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace illum {

/// What the rasteriser will do with the mesh this frame.
struct ScreenCullOptions {
  glm::mat4 clipFromObject{1.0f};  ///< projection · view · model, as the vertex shader computes
  /// |projection · view| · |model| (entrywise absolute values): bounds the rounding of the
  /// shader's two products; left zero, |clipFromObject| is used.
  glm::mat4 clipFromObjectAbs{0.0f};
  int width = 0, height = 0;  ///< the viewport, in pixels (single-sampled)
  /// Which faces GL culls: 0 none (two-sided), +1 the clockwise ones in window coordinates
  /// (glFrontFace(GL_CCW) + glCullFace(GL_BACK)), −1 the counter-clockwise ones (GL_CW).
  int cullWinding = 0;
};

/// Scratch memory of cullTriangles, kept between frames so that a frame allocates nothing.
struct ScreenCullScratch {
  struct Vertex {
    float x, y;          ///< window coordinates (pixels, y up), when `sure`
    std::uint32_t out;   ///< the clip planes the vertex is surely outside of (6 bits)
    std::uint32_t sure;  ///< 1 when w > 0 and x, y are known to 1/128 pixel
  };
  std::vector<Vertex> vertices;  ///< per vertex, by classifyVertices
};

/// Writes into kept[0, n) and returns n: the triangles that may produce a fragment when
/// OpenGL rasterises them single-sampled with pixel-centre sampling, no depth clamp and the
/// culling of `o`, in their original order. Drops only those that surely produce none: all
/// three corners outside one clip plane; corners in front of the eye whose window bounding
/// box, widened by 1/32 pixel, holds no pixel centre of the viewport; back faces (by more
/// than the rounding of the vertex positions) when o.cullWinding is set. Float rounding is
/// bounded per vertex: a corner whose window position is not known to 1/128 pixel never lets
/// its triangle be dropped by the last two tests. `kept` must hold triangles.size() entries.
/// Parallel (TBB). The same as classifyVertices followed by keepTriangles over all triangles.
std::size_t cullTriangles(const std::vector<glm::vec3>& positions,
                          const std::vector<glm::uvec3>& triangles, const ScreenCullOptions& o,
                          ScreenCullScratch& scratch, glm::uvec3* kept);

/// The first step of cullTriangles: where vertices [begin, end) land (parallel; sizes the
/// scratch for all of `positions`, allocating only when their number changed). Ranges let a
/// caller classify the vertices of the next triangles while it draws the last ones.
void classifyVertices(const std::vector<glm::vec3>& positions, const ScreenCullOptions& o,
                      ScreenCullScratch& scratch, std::size_t begin, std::size_t end);

/// The second step, for triangles [begin, end): writes those kept, in order, into
/// kept[0, n) and returns n (kept must hold end − begin entries). Reads `scratch` only, so
/// several ranges may run at once (the renderer culls the next range while it draws one).
std::size_t keepTriangles(const std::vector<glm::uvec3>& triangles, std::size_t begin,
                          std::size_t end, const ScreenCullOptions& o,
                          const ScreenCullScratch& scratch, glm::uvec3* kept);

}  // namespace illum
