// Building the bounding volume hierarchy (illum/bvh.h): top-down, each node split where the
// surface area heuristic of 16 bins along the widest axis of its centroids is least
// (Wald 2007, "On fast construction of SAH-based bounding volume hierarchies"); by the median
// where the centroids coincide or the tree grows deep, so that its depth stays bounded.

#include "illum/bvh.h"

#include <algorithm>
#include <glm/common.hpp>
#include <limits>
#include <numeric>

namespace illum {
namespace {

constexpr int kBins = 16;
constexpr std::uint32_t kLeafSize = 4;             // a split is tried above this many primitives
constexpr std::uint32_t kMaxLeafSize = 16;         // coinciding centroids: a leaf up to this many
constexpr int kMedianDepth = Bvh::kMaxDepth - 40;  // median splits below: depth + log2(n) < 96

float area(const Box& b) {
  const glm::vec3 e = glm::max(b.hi - b.lo, glm::vec3(0.0f));
  return 2.0f * (e.x * e.y + e.y * e.z + e.z * e.x);
}

Box empty() {
  const float inf = std::numeric_limits<float>::infinity();
  return {glm::vec3(inf), glm::vec3(-inf)};
}

void grow(Box& b, const Box& other) {
  b.lo = glm::min(b.lo, other.lo);
  b.hi = glm::max(b.hi, other.hi);
}

struct Builder {
  const std::vector<Box>& boxes;
  std::vector<glm::vec3> centroids;
  std::vector<std::uint32_t>& order;
  std::vector<Bvh::Node>& nodes;

  // Node over order[first, first + count) at `depth`; its children follow it.
  void build(std::uint32_t first, std::uint32_t count, int depth) {
    const std::size_t index = nodes.size();
    nodes.push_back(Bvh::Node{});
    Box bounds = empty(), cbounds = empty();
    for (std::uint32_t k = first; k < first + count; ++k) {
      grow(bounds, boxes[order[k]]);
      grow(cbounds, Box{centroids[order[k]], centroids[order[k]]});
    }
    nodes[index].lo = bounds.lo;
    nodes[index].hi = bounds.hi;
    const auto leaf = [&] {
      nodes[index].first = first;
      nodes[index].count = static_cast<std::uint16_t>(count);
    };
    if (count <= 1) return leaf();
    const glm::vec3 ext = cbounds.hi - cbounds.lo;
    const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
    const auto median = [&] {
      std::nth_element(order.begin() + first, order.begin() + first + count / 2,
                       order.begin() + first + count, [&](std::uint32_t a, std::uint32_t b) {
                         return centroids[a][axis] < centroids[b][axis];
                       });
      return count / 2;
    };
    std::uint32_t mid = 0;
    if (ext[axis] > 0.0f && depth < kMedianDepth)
      mid = sahSplit(first, count, axis, cbounds, area(bounds));
    else if (ext[axis] > 0.0f)
      mid = median();
    if (mid == 0) {  // a leaf is cheaper, or every centroid lies in one point
      if (count <= kMaxLeafSize) return leaf();
      mid = median();
    }
    nodes[index].count = 0;
    nodes[index].axis = static_cast<std::uint16_t>(axis);
    build(first, mid, depth + 1);
    nodes[index].first = static_cast<std::uint32_t>(nodes.size());
    build(first + mid, count - mid, depth + 1);
  }

  // Partitions order[first, first + count) at the cheapest of the bins' planes along `axis`
  // and returns the size of the first part; 0 where a leaf is cheaper (small nodes only).
  std::uint32_t sahSplit(std::uint32_t first, std::uint32_t count, int axis, const Box& cbounds,
                         float nodeArea) {
    const float lo = cbounds.lo[axis], extent = cbounds.hi[axis] - lo;
    const auto binOf = [&](std::uint32_t prim) {  // (c − lo)/extent is in [0, 1]
      const float f = (centroids[prim][axis] - lo) / extent * kBins;
      return f >= kBins - 1 ? kBins - 1 : (f > 0.0f ? static_cast<int>(f) : 0);
    };
    Box binBox[kBins];
    std::uint32_t binCount[kBins] = {};
    for (Box& b : binBox) b = empty();
    for (std::uint32_t k = first; k < first + count; ++k) {
      const int b = binOf(order[k]);
      grow(binBox[b], boxes[order[k]]);
      ++binCount[b];
    }
    // Cost of a split after bin s: traversal 1 + the expected primitive tests of both sides.
    float rightArea[kBins];
    std::uint32_t rightCount[kBins];
    Box acc = empty();
    std::uint32_t n = 0;
    for (int b = kBins - 1; b > 0; --b) {
      grow(acc, binBox[b]);
      n += binCount[b];
      rightArea[b] = area(acc);
      rightCount[b] = n;
    }
    float best = std::numeric_limits<float>::infinity();
    int split = -1;
    acc = empty();
    n = 0;
    for (int b = 0; b + 1 < kBins; ++b) {
      grow(acc, binBox[b]);
      n += binCount[b];
      if (n == 0 || rightCount[b + 1] == 0) continue;
      const float cost = area(acc) * n + rightArea[b + 1] * rightCount[b + 1];
      if (cost < best) best = cost, split = b;
    }
    if (split < 0) return 0;  // (cannot happen: the centroids span the axis)
    const float leafCost = nodeArea * count, splitCost = nodeArea + best;
    if (count <= kLeafSize && !(splitCost < leafCost)) return 0;
    const auto firstPart = std::partition(order.begin() + first, order.begin() + first + count,
                                          [&](std::uint32_t p) { return binOf(p) <= split; });
    return static_cast<std::uint32_t>(firstPart - (order.begin() + first));
  }
};

}  // namespace

Bvh::Bvh(const std::vector<Box>& boxes) {
  if (boxes.empty()) return;
  order_.resize(boxes.size());
  std::iota(order_.begin(), order_.end(), 0u);
  Builder b{boxes, {}, order_, nodes_};
  b.centroids.resize(boxes.size());
  for (std::size_t k = 0; k < boxes.size(); ++k)
    b.centroids[k] = 0.5f * boxes[k].lo + 0.5f * boxes[k].hi;
  nodes_.reserve(2 * boxes.size() / kLeafSize + 1);
  b.build(0, static_cast<std::uint32_t>(boxes.size()), 0);
}

}  // namespace illum
