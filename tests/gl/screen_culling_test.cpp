// cullTriangles against a brute-force check in double precision: every triangle that covers a
// pixel centre (and faces the right way when back faces are culled) is kept, in order, and
// the triangles it drops are a real share of those that cover none.

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <vector>

#include "gl/screen_culling.h"
#include "illum/primitives.h"

using namespace illum;

namespace {

struct Projected {
  bool front;  // every corner has w > 0
  double x[3], y[3];
  bool outsideOnePlane;
};

// The triangle in window coordinates, in double, straight from the definition.
Projected project(const glm::mat4& A, const std::vector<glm::vec3>& p, glm::uvec3 t, int W, int H) {
  Projected r{true, {}, {}, false};
  unsigned all = 63;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec4 c = glm::dmat4(A) * glm::dvec4(glm::dvec3(p[t[k]]), 1.0);
    unsigned out = 0;
    out |= (c.x > c.w) << 0 | (c.x < -c.w) << 1 | (c.y > c.w) << 2 | (c.y < -c.w) << 3 |
           (c.z > c.w) << 4 | (c.z < -c.w) << 5;
    all &= out;
    if (c.w <= 0) {
      r.front = false;
      continue;
    }
    r.x[k] = (c.x / c.w + 1.0) * 0.5 * W;
    r.y[k] = (c.y / c.w + 1.0) * 0.5 * H;
  }
  r.outsideOnePlane = all != 0;
  return r;
}

double area2(const Projected& q) {
  return (q.x[1] - q.x[0]) * (q.y[2] - q.y[0]) - (q.x[2] - q.x[0]) * (q.y[1] - q.y[0]);
}

// Whether the projected triangle contains (edges included) a pixel centre of the viewport;
// a triangle of zero area covers none (GL draws no fragment for it).
bool coversACentre(const Projected& q, int W, int H) {
  if (area2(q) == 0.0) return false;
  const double s = area2(q) > 0 ? 1.0 : -1.0;
  const double x0 = std::min({q.x[0], q.x[1], q.x[2]}), x1 = std::max({q.x[0], q.x[1], q.x[2]});
  const double y0 = std::min({q.y[0], q.y[1], q.y[2]}), y1 = std::max({q.y[0], q.y[1], q.y[2]});
  for (int j = std::max(0, (int)std::floor(y0) - 1); j <= std::min(H - 1, (int)std::ceil(y1) + 1);
       ++j)
    for (int i = std::max(0, (int)std::floor(x0) - 1); i <= std::min(W - 1, (int)std::ceil(x1) + 1);
         ++i) {
      const double px = i + 0.5, py = j + 0.5;
      bool in = true;
      for (int k = 0; k < 3 && in; ++k) {
        const int n = (k + 1) % 3;
        in = s * ((q.x[n] - q.x[k]) * (py - q.y[k]) - (q.y[n] - q.y[k]) * (px - q.x[k])) >= 0;
      }
      if (in) return true;
    }
  return false;
}

struct Tally {
  std::size_t mustKeep = 0, mayDrop = 0, dropped = 0, backDropped = 0, backs = 0;
};

// Runs cullTriangles and checks it against the brute force; returns the counts.
Tally check(const std::vector<glm::vec3>& p, const std::vector<glm::uvec3>& tris,
            const ScreenCullOptions& o) {
  ScreenCullScratch scratch;
  std::vector<glm::uvec3> kept(tris.size());
  const std::size_t n = cullTriangles(p, tris, o, scratch, kept.data());
  // kept must be the input's subsequence: walk both.
  std::vector<bool> isKept(tris.size(), false);
  std::size_t at = 0;
  for (std::size_t t = 0; t < tris.size() && at < n; ++t)
    if (tris[t] == kept[at]) isKept[t] = true, ++at;
  EXPECT_EQ(at, n) << "kept triangles must keep their order";
  Tally tally;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const Projected q = project(o.clipFromObject, p, tris[t], o.width, o.height);
    bool must;
    if (q.outsideOnePlane) {
      must = false;
    } else if (!q.front) {
      must = true;  // crosses the eye plane: left to GL
    } else {
      const double a = area2(q);
      const bool back = o.cullWinding != 0 && o.cullWinding * a < 0;
      tally.backs += back;
      must = coversACentre(q, o.width, o.height) && !back;
      if (back && !isKept[t]) ++tally.backDropped;
    }
    if (must) {
      ++tally.mustKeep;
      EXPECT_TRUE(isKept[t]) << "triangle " << t << " covers a pixel centre but was dropped: ("
                             << q.x[0] << ", " << q.y[0] << "), (" << q.x[1] << ", " << q.y[1]
                             << "), (" << q.x[2] << ", " << q.y[2] << "), winding "
                             << o.cullWinding;
    } else {
      ++tally.mayDrop;
      tally.dropped += !isKept[t];
    }
  }
  return tally;
}

}  // namespace

TEST(ScreenCulling, SmallTrianglesOnAHalfPixelGridKeepEveryCentreTheyTouch) {
  // Orthographic: positions are NDC, window = (ndc + 1)·W/2 exactly for W, H powers of two.
  // Corners on a quarter-pixel grid put pixel centres exactly on edges and corners.
  const int W = 64, H = 32;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> gx(-8, 4 * W + 8), gy(-8, 4 * H + 8), d(-6, 6);
  std::vector<glm::vec3> p;
  std::vector<glm::uvec3> tris;
  for (int t = 0; t < 20000; ++t) {
    const int x = gx(rng), y = gy(rng);
    for (int k = 0; k < 3; ++k) {
      const float sx = 0.25f * static_cast<float>(x + (k ? d(rng) : 0));
      const float sy = 0.25f * static_cast<float>(y + (k ? d(rng) : 0));
      p.emplace_back(2.0f * sx / W - 1.0f, 2.0f * sy / H - 1.0f, 0.0f);
    }
    const unsigned b = static_cast<unsigned>(3 * t);
    tris.emplace_back(b, b + 1, b + 2);
  }
  ScreenCullOptions o;
  o.width = W;
  o.height = H;
  for (int winding : {0, 1, -1}) {
    o.cullWinding = winding;
    const Tally t = check(p, tris, o);
    // Not vacuous: many triangles cover no centre and most of those are dropped.
    EXPECT_GT(t.mustKeep, 3000u);
    EXPECT_GT(t.mayDrop, 5000u);
    EXPECT_GT(t.dropped, t.mayDrop / 2) << "winding " << winding;
    if (winding != 0) {
      EXPECT_GT(t.backDropped, t.backs / 2);
    }
  }
}

TEST(ScreenCulling, PerspectiveMeshesAroundAndBehindTheEye) {
  const int W = 160, H = 120;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-6.0f, 6.0f), small(-0.05f, 0.05f), big(-1.5f, 1.5f);
  std::vector<glm::vec3> p;
  std::vector<glm::uvec3> tris;
  for (int t = 0; t < 30000; ++t) {
    const glm::vec3 c(u(rng), u(rng), u(rng));
    auto& spread = (t % 3 == 0) ? big : small;
    for (int k = 0; k < 3; ++k)
      p.push_back(c + (k ? glm::vec3(spread(rng), spread(rng), spread(rng)) : glm::vec3(0)));
    const unsigned b = static_cast<unsigned>(3 * t);
    tris.emplace_back(b, b + 1, b + 2);
  }
  ScreenCullOptions o;
  o.width = W;
  o.height = H;
  // The eye inside the cloud: triangles behind it, across its plane, beyond the far plane.
  o.clipFromObject = glm::perspective(glm::radians(40.0f), 4.0f / 3.0f, 1.0f, 8.0f) *
                     glm::lookAt(glm::vec3(1, 2, 0.5f), glm::vec3(0, 0, 0), glm::vec3(0, 0, 1));
  for (int winding : {0, 1}) {
    o.cullWinding = winding;
    const Tally t = check(p, tris, o);
    EXPECT_GT(t.mustKeep, 500u);
    EXPECT_GT(t.dropped, t.mayDrop / 2);
  }
}

TEST(ScreenCulling, RangesGiveTheSameTrianglesAsTheWholeMesh) {
  const Mesh torus = makeTorus(1.5f, 0.6f, 200);
  ScreenCullOptions o;
  o.width = 320;
  o.height = 240;
  o.cullWinding = 1;
  o.clipFromObject = glm::perspective(glm::radians(40.0f), 4.0f / 3.0f, 1.0f, 100.0f) *
                     glm::lookAt(glm::vec3(5, 5, 5), glm::vec3(0), glm::vec3(0, 0, 1));
  ScreenCullScratch scratch;
  std::vector<glm::uvec3> whole(torus.triangles.size()), pieces(torus.triangles.size());
  const std::size_t n = cullTriangles(torus.positions, torus.triangles, o, scratch, whole.data());
  EXPECT_LT(n, torus.triangles.size() / 2);  // the back half at least
  EXPECT_GT(n, 1000u);
  std::size_t m = 0;
  for (std::size_t b = 0; b < torus.triangles.size(); b += 7777)
    m += keepTriangles(torus.triangles, b, b + 7777, o, scratch, pieces.data() + m);
  ASSERT_EQ(m, n);
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(whole[i], pieces[i]) << i;
  EXPECT_EQ(check(torus.positions, torus.triangles, o).mustKeep > 0, true);
}

TEST(ScreenCulling, NonFiniteAndHugeCoordinatesAreKept) {
  const float inf = std::numeric_limits<float>::infinity(),
              nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<glm::vec3> p = {{0, 0, 0},   {nan, 0, 0},       {0, 1e-3f, 0},
                                    {inf, 0, 0}, {1e30f, 1e30f, 0}, {1e-3f, 0, 0}};
  const std::vector<glm::uvec3> tris = {{0, 1, 2}, {0, 3, 2}, {0, 4, 5}};
  ScreenCullOptions o;
  o.width = 64;
  o.height = 64;
  ScreenCullScratch scratch;
  std::vector<glm::uvec3> kept(tris.size());
  // Each has a corner whose window position is unknown: none may be dropped by size.
  EXPECT_EQ(cullTriangles(p, tris, o, scratch, kept.data()), 3u);
}
