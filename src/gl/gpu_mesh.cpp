// GpuMesh (gpu_mesh.h): the upload, and the culled draw that overlaps culling the next range
// of triangles (a TBB task; in turn on the web, gl/tasks.h) with drawing the last one.

#include "gl/gpu_mesh.h"

#include <algorithm>

#include "gl/mesh_topology.h"
#include "gl/tasks.h"

namespace illum::gl {
namespace {

constexpr std::size_t kCullRange = 65536;  // triangles culled, then drawn, at a time

}  // namespace

void GpuMesh::upload(const Mesh& m, bool findSolid) {
  solid = findSolid && boundsSolid(m);
  m.bounds(lo, hi);
  Mesh copy;
  const Mesh* src = &m;
  if (m.normals.size() != m.positions.size()) {
    copy = m;
    copy.computeNormalsIfMissing();
    src = &copy;
  }
  std::vector<float> data;
  data.reserve(src->positions.size() * 6);
  for (std::size_t i = 0; i < src->positions.size(); ++i) {
    const glm::vec3 p = src->positions[i], n = src->normals[i];
    data.insert(data.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
  }
  glGenVertexArrays(1, &vao);
  glGenBuffers(1, &vbo);
  glGenBuffers(1, &ibo);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(src->triangles.size() * sizeof(glm::uvec3)),
               src->triangles.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  indexCount = static_cast<GLsizei>(src->triangles.size() * 3);
  positions = src->positions;
  triangles = src->triangles;
}

void GpuMesh::release() {
  if (vao) glDeleteVertexArrays(1, &vao);
  if (vbo) glDeleteBuffers(1, &vbo);
  if (ibo) glDeleteBuffers(1, &ibo);
  if (keptVao) glDeleteVertexArrays(1, &keptVao);
  if (keptIbo) glDeleteBuffers(1, &keptIbo);
  if (edgeVao) glDeleteVertexArrays(1, &edgeVao);
  if (edgeIbo) glDeleteBuffers(1, &edgeIbo);
  vao = vbo = ibo = keptVao = keptIbo = edgeVao = edgeIbo = 0;
  edgeIndexCount = 0;
  solid = false;
  positions = {};
  triangles = {};
  kept = {};
  rangeKept = {};
  rangeVertices = {};
  scratch = {};
}

std::size_t GpuMesh::drawKept(const ScreenCullOptions& o) {
  if (keptVao == 0) {  // first culled draw: the second index buffer, full size, once
    kept.resize(triangles.size());
    rangeKept.resize((triangles.size() + kCullRange - 1) / kCullRange);
    rangeVertices.assign(rangeKept.size(), 0);
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      const glm::uvec3 v = triangles[t];
      std::size_t& top = rangeVertices[t / kCullRange];
      top = std::max<std::size_t>(top, std::max(v.x, std::max(v.y, v.z)) + std::size_t{1});
    }
    for (std::size_t r = 1; r < rangeVertices.size(); ++r)
      rangeVertices[r] = std::max(rangeVertices[r], rangeVertices[r - 1]);
    glGenVertexArrays(1, &keptVao);
    glGenBuffers(1, &keptIbo);
    glBindVertexArray(keptVao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, keptIbo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(kept.size() * sizeof(glm::uvec3)),
                 nullptr, GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<const void*>(3 * sizeof(float)));
  }
  // Range r needs the vertices below rangeVertices[r] (the largest index of ranges 0..r):
  // each task classifies those the ranges before did not, then culls its triangles. Where a
  // mesh's indices jump about, the first range classifies nearly all of them.
  const auto cull = [this, &o](std::size_t r) {
    classifyVertices(positions, o, scratch, r ? rangeVertices[r - 1] : 0, rangeVertices[r]);
    rangeKept[r] = keepTriangles(triangles, r * kCullRange, (r + 1) * kCullRange, o, scratch,
                                 kept.data() + r * kCullRange);
  };
  glBindVertexArray(keptVao);
  tasks::TaskGroup next;
  cull(0);
  std::size_t total = 0;
  for (std::size_t r = 0; r < rangeKept.size(); ++r) {
    if (r + 1 < rangeKept.size()) next.run([&cull, r] { cull(r + 1); });
    if (const std::size_t n = rangeKept[r]) {
      const auto bytes = static_cast<GLintptr>(total * sizeof(glm::uvec3));
      glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, bytes,
                      static_cast<GLsizeiptr>(n * sizeof(glm::uvec3)),
                      kept.data() + r * kCullRange);
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(n * 3), GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(bytes));
      total += n;
    }
    next.wait();
  }
  return total;
}

void GpuMesh::draw() const {
  glBindVertexArray(vao);
  glDrawElements(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr);
}

void GpuMesh::drawEdges() {
  if (edgeVao == 0) {
    std::vector<GLuint> edges;
    edges.reserve(triangles.size() * 6);
    for (const glm::uvec3& t : triangles) edges.insert(edges.end(), {t.x, t.y, t.y, t.z, t.z, t.x});
    glGenVertexArrays(1, &edgeVao);
    glGenBuffers(1, &edgeIbo);
    glBindVertexArray(edgeVao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edgeIbo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(edges.size() * sizeof(GLuint)),
                 edges.data(), GL_STATIC_DRAW);
    edgeIndexCount = static_cast<GLsizei>(edges.size());
  }
  glBindVertexArray(edgeVao);
  glDrawElements(GL_LINES, edgeIndexCount, GL_UNSIGNED_INT, nullptr);
}

}  // namespace illum::gl
