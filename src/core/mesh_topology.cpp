// Whether a mesh bounds a solid (include/illum/mesh_topology.h). The OpenGL renderer culls
// back faces only for such meshes, and only while the camera is outside them: then a ray
// from the eye enters the solid at its first hit, through a front face, so culling the back
// faces cannot change a pixel.
//
// Linear in the mesh except for the seams: each directed edge is paired with its reverse
// among the triangles around its first vertex; the few left unpaired (seams of duplicated
// vertices) are paired by position.

#include "illum/mesh_topology.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <numeric>
#include <unordered_map>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

namespace illum {
namespace {

// Chebyshev distance within eps.
bool coincident(const glm::vec3& a, const glm::vec3& b, float eps) {
  const glm::vec3 d = glm::abs(a - b);
  return d.x <= eps && d.y <= eps && d.z <= eps;
}

// Union-find over triangles, to find the connected parts of the mesh.
struct Parts {
  std::vector<std::uint32_t> parent;
  explicit Parts(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t root(std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(std::uint32_t a, std::uint32_t b) { parent[root(a)] = root(b); }
};

// A triangle's edge from vertex `from` to vertex `to`.
struct HalfEdge {
  std::uint32_t from, to, tri;
};

// Pairs the seam edges by position: a→b with c→d where c is at b and d at a. Each must have
// exactly one partner. Sorted along a generic direction, partners lie within a small window.
bool pairSeams(const Mesh& m, std::vector<HalfEdge>& open, float eps, Parts& parts) {
  const glm::vec3 dir(0.5773f, 0.6178f, 0.5335f);  // no axis-aligned ties
  auto key = [&](const HalfEdge& e) { return glm::dot(dir, m.positions[e.from] + m.positions[e.to]); };
  std::vector<std::pair<float, std::uint32_t>> order(open.size());
  for (std::size_t i = 0; i < open.size(); ++i) order[i] = {key(open[i]), static_cast<std::uint32_t>(i)};
  std::sort(order.begin(), order.end());
  const float window = 2.0f * eps * (dir.x + dir.y + dir.z) * 1.01f;
  std::vector<int> partners(open.size(), 0);
  std::size_t work = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const HalfEdge& e = open[order[i].second];
    for (std::size_t j = i + 1; j < order.size() && order[j].first - order[i].first <= window; ++j) {
      if (++work > 50'000'000) return false;  // pathological: give up (no culling)
      const HalfEdge& f = open[order[j].second];
      if (coincident(m.positions[e.from], m.positions[f.to], eps) &&
          coincident(m.positions[e.to], m.positions[f.from], eps)) {
        ++partners[order[i].second];
        ++partners[order[j].second];
        parts.join(e.tri, f.tri);
      }
    }
  }
  return std::all_of(partners.begin(), partners.end(), [](int p) { return p == 1; });
}

}  // namespace

bool boundsSolid(const Mesh& m) {
  const std::size_t nv = m.positions.size(), nt = m.triangles.size();
  if (nt == 0 || nv == 0 || nt > 0xffffffffu / 3) return false;
  glm::vec3 lo = m.positions[0], hi = m.positions[0];
  for (const glm::vec3& p : m.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::vec3 extent = hi - lo;
  const float size = std::max({extent.x, extent.y, extent.z});
  if (!(size > 0.0f)) return false;
  const float eps = 1e-5f * size;

  // Triangles with two coincident corners add nothing and are left out.
  std::vector<char> keep(nt, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    const glm::uvec3 v = m.triangles[t];
    if (v.x >= nv || v.y >= nv || v.z >= nv) return false;
    const glm::vec3 &a = m.positions[v.x], &b = m.positions[v.y], &c = m.positions[v.z];
    keep[t] = !coincident(a, b, eps) && !coincident(b, c, eps) && !coincident(c, a, eps);
  }

  // The triangles around each vertex (counting sort: start[v] counts up to the end of v's
  // range, the filling counts it back down to its beginning).
  std::vector<std::uint32_t> start(nv + 1, 0);
  for (std::size_t t = 0; t < nt; ++t)
    if (keep[t])
      for (int k = 0; k < 3; ++k) ++start[m.triangles[t][k]];
  std::partial_sum(start.begin(), start.end(), start.begin());
  const std::unique_ptr<std::uint32_t[]> around(new std::uint32_t[start[nv]]);
  for (std::size_t t = nt; t-- > 0;)
    if (keep[t])
      for (int k = 0; k < 3; ++k) around[--start[m.triangles[t][k]]] = static_cast<std::uint32_t>(t);

  // Each edge a→b must be met once more, as b→a, among the triangles around a; met again
  // in its own direction, or by a third triangle, it is not a solid's (inconsistent
  // winding, or non-manifold). Unmet edges are seams, paired below by position.
  constexpr std::uint32_t kSeam = 0xffffffffu, kBroken = 0xfffffffeu;
  const std::unique_ptr<std::uint32_t[]> partner(new std::uint32_t[3 * nt]);  // kept triangles' only
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nt), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t t = r.begin(); t != r.end(); ++t) {
      if (!keep[t]) continue;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
        std::uint32_t found = kSeam;
        for (std::uint32_t i = start[a]; i < start[a + 1]; ++i) {
          const std::uint32_t u = around[i];
          if (u == t) continue;
          const glm::uvec3 w = m.triangles[u];
          for (int j = 0; j < 3; ++j) {
            const std::uint32_t c = w[j], d = w[(j + 1) % 3];
            if (c == a && d == b) found = kBroken;  // the same direction
            else if (c == b && d == a) found = found == kSeam ? u : kBroken;
          }
        }
        partner[3 * t + k] = found;
      }
    }
  });
  Parts parts(nt);
  std::vector<HalfEdge> open;
  for (std::size_t t = 0; t < nt; ++t) {
    if (!keep[t]) continue;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t p = partner[3 * t + k];
      if (p == kBroken) return false;
      if (p == kSeam) open.push_back({m.triangles[t][k], m.triangles[t][(k + 1) % 3], static_cast<std::uint32_t>(t)});
      else if (p > t) parts.join(static_cast<std::uint32_t>(t), p);
    }
  }
  if (!open.empty() && !pairSeams(m, open, eps, parts)) return false;

  // Each connected part must enclose a positive volume (divergence theorem: the sum of the
  // signed tetrahedra from a centre point).
  const glm::dvec3 centre = 0.5 * (glm::dvec3(lo) + glm::dvec3(hi));
  std::unordered_map<std::uint32_t, double> volume;  // by part (usually one)
  for (std::size_t t = 0; t < nt; ++t) {
    if (!keep[t]) continue;
    const glm::uvec3 v = m.triangles[t];
    const glm::dvec3 a = glm::dvec3(m.positions[v.x]) - centre, b = glm::dvec3(m.positions[v.y]) - centre,
                     c = glm::dvec3(m.positions[v.z]) - centre;
    volume[parts.root(static_cast<std::uint32_t>(t))] += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  const double minVolume = 1e-9 * static_cast<double>(size) * size * size;
  for (const auto& part : volume)
    if (!(part.second > minVolume)) return false;
  return !volume.empty();
}

}  // namespace illum
