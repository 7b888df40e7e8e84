#pragma once
// A mesh in GPU buffers, as the OpenGL renderer draws it: whole, or (CPU culling,
// screen_culling.h) only the triangles that can give a pixel this frame.

#include "illum/gl/gl_api.h"

#include <cstddef>
#include <glm/vec3.hpp>
#include <vector>

#include "gl/screen_culling.h"
#include "illum/mesh.h"

namespace illum::gl {

/// One indexed triangle mesh in GPU buffers: interleaved position + normal.
struct GpuMesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei indexCount = 0;
  bool solid = false;            // boundsSolid: back faces may be culled from outside
  glm::vec3 lo{0.0f}, hi{0.0f};  // object-space bounding box
  // CPU culling (screen_culling.h): the geometry on the CPU, and a second index buffer and
  // vertex array for the triangles kept, both made at the first culled draw and reused.
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
  std::vector<glm::uvec3> kept;            // range r's triangles kept from kept[r·kCullRange]
  std::vector<std::size_t> rangeKept;      // how many each range kept
  std::vector<std::size_t> rangeVertices;  // 1 + the largest vertex index of ranges 0..r
  ScreenCullScratch scratch;
  GLuint keptVao = 0, keptIbo = 0;
  // Wireframe where OpenGL ES has no polygon mode (WebGL2): each triangle's three edges as
  // lines, made at the first such draw and reused.
  GLuint edgeVao = 0, edgeIbo = 0;
  GLsizei edgeIndexCount = 0;

  /// Uploads m (normals computed if missing); `findSolid` runs boundsSolid for back-face culling.
  void upload(const Mesh& m, bool findSolid);
  /// Frees the buffers and the CPU copy; the mesh is empty again (vao == 0).
  void release();
  /// Draws the triangles that can give a pixel under `o` (culled on the CPU); returns how
  /// many were handed to GL. The triangles go range by range: while GL (a software
  /// rasteriser's geometry stage, on this thread) draws one range, a TBB task culls the next
  /// (in turn on the web: gl/tasks.h).
  std::size_t drawKept(const ScreenCullOptions& o);
  /// Draws every triangle with the bound program.
  void draw() const;
  /// Draws every triangle's three edges as lines (what glPolygonMode(GL_LINE) draws).
  void drawEdges();
};

}  // namespace illum::gl
