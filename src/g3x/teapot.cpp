// freeglut 3.4's teaset: glutSolidTeapot / glutWireTeapot, glutSolidTeacup / glutWireTeacup,
// glutSolidTeaspoon / glutWireTeaspoon, with the very vertices, normals, texture coordinates
// and draw calls freeglut issues (Debian 12's libglut3.12), so that a picture made with libg3x
// is that of real libg3x + freeglut. The patches are in teapot_data.h. What freeglut does,
// which is what this file does (all arithmetic in float, in freeglut's order):
//   - the control points are put into GLUT's frame, y up: (x, y, z) ↦ (x, z − lift, −y)·s/2,
//     s = size (the teapot) or size/2.5 (teacup, teaspoon), lift = 1.575, 1.5121, −0.0315 (it
//     centres the teapot: y from −0.7875·size to 0.7875·size);
//   - each patch is evaluated on an n × n grid, n = 8 (solid) or 10 (wire), at the parameters
//     k/(n − 1): the cubic Bernstein polynomials and their derivatives are tabulated, each row
//     of control points summed along the columns (v) first, then the rows (u); the normal is
//     ∂P/∂v × ∂P/∂u over its length (a double square root of the float sum of squares);
//   - the teapot's lid knob and bottom have a point for their first row: its normals are set
//     to (0, 1, 0) and (0, −1, 0);
//   - a surface of revolution's patch (one quadrant) is followed by its copies turned by 90°,
//     180° and 270° about y: (x, y, z) ↦ (z, y, −x), (−x, y, −z), (−z, y, x); a handle's or
//     spout's patch by its mirror image z ↦ −z, rows in reverse order (the same winding);
//   - solid: two triangles per grid cell, (a, a + n, a + n + 1) and (a, a + n + 1, a + 1) with
//     a = row·n + column, all in one glDrawElements(GL_TRIANGLES), texture coordinates
//     (row, column)/(n − 1) on every patch; wire: line strips of n points, first down every
//     column of every patch, then along every row;
//   - the normals are computed once, at the first call (solid and wire apart): later calls with
//     another size recompute the vertices only, so the normals keep the first size's rounding.

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "glut_geometry.h"
#include "state.h"
#include "teapot_data.h"

namespace illum::g3x::glut {
namespace {

using teaset::Patch;

constexpr int kSolidGrid = 8, kWireGrid = 10;

// The cubic Bernstein polynomials b[k](t) and their derivatives d[k](t) at t = i/(n − 1).
struct Basis {
  std::vector<std::array<float, 4>> b, d;
};

Basis basis(int n) {
  Basis e;
  for (int i = 0; i < n; ++i) {
    const float t = static_cast<float>(i) / (static_cast<float>(n) - 1.0f), s = 1.0f - t;
    const float ss = s * s, tt = t * t;
    e.b.push_back({s * ss, 3.0f * t * ss, 3.0f * tt * s, t * tt});
    e.d.push_back({-3.0f * ss, 3.0f * ss - 6.0f * t * s, 6.0f * t * s - 3.0f * tt, 3.0f * tt});
  }
  return e;
}

const Basis& basisFor(int n) {
  static const Basis solid = basis(kSolidGrid), wire = basis(kWireGrid);
  return n == kSolidGrid ? solid : wire;
}

// A patch's control points in GLUT's frame.
struct Frame {
  float cp[4][4][3];
};

Frame toGlut(const Patch& p, float scale, float lift) {
  Frame f;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      const float* q = p.cp[r][c];
      f.cp[r][c][0] = q[0] * scale / 2.0f;
      f.cp[r][c][1] = (q[2] - lift) * scale / 2.0f;
      f.cp[r][c][2] = -q[1] * scale / 2.0f;
    }
  return f;
}

// The grid of a patch, n × n points row by row, appended to `points` (and their normals to
// `normals` unless null).
void evaluate(const Frame& f, const Basis& e, std::vector<float>& points,
              std::vector<float>* normals) {
  const int n = static_cast<int>(e.b.size());
  for (int u = 0; u < n; ++u)
    for (int v = 0; v < n; ++v) {
      float p[3] = {0.0f, 0.0f, 0.0f}, du[3] = {0.0f, 0.0f, 0.0f}, dv[3] = {0.0f, 0.0f, 0.0f};
      for (int r = 0; r < 4; ++r) {
        // Row r's cubic at v, and its derivative.
        float c[3] = {0.0f, 0.0f, 0.0f}, dc[3] = {0.0f, 0.0f, 0.0f};
        for (int k = 0; k < 4; ++k)
          for (int x = 0; x < 3; ++x) {
            c[x] += e.b[v][k] * f.cp[r][k][x];
            dc[x] += e.d[v][k] * f.cp[r][k][x];
          }
        for (int x = 0; x < 3; ++x) {
          p[x] += e.b[u][r] * c[x];
          dv[x] += e.b[u][r] * dc[x];
          du[x] += e.d[u][r] * c[x];
        }
      }
      points.insert(points.end(), p, p + 3);
      if (!normals) continue;
      float m[3] = {dv[1] * du[2] - dv[2] * du[1], dv[2] * du[0] - dv[0] * du[2],
                    dv[0] * du[1] - dv[1] * du[0]};
      const float l = static_cast<float>(
          std::sqrt(static_cast<double>(m[0] * m[0] + m[1] * m[1] + m[2] * m[2])));
      for (float& x : m) x /= l;
      normals->insert(normals->end(), m, m + 3);
    }
}

// Appends to `a` the copies of the patch just evaluated (its `count` floats from `first`,
// points or normals): turned about y by 90°, 180° and 270°, one copy after the other.
void quarterTurns(std::vector<float>& a, std::size_t first, std::size_t count) {
  for (int turn = 1; turn <= 3; ++turn)
    for (std::size_t o = first; o < first + count; o += 3) {
      const float x = a[o], y = a[o + 1], z = a[o + 2];
      if (turn == 1) a.insert(a.end(), {z, y, -x});
      if (turn == 2) a.insert(a.end(), {-x, y, -z});
      if (turn == 3) a.insert(a.end(), {-z, y, x});
    }
}

// Appends to `a` the mirror image across z = 0 of the n × n patch from `first`, its rows in
// reverse order.
void mirror(std::vector<float>& a, std::size_t first, int n) {
  for (int row = n - 1; row >= 0; --row)
    for (int col = 0; col < n; ++col) {
      const std::size_t o = first + 3 * static_cast<std::size_t>(row * n + col);
      const float x = a[o], y = a[o + 1], z = a[o + 2];
      a.insert(a.end(), {x, y, -z});
    }
}

// One of the three objects: its patches, in freeglut's order: the surfaces of revolution (each
// followed by its three quarter turns), the halves (each followed by its mirror image), the
// patches drawn as they are; and its frame.
struct Teaset {
  const Patch* round;
  int rounds;
  const Patch* halves;
  int halfCount;
  const Patch* whole;
  int wholeCount;
  float lift;
  bool poles;  // the teapot: the knob's (round patch 3) and bottom's (5) first rows are points
  int patches() const { return 4 * rounds + 2 * halfCount + wholeCount; }
};

enum class Copies { Turns, Mirror, None };

// The vertices (and, when `normals`, the normals) of all the patches and their copies.
void generate(const Teaset& t, float scale, const Basis& e, std::vector<float>& points,
              std::vector<float>* normals) {
  const int n = static_cast<int>(e.b.size());
  const std::size_t block = 3 * static_cast<std::size_t>(n * n);
  auto one = [&](const Patch& p, Copies copies, bool pole, float poleY) {
    const std::size_t first = points.size();
    evaluate(toGlut(p, scale, t.lift), e, points, normals);
    if (normals && pole)
      for (int col = 0; col < n; ++col) {
        float* m = normals->data() + first + 3 * col;
        m[0] = 0.0f;
        m[1] = poleY;
        m[2] = 0.0f;
      }
    for (std::vector<float>* a : {&points, normals}) {
      if (!a) continue;
      if (copies == Copies::Turns) quarterTurns(*a, first, block);
      if (copies == Copies::Mirror) mirror(*a, first, n);
    }
  };
  for (int i = 0; i < t.rounds; ++i)
    one(t.round[i], Copies::Turns, t.poles && (i == 3 || i == 5), i == 3 ? 1.0f : -1.0f);
  for (int i = 0; i < t.halfCount; ++i) one(t.halves[i], Copies::Mirror, false, 0.0f);
  for (int i = 0; i < t.wholeCount; ++i) one(t.whole[i], Copies::None, false, 0.0f);
}

// freeglut's shape of an object, solid or wire, kept from one call to the next: the
// normals and the index lists are made at the first call, the vertices again when the size
// changes (the caches are the state's, GlutShapes::teasets).
const Shape& teasetShape(const Teaset& t, TeasetCache& cache, float scale, bool wire) {
  if (cache.ready && scale == cache.scale) return cache.shape;
  const int n = wire ? kWireGrid : kSolidGrid;
  const Basis& e = basisFor(n);
  Shape& s = cache.shape;
  s.vertices.clear();
  if (cache.ready) {
    generate(t, scale, e, s.vertices, nullptr);
    cache.scale = scale;
    return s;
  }
  generate(t, scale, e, s.vertices, &s.normals);
  cache.scale = scale;
  cache.ready = true;
  const int patches = t.patches();
  Batch b;
  if (wire) {
    b.mode = Mode::LineStrip;
    for (int p = 0; p < patches; ++p)  // down the columns
      for (int col = 0; col < n; ++col)
        for (int row = 0; row < n; ++row)
          b.indices.push_back(static_cast<std::uint16_t>((p * n + row) * n + col));
    for (int p = 0; p < patches; ++p)  // along the rows
      for (int row = 0; row < n; ++row)
        for (int col = 0; col < n; ++col)
          b.indices.push_back(static_cast<std::uint16_t>((p * n + row) * n + col));
    b.parts = 2 * n * patches;
    b.perPart = n;
  } else {
    for (int p = 0; p < patches; ++p) {
      for (int row = 0; row < n; ++row)
        for (int col = 0; col < n; ++col) {
          s.texcoords.push_back(static_cast<float>(row) / (static_cast<float>(n) - 1.0f));
          s.texcoords.push_back(static_cast<float>(col) / (static_cast<float>(n) - 1.0f));
        }
      for (int row = 0; row + 1 < n; ++row)
        for (int col = 0; col + 1 < n; ++col) {
          const int a = (p * n + row) * n + col, below = a + n;
          for (int i : {a, below, below + 1, a, below + 1, a + 1})
            b.indices.push_back(static_cast<std::uint16_t>(i));
        }
    }
    b.mode = Mode::Triangles;
    b.parts = 1;
    b.perPart = static_cast<int>(b.indices.size());
  }
  s.batches.assign(1, std::move(b));
  return s;
}

const Teaset kTeapot{teaset::kTeapotRound, 6, teaset::kTeapotHalf, 4, nullptr, 0, 1.575f, true};
const Teaset kTeacup{teaset::kTeacupRound, 6, teaset::kTeacupHalf, 1, nullptr, 0, 1.5121f, false};
const Teaset kTeaspoon{nullptr, 0, nullptr, 0, teaset::kTeaspoon, 16, -0.0315f, false};

// `which`: the teapot, teacup or teaspoon's caches (0, 1, 2), solid then wire.
void drawTeaset(const Teaset& t, int which, float scale, bool wire) {
  draw(teasetShape(t, state().glutShapes.teasets[which][wire ? 1 : 0], scale, wire));
}

}  // namespace

}  // namespace illum::g3x::glut

namespace glut = illum::g3x::glut;

extern "C" {

// As freeglut: the size narrowed to float, the teacup's and teaspoon's divided by 2.5.
void glutSolidTeapot(double size) {
  glut::drawTeaset(glut::kTeapot, 0, static_cast<float>(size), false);
}
void glutWireTeapot(double size) {
  glut::drawTeaset(glut::kTeapot, 0, static_cast<float>(size), true);
}
void glutSolidTeacup(double size) {
  glut::drawTeaset(glut::kTeacup, 1, static_cast<float>(size) / 2.5f, false);
}
void glutWireTeacup(double size) {
  glut::drawTeaset(glut::kTeacup, 1, static_cast<float>(size) / 2.5f, true);
}
void glutSolidTeaspoon(double size) {
  glut::drawTeaset(glut::kTeaspoon, 2, static_cast<float>(size) / 2.5f, false);
}
void glutWireTeaspoon(double size) {
  glut::drawTeaset(glut::kTeaspoon, 2, static_cast<float>(size) / 2.5f, true);
}

}  // extern "C"
