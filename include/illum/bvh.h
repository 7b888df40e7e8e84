#pragma once
// A bounding volume hierarchy over boxes, in portable C++ (binned surface area heuristic), and
// the conservative ray/box test that walks it: what the portable intersection backend
// (illum/bvh_scene.h) finds its primitives with.

#include <cmath>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace illum {

/// An axis-aligned box.
struct Box {
  glm::vec3 lo, hi;  ///< the corners, lo <= hi
};

/// A binary tree of boxes over primitives 0..n−1, each leaf holding a range of `order`.
class Bvh {
 public:
  /// One node: a leaf holds order[first, first + count); an inner node (count 0) has its
  /// first child right after it and its second at `first`, split along `axis`.
  struct Node {
    glm::vec3 lo;         ///< the box of everything below
    std::uint32_t first;  ///< a leaf's first index into order(), an inner node's second child
    glm::vec3 hi;
    std::uint16_t count;  ///< primitives of a leaf (0: an inner node)
    std::uint16_t axis;   ///< an inner node's split axis
  };

  /// The deepest a tree gets (the traversal's stack holds this many nodes).
  static constexpr int kMaxDepth = 96;

  /// An empty tree.
  Bvh() = default;
  /// Builds the tree over the primitives' boxes (binned SAH, at most 4 primitives a leaf where
  /// a split helps; boxes must be finite). An empty list gives an empty tree.
  explicit Bvh(const std::vector<Box>& boxes);

  /// The nodes, root first (empty for an empty tree).
  const std::vector<Node>& nodes() const { return nodes_; }
  /// Primitive indices in leaf order.
  const std::vector<std::uint32_t>& order() const { return order_; }

 private:
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;
};

/// A ray prepared for box tests: origin, 1/direction and the direction's signs.
struct BoxRay {
  glm::vec3 origin, invDir;  ///< the ray's origin and 1/direction (±inf along a zero component)
  int negative[3];           ///< 1 where the direction is negative (the box's far side comes first)
  /// From a ray origin and direction.
  BoxRay(glm::vec3 o, glm::vec3 d) : origin(o), invDir(1.0f / d.x, 1.0f / d.y, 1.0f / d.z) {
    for (int i = 0; i < 3; ++i) negative[i] = std::signbit(invDir[i]) ? 1 : 0;
  }
};

/// Whether the ray may meet the box for some t in [tnear, tfar]: never false where it does
/// (the far distance is widened by 2γ₃ for float rounding, Ize 2013, "Robust BVH Ray
/// Traversal"; an axis where the ray lies in a slab's plane counts as crossed).
inline bool boxHit(const BoxRay& r, const glm::vec3& lo, const glm::vec3& hi, float tnear,
                   float tfar) {
  constexpr float kGamma3 = 3.0f * 5.9604645e-8f / (1.0f - 3.0f * 5.9604645e-8f);
  float t0 = tnear, t1 = tfar;
  for (int i = 0; i < 3; ++i) {
    const float a = ((r.negative[i] ? hi[i] : lo[i]) - r.origin[i]) * r.invDir[i];
    float b = ((r.negative[i] ? lo[i] : hi[i]) - r.origin[i]) * r.invDir[i];
    b *= b > 0.0f ? 1.0f + 2.0f * kGamma3 : 1.0f - 2.0f * kGamma3;
    if (a > t0) t0 = a;  // (a NaN: the origin on the slab's plane, parallel to it)
    if (b < t1) t1 = b;
  }
  return t0 <= t1;
}

}  // namespace illum
