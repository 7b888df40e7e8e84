// Generated primitives: parametric grids with exact per-vertex normals and uv coordinates.

#include "illum/primitives.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include "illum/parallel.h"

namespace illum {
namespace {

constexpr float kPi = 3.14159265358979323846f;

// Adds the (nu+1)×(nv+1) vertex grid of a parametric surface and its 2·nu·nv triangles.
// f(u, v, position, normal) with u, v in [0,1]; triangles are counter-clockwise when the
// normal is ∂p/∂u × ∂p/∂v.
template <class F>
void addGrid(Mesh& m, int nu, int nv, F f) {
  const std::size_t base = m.positions.size();
  const std::size_t row = static_cast<std::size_t>(nu + 1);
  const std::size_t nVerts = row * static_cast<std::size_t>(nv + 1);
  const std::size_t tBase = m.triangles.size();
  m.positions.resize(base + nVerts);
  m.normals.resize(base + nVerts);
  m.uvs.resize(base + nVerts);
  m.triangles.resize(tBase + 2 * static_cast<std::size_t>(nu) * nv);
  // Rows are independent: fill them in parallel (a million-triangle primitive is common in
  // benchmarks and should not cost more than its BVH).
  parallelFor(0, nv + 1, [&](int j) {
    for (int i = 0; i <= nu; ++i) {
      const float u = static_cast<float>(i) / nu, v = static_cast<float>(j) / nv;
      glm::vec3 p, n;
      f(u, v, p, n);
      const std::size_t k = base + j * row + i;
      m.positions[k] = p;
      m.normals[k] = glm::normalize(n);
      m.uvs[k] = glm::vec2(u, v);
    }
    if (j == nv) return;
    for (int i = 0; i < nu; ++i) {
      const unsigned a = static_cast<unsigned>(base + j * row + i), b = a + 1;
      const unsigned c = static_cast<unsigned>(a + row), d = c + 1;
      const std::size_t t = tBase + 2 * (static_cast<std::size_t>(j) * nu + i);
      m.triangles[t] = glm::uvec3(a, b, d);
      m.triangles[t + 1] = glm::uvec3(a, d, c);
    }
  });
}

// A flat disc of radius r at height z facing +z (up) or -z.
void addDisc(Mesh& m, float r, float z, bool up, int res) {
  const float s = up ? 1.0f : -1.0f;
  addGrid(m, res, 1, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
    const float a = s * 2.0f * kPi * u;  // reversed sweep for the downward disc keeps CCW
    const float rr = r * (1.0f - v);
    p = glm::vec3(rr * std::cos(a), rr * std::sin(a), z);
    n = glm::vec3(0.0f, 0.0f, s);
  });
}

}  // namespace

Mesh makeSphere(float radius, int resolution) {
  Mesh m;
  const int nu = std::max(3, resolution), nv = std::max(2, resolution / 2);
  addGrid(m, nu, nv, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
    const float theta = 2.0f * kPi * u, phi = -0.5f * kPi + kPi * v;
    n = glm::vec3(std::cos(theta) * std::cos(phi), std::sin(theta) * std::cos(phi), std::sin(phi));
    p = radius * n;
  });
  return m;
}

Mesh makeCube(float size, int resolution) {
  Mesh m;
  const int r = std::max(1, resolution);
  const float h = 0.5f * size;
  // Each face: normal n, and two in-plane axes a, b with a × b = n.
  const glm::vec3 faces[6][3] = {
      {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}}};
  for (const auto& f : faces) {
    addGrid(m, r, r, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
      p = h * (f[0] + (2.0f * u - 1.0f) * f[1] + (2.0f * v - 1.0f) * f[2]);
      n = f[0];
    });
  }
  return m;
}

Mesh makeCylinder(float radius, float height, int resolution) {
  Mesh m;
  const int res = std::max(3, resolution);
  const float h = 0.5f * height;
  addGrid(m, res, std::max(1, res / 4), [&](float u, float v, glm::vec3& p, glm::vec3& n) {
    const float a = 2.0f * kPi * u;
    n = glm::vec3(std::cos(a), std::sin(a), 0.0f);
    p = glm::vec3(radius * n.x, radius * n.y, -h + height * v);
  });
  addDisc(m, radius, h, true, res);
  addDisc(m, radius, -h, false, res);
  return m;
}

Mesh makeCone(float radius, float height, int resolution) {
  Mesh m;
  const int res = std::max(3, resolution);
  // Side normal of a cone of half-angle atan(r/h): (h cos a, h sin a, r) normalised.
  addGrid(m, res, std::max(1, res / 4), [&](float u, float v, glm::vec3& p, glm::vec3& n) {
    const float a = 2.0f * kPi * u;
    const float rr = radius * (1.0f - v);
    p = glm::vec3(rr * std::cos(a), rr * std::sin(a), height * v);
    n = glm::vec3(height * std::cos(a), height * std::sin(a), radius);
  });
  addDisc(m, radius, 0.0f, false, res);
  return m;
}

Mesh makeTorus(float major, float minor, int resolution) {
  Mesh m;
  const int nu = std::max(3, resolution), nv = std::max(3, resolution / 2);
  addGrid(m, nu, nv, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
    const float a = 2.0f * kPi * u, b = 2.0f * kPi * v;
    n = glm::vec3(std::cos(b) * std::cos(a), std::cos(b) * std::sin(a), std::sin(b));
    p = glm::vec3(major * std::cos(a), major * std::sin(a), 0.0f) + minor * n;
  });
  return m;
}

Mesh makePlane(float size, int resolution) {
  Mesh m;
  const float h = 0.5f * size;
  addGrid(m, std::max(1, resolution), std::max(1, resolution),
          [&](float u, float v, glm::vec3& p, glm::vec3& n) {
            p = glm::vec3(-h + size * u, -h + size * v, 0.0f);
            n = glm::vec3(0.0f, 0.0f, 1.0f);
          });
  return m;
}

}  // namespace illum
