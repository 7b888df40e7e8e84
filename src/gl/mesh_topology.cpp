// Whether a mesh bounds a solid (src/gl/mesh_topology.h). The OpenGL renderer culls
// back faces only for such meshes, and only while the camera is outside them: then a ray
// from the eye enters the solid at its first hit, through a front face, so culling the back
// faces cannot change a pixel.
//
// Linear in the mesh except for the seams: each directed edge is paired with its reverse
// among the triangles around its first vertex; the few left unpaired (seams of duplicated
// vertices) are paired by position.

#include "gl/mesh_topology.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <glm/geometric.hpp>
#include <memory>
#include <unordered_map>
#include <vector>

#include "gl/tasks.h"

namespace illum {
namespace {

using Range = tasks::Range;

// Chebyshev distance within eps.
bool coincident(const glm::vec3& a, const glm::vec3& b, float eps) {
  const glm::vec3 d = glm::abs(a - b);
  return d.x <= eps && d.y <= eps && d.z <= eps;
}

// Union-find over triangles, to find the connected parts of the mesh. join() and root() may
// be called from several threads at once: roots are linked lock-free, the larger index under
// the smaller (so parent[i] <= i, no cycles), and paths are halved on the way up.
class Parts {
 public:
  explicit Parts(std::size_t n) : parent_(new std::atomic<std::uint32_t>[n]) {
    tasks::forRanges(0, n, 1, [&](const Range& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i)
        parent_[i].store(static_cast<std::uint32_t>(i), std::memory_order_relaxed);
    });
  }
  std::uint32_t root(std::uint32_t i) {
    for (;;) {
      std::uint32_t p = parent_[i].load(std::memory_order_relaxed);
      if (p == i) return i;
      const std::uint32_t g = parent_[p].load(std::memory_order_relaxed);
      if (g != p)
        parent_[i].compare_exchange_weak(p, g, std::memory_order_relaxed);  // path halving
      i = g;
    }
  }
  void join(std::uint32_t a, std::uint32_t b) {
    for (;;) {
      a = root(a);
      b = root(b);
      if (a == b) return;
      if (a < b) std::swap(a, b);
      std::uint32_t expected = a;  // a is a root unless another thread just linked it
      if (parent_[a].compare_exchange_weak(expected, b, std::memory_order_relaxed)) return;
    }
  }

 private:
  std::unique_ptr<std::atomic<std::uint32_t>[]> parent_;
};

// A triangle's edge from vertex `from` to vertex `to`.
struct HalfEdge {
  std::uint32_t from, to, tri;
};

// Pairs the seam edges by position: a→b with c→d where c is at b and d at a. Each must have
// exactly one partner. Sorted along a generic direction, partners lie within a small window.
bool pairSeams(const Mesh& m, const std::vector<HalfEdge>& open, float eps, Parts& parts) {
  const glm::vec3 dir(0.5773f, 0.6178f, 0.5335f);  // no axis-aligned ties
  auto key = [&](const HalfEdge& e) {
    return glm::dot(dir, m.positions[e.from] + m.positions[e.to]);
  };
  std::vector<std::pair<float, std::uint32_t>> order(open.size());
  for (std::size_t i = 0; i < open.size(); ++i)
    order[i] = {key(open[i]), static_cast<std::uint32_t>(i)};
  std::sort(order.begin(), order.end());
  const float window = 2.0f * eps * (dir.x + dir.y + dir.z) * 1.01f;
  std::vector<int> partners(open.size(), 0);
  std::size_t work = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const HalfEdge& e = open[order[i].second];
    for (std::size_t j = i + 1; j < order.size() && order[j].first - order[i].first <= window;
         ++j) {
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
  if (nt == 0 || nv == 0 || nt > 0xffffffffu / 3 || nv > 0xfffffff0u) return false;
  glm::vec3 lo, hi;
  m.bounds(lo, hi);
  const glm::vec3 extent = hi - lo;
  const float size = std::max({extent.x, extent.y, extent.z});
  if (!(size > 0.0f)) return false;
  const float eps = 1e-5f * size;

  // Triangles with two coincident corners add nothing and are left out.
  std::vector<char> keep(nt, 0);
  std::atomic<bool> broken{false};
  tasks::forRanges(0, nt, 1, [&](const Range& r) {
    for (std::size_t t = r.begin(); t != r.end(); ++t) {
      const glm::uvec3 v = m.triangles[t];
      if (v.x >= nv || v.y >= nv || v.z >= nv) {
        broken = true;
        return;
      }
      const glm::vec3 &a = m.positions[v.x], &b = m.positions[v.y], &c = m.positions[v.z];
      keep[t] = !coincident(a, b, eps) && !coincident(b, c, eps) && !coincident(c, a, eps);
    }
  });
  if (broken) return false;

  // The triangles around each vertex (counting sort: start[v] counts up to the end of v's
  // range, the filling counts it back down to its beginning; the order within a range does
  // not matter).
  const std::unique_ptr<std::atomic<std::uint32_t>[]> start(new std::atomic<std::uint32_t>[nv + 1]);
  for (std::size_t v = 0; v <= nv; ++v) start[v].store(0, std::memory_order_relaxed);
  tasks::forRanges(0, nt, 1, [&](const Range& r) {
    for (std::size_t t = r.begin(); t != r.end(); ++t)
      if (keep[t])
        for (int k = 0; k < 3; ++k)
          start[m.triangles[t][k]].fetch_add(1, std::memory_order_relaxed);
  });
  std::uint32_t sum = 0;
  for (std::size_t v = 0; v <= nv; ++v)
    start[v].store(sum += start[v].load(std::memory_order_relaxed), std::memory_order_relaxed);
  const std::unique_ptr<std::uint32_t[]> around(new std::uint32_t[sum]);
  tasks::forRanges(0, nt, 1, [&](const Range& r) {
    for (std::size_t t = r.begin(); t != r.end(); ++t)
      if (keep[t])
        for (int k = 0; k < 3; ++k)
          around[start[m.triangles[t][k]].fetch_sub(1, std::memory_order_relaxed) - 1] =
              static_cast<std::uint32_t>(t);
  });

  // Each edge a→b must be met once more, as b→a, among the triangles around a; met again
  // in its own direction, or by a third triangle, it is not a solid's (inconsistent
  // winding, or non-manifold). Unmet edges are seams, paired below by position.
  Parts parts(nt);
  tasks::PerThread<std::vector<HalfEdge>> seams;
  tasks::forRanges(0, nt, 1, [&](const Range& r) {
    std::vector<HalfEdge>& open = seams.local();
    for (std::size_t t = r.begin(); t != r.end() && !broken.load(std::memory_order_relaxed); ++t) {
      if (!keep[t]) continue;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
        int reverse = 0, same = 0;
        std::uint32_t partner = 0;
        for (std::uint32_t i = start[a].load(std::memory_order_relaxed),
                           end = start[a + 1].load(std::memory_order_relaxed);
             i < end; ++i) {
          const std::uint32_t u = around[i];
          if (u == t) continue;
          const glm::uvec3 w = m.triangles[u];
          for (int j = 0; j < 3; ++j) {
            same += w[j] == a && w[(j + 1) % 3] == b;
            if (w[j] == b && w[(j + 1) % 3] == a) {
              ++reverse;
              partner = u;
            }
          }
        }
        if (same > 0 || reverse > 1)
          broken = true;
        else if (reverse == 0)
          open.push_back({a, b, static_cast<std::uint32_t>(t)});
        else if (partner > t)
          parts.join(static_cast<std::uint32_t>(t), partner);
      }
    }
  });
  if (broken) return false;
  std::vector<HalfEdge> open;
  for (const std::vector<HalfEdge>& s : seams) open.insert(open.end(), s.begin(), s.end());
  if (!open.empty() && !pairSeams(m, open, eps, parts)) return false;

  // Each connected part must enclose a positive volume (divergence theorem: the sum of the
  // signed tetrahedra from a centre point).
  const glm::dvec3 centre = 0.5 * (glm::dvec3(lo) + glm::dvec3(hi));
  using Volumes = std::unordered_map<std::uint32_t, double>;  // by part (usually one)
  tasks::PerThread<Volumes> partial;
  tasks::forRanges(0, nt, 1, [&](const Range& r) {
    Volumes& vol = partial.local();
    for (std::size_t t = r.begin(); t != r.end(); ++t) {
      if (!keep[t]) continue;
      const glm::uvec3 v = m.triangles[t];
      const glm::dvec3 a = glm::dvec3(m.positions[v.x]) - centre,
                       b = glm::dvec3(m.positions[v.y]) - centre,
                       c = glm::dvec3(m.positions[v.z]) - centre;
      vol[parts.root(static_cast<std::uint32_t>(t))] += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
  });
  Volumes volume;
  for (const Volumes& vol : partial)
    for (const auto& part : vol) volume[part.first] += part.second;
  const double minVolume = 1e-9 * static_cast<double>(size) * size * size;
  for (const auto& part : volume)
    if (!(part.second > minVolume)) return false;
  return !volume.empty();
}

}  // namespace illum
