// The GLUT shapes as freeglut 3.4 draws them (Debian 12's libglut3.12): the same vertices,
// normals, triangle strips, winding and draw calls, so that Gouraud shading interpolates
// exactly as in a picture made with real libg3x + freeglut. The layout (fg_geometry.c's
// behaviour), in short:
//   - circles: sin/cos tables of float angles k·(2π/n) (float arithmetic), the last entry
//     repeating the first; sphere, cone and cylinder go round clockwise seen from +z, the
//     torus's tube too;
//   - sphere: a pole vertex at each end and stacks−1 rings; one triangle strip per stack
//     (the caps are strips that repeat the pole vertex);
//   - cone and cylinder: a base (and top) ring of their own with axial normals, the side
//     rings with the side normals; one strip per cap and per stack;
//   - torus: one strip per side of the tube, round all the rings;
//   - polyhedra: per-face vertices with the face normal, quads split 0-1-2/0-2-3 and
//     pentagons 0-1-2/0-2-4/4-2-3, drawn with one glDrawArrays/glDrawElements(GL_TRIANGLES);
//   - wire versions: GL_LINE_LOOP per face (polyhedra), or line strips / lines along one
//     direction and line loops along the other (the round shapes), on the same vertices.
// Everything is drawn as freeglut's OpenGL 1.1 path does: client-side vertex and normal
// arrays, glDrawArrays / glDrawElements with 16-bit indices.

#include <epoxy/gl.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>

#include "glut_geometry.h"
#include "state.h"

namespace illum::g3x::glut {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Circle {
  std::vector<float> sin, cos;  // |n| + 1 entries
};

// freeglut's table of a circle (or a half circle) in |n| steps; n < 0 goes round the other way.
// The angle step is computed in float, each angle k·step rounded to float before sin/cos.
Circle circle(int n, bool half) {
  const int size = std::abs(n);
  const float step = static_cast<float>(half ? 1 : 2) * static_cast<float>(kPi) /
                     static_cast<float>(n == 0 ? 1 : n);
  Circle c;
  c.sin.assign(static_cast<std::size_t>(size) + 1, 0.0f);
  c.cos.assign(static_cast<std::size_t>(size) + 1, 1.0f);
  for (int i = 1; i < size; ++i) {
    const float a = step * static_cast<float>(i);
    c.sin[i] = static_cast<float>(std::sin(static_cast<double>(a)));
    c.cos[i] = static_cast<float>(std::cos(static_cast<double>(a)));
  }
  if (half) c.cos[size] = -1.0f;  // sin π = 0, cos π = −1; a full circle ends on (0, 1)
  return c;
}

void push(std::vector<float>& a, float x, float y, float z) {
  a.push_back(x);
  a.push_back(y);
  a.push_back(z);
}

void vertex(Shape& s, float x, float y, float z, float nx, float ny, float nz) {
  push(s.vertices, x, y, z);
  push(s.normals, nx, ny, nz);
}

// freeglut's indices are GLushort: they wrap past 65535 vertices (it warns, and so do we).
std::uint16_t idx(int i) { return static_cast<std::uint16_t>(i); }

void tooMany(const Shape& s, const char* what) {
  if (s.vertexCount() <= 65535) return;
  std::vector<std::string>& warned = state().glutShapes.warnedTooMany;
  for (const std::string& w : warned)
    if (w == what) return;
  warned.emplace_back(what);
  warn(std::string(what) +
       ": too many slices or stacks requested, indices will wrap (as freeglut's)");
}

// freeglut draws index strips as triangle strips when there are several, as triangles when
// there is one part.
Batch strips(std::vector<std::uint16_t> indices, int parts, int perPart) {
  Batch b;
  b.mode = parts > 1 ? Mode::TriangleStrip : Mode::Triangles;
  b.parts = parts;
  b.perPart = perPart;
  b.indices = std::move(indices);
  return b;
}

Batch lines(Mode mode, std::vector<std::uint16_t> indices, int parts, int perPart) {
  Batch b;
  b.mode = mode;
  b.parts = parts;
  b.perPart = perPart;
  b.indices = std::move(indices);
  return b;
}

// A strip pairing (first + j, second + j) round a ring of n vertices, closed by repeating
// j = 0; a side marked as a point stays on that one vertex (a pole, a cap's centre).
void ringStrip(std::vector<std::uint16_t>& out, int first, int second, int n, bool firstIsPoint,
               bool secondIsPoint) {
  for (int j = 0; j <= n; ++j) {
    const int k = j == n ? 0 : j;
    out.push_back(idx(firstIsPoint ? first : first + k));
    out.push_back(idx(secondIsPoint ? second : second + k));
  }
}

}  // namespace

Shape sphere(float radius, int slices, int stacks, bool wire) {
  Shape s;
  if (slices < 1 || stacks < 2) return s;
  const Circle around = circle(-slices, false), down = circle(stacks, true);
  vertex(s, 0.0f, 0.0f, radius, 0.0f, 0.0f, 1.0f);  // the +z pole
  for (int i = 1; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const float x = around.cos[j] * down.sin[i], y = around.sin[j] * down.sin[i], z = down.cos[i];
      vertex(s, x * radius, y * radius, z * radius, x, y, z);
    }
  vertex(s, 0.0f, 0.0f, -radius, 0.0f, 0.0f, -1.0f);  // the −z pole
  const int bottom = s.vertexCount() - 1;
  tooMany(s, wire ? "glutWireSphere" : "glutSolidSphere");
  // The first vertex of ring i (0: the top one).
  auto ring = [slices](int i) { return 1 + i * slices; };
  if (wire) {
    std::vector<std::uint16_t> meridians, parallels;
    for (int j = 0; j < slices; ++j) {
      meridians.push_back(0);
      for (int i = 0; i < stacks - 1; ++i) meridians.push_back(idx(ring(i) + j));
      meridians.push_back(idx(bottom));
    }
    for (int i = 0; i < stacks - 1; ++i)
      for (int j = 0; j < slices; ++j) parallels.push_back(idx(ring(i) + j));
    s.batches.push_back(lines(Mode::LineStrip, std::move(meridians), slices, stacks + 1));
    s.batches.push_back(lines(Mode::LineLoop, std::move(parallels), stacks - 1, slices));
    return s;
  }
  std::vector<std::uint16_t> st;
  ringStrip(st, ring(0), 0, slices, false, true);  // the top cap: ring 0 with the pole
  for (int i = 0; i + 2 < stacks; ++i) ringStrip(st, ring(i + 1), ring(i), slices, false, false);
  ringStrip(st, bottom, ring(stacks - 2), slices, true, false);  // the bottom cap
  s.batches.push_back(strips(std::move(st), stacks, 2 * (slices + 1)));
  return s;
}

// The wire side of a cone or cylinder as freeglut draws it: one GL_LINES batch of the slices
// generators, from ring `first` (its vertices first .. first + slices - 1) to ring `last`,
// then `loops` line loops round the consecutive rings from `first`.
static void wireSides(Shape& s, int first, int last, int slices, int loops) {
  std::vector<std::uint16_t> generators, rings;
  for (int j = 0; j < slices; ++j) {
    generators.push_back(idx(first + j));
    generators.push_back(idx(last + j));
  }
  for (int i = 0; i < loops; ++i)
    for (int j = 0; j < slices; ++j) rings.push_back(idx(first + i * slices + j));
  s.batches.push_back(lines(Mode::Lines, std::move(generators), 1, 2 * slices));
  s.batches.push_back(lines(Mode::LineLoop, std::move(rings), loops, slices));
}

Shape cone(float base, float height, int slices, int stacks, bool wire) {
  Shape s;
  if (slices < 1 || stacks < 1) return s;
  const float zStep = height / static_cast<float>(stacks),
              rStep = base / static_cast<float>(stacks);
  // The side normal (cos a · h/l, sin a · h/l, b/l), l = √(h² + b²) (h² + b² in float).
  const float h2b2 = height * height + base * base;
  const float cosn = static_cast<float>(height / std::sqrt(static_cast<double>(h2b2)));
  const float sinn = static_cast<float>(base / std::sqrt(static_cast<double>(h2b2)));
  const Circle c = circle(-slices, false);
  float z = 0.0f, r = base;
  vertex(s, 0.0f, 0.0f, z, 0.0f, 0.0f, -1.0f);  // the base's centre
  for (int j = 0; j < slices; ++j) vertex(s, c.cos[j] * r, c.sin[j] * r, z, 0.0f, 0.0f, -1.0f);
  for (int i = 0; i <= stacks; ++i) {  // the side rings, the last one of radius 0 at the apex
    for (int j = 0; j < slices; ++j)
      vertex(s, c.cos[j] * r, c.sin[j] * r, z, c.cos[j] * cosn, c.sin[j] * cosn, sinn);
    z += zStep;
    r -= rStep;
  }
  tooMany(s, wire ? "glutWireCone" : "glutSolidCone");
  // The first vertex of side ring i.
  auto side = [slices](int i) { return 1 + (i + 1) * slices; };
  if (wire) {
    wireSides(s, side(0), side(stacks), slices, stacks);  // the apex ring is no loop
    return s;
  }
  std::vector<std::uint16_t> st;
  ringStrip(st, 0, 1, slices, true, false);  // the base: its centre with its own ring
  for (int i = 0; i < stacks; ++i) ringStrip(st, side(i), side(i + 1), slices, false, false);
  s.batches.push_back(strips(std::move(st), stacks + 1, 2 * (slices + 1)));
  return s;
}

Shape cylinder(float radius, float height, int slices, int stacks, bool wire) {
  Shape s;
  if (slices < 1 || stacks < 1) return s;
  const float zStep = height / static_cast<float>(stacks);
  const Circle c = circle(-slices, false);
  float z = 0.0f;
  vertex(s, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, -1.0f);  // the bottom's centre and ring
  for (int j = 0; j < slices; ++j)
    vertex(s, c.cos[j] * radius, c.sin[j] * radius, z, 0.0f, 0.0f, -1.0f);
  for (int i = 0; i <= stacks; ++i) {  // the side rings, z summed step by step in float
    for (int j = 0; j < slices; ++j)
      vertex(s, c.cos[j] * radius, c.sin[j] * radius, z, c.cos[j], c.sin[j], 0.0f);
    z += zStep;
  }
  z -= zStep;  // the top ring at the last side ring's z, the top's centre at `height`
  for (int j = 0; j < slices; ++j)
    vertex(s, c.cos[j] * radius, c.sin[j] * radius, z, 0.0f, 0.0f, 1.0f);
  vertex(s, 0.0f, 0.0f, height, 0.0f, 0.0f, 1.0f);
  const int top = s.vertexCount() - 1;
  tooMany(s, wire ? "glutWireCylinder" : "glutSolidCylinder");
  // The first vertex of side ring i; side(stacks + 1) is the top ring.
  auto side = [slices](int i) { return 1 + (i + 1) * slices; };
  if (wire) {
    wireSides(s, side(0), side(stacks), slices, stacks + 1);
    return s;
  }
  std::vector<std::uint16_t> st;
  ringStrip(st, 0, 1, slices, true, false);  // the bottom
  for (int i = 0; i < stacks; ++i) ringStrip(st, side(i), side(i + 1), slices, false, false);
  ringStrip(st, side(stacks + 1), top, slices, false, true);  // the top
  s.batches.push_back(strips(std::move(st), stacks + 2, 2 * (slices + 1)));
  return s;
}

Shape torus(float inner, float outer, int sides, int rings, bool wire) {
  Shape s;
  if (sides < 2 || rings < 2) return s;
  const Circle psi = circle(rings, false), phi = circle(-sides, false);
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < sides; ++i) {
      const float d = outer + phi.cos[i] * inner;  // distance to the z axis
      vertex(s, psi.cos[j] * d, psi.sin[j] * d, phi.sin[i] * inner, psi.cos[j] * phi.cos[i],
             psi.sin[j] * phi.cos[i], phi.sin[i]);
    }
  tooMany(s, wire ? "glutWireTorus" : "glutSolidTorus");
  if (wire) {
    std::vector<std::uint16_t> around, along;
    for (int j = 0; j < rings; ++j)
      for (int i = 0; i < sides; ++i) around.push_back(idx(j * sides + i));
    for (int i = 0; i < sides; ++i)
      for (int j = 0; j < rings; ++j) along.push_back(idx(j * sides + i));
    s.batches.push_back(lines(Mode::LineLoop, std::move(around), rings, sides));
    s.batches.push_back(lines(Mode::LineLoop, std::move(along), sides, rings));
    return s;
  }
  std::vector<std::uint16_t> st;
  // Side i with side i + 1 (the last one with side 0), all the rings round.
  for (int i = 0; i < sides; ++i) {
    const int next = i == sides - 1 ? -i : 1;
    for (int j = 0; j <= rings; ++j) {
      const int k = (j == rings ? 0 : j) * sides + i;
      st.push_back(idx(k));
      st.push_back(idx(k + next));
    }
  }
  s.batches.push_back(strips(std::move(st), sides, 2 * (rings + 1)));
  return s;
}

namespace {

struct Polyhedron {
  std::vector<std::array<double, 3>> v;  // the vertices
  std::vector<std::vector<int>> faces;   // counter-clockwise seen from outside
  std::vector<std::array<double, 3>> n;  // one normal per face
};

std::array<double, 3> faceSum(const Polyhedron& p, const std::vector<int>& f) {
  std::array<double, 3> s{0, 0, 0};
  for (int i : f)
    for (int k = 0; k < 3; ++k) s[k] += p.v[i][k];
  return s;
}

std::array<double, 3> normalized(std::array<double, 3> a) {
  const double l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  return {a[0] / l, a[1] / l, a[2] / l};
}

// A coordinate as freeglut's tables hold it: rounded to float, exact zeros (not −0, nor the
// 1e-16 left by sums that cancel).
float f32(double x) { return std::abs(x) < 1e-12 ? 0.0f : static_cast<float>(x); }

// Most of freeglut's face normals point at the face's centre.
void centreNormals(Polyhedron& p) {
  for (const auto& f : p.faces) p.n.push_back(normalized(faceSum(p, f)));
}

// freeglut's polyhedra: its vertex numbering and each face's first vertex and turn (they fix
// the triangles a face is split into).
Polyhedron make(Solid solid) {
  Polyhedron p;
  switch (solid) {
    case Solid::Cube:
      p.v = {{.5, .5, .5},   {-.5, .5, .5}, {-.5, -.5, .5}, {.5, -.5, .5},
             {.5, -.5, -.5}, {.5, .5, -.5}, {-.5, .5, -.5}, {-.5, -.5, -.5}};
      p.faces = {{0, 1, 2, 3}, {0, 3, 4, 5}, {0, 5, 6, 1},
                 {1, 6, 7, 2}, {7, 4, 3, 2}, {4, 7, 6, 5}};
      centreNormals(p);  // +z, +x, +y, −x, −y, −z
      break;
    case Solid::Tetrahedron: {
      // Circumradius 1, vertex 0 on +x; each face's normal is minus the vertex opposite.
      const double a = 1.0 / 3.0, b = 2.0 * std::sqrt(2.0) / 3.0, c = std::sqrt(2.0) / 3.0,
                   d = std::sqrt(6.0) / 3.0;
      p.v = {{1, 0, 0}, {-a, b, 0}, {-a, -c, d}, {-a, -c, -d}};
      p.faces = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};
      for (int opposite = 0; opposite < 4; ++opposite)
        p.n.push_back({-p.v[opposite][0], -p.v[opposite][1], -p.v[opposite][2]});
      break;
    }
    case Solid::Octahedron:
      p.v = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
      p.faces = {{0, 1, 2}, {0, 5, 1}, {0, 2, 4}, {0, 4, 5},
                 {3, 2, 1}, {3, 1, 5}, {3, 4, 2}, {3, 5, 4}};
      centreNormals(p);
      break;
    case Solid::Dodecahedron: {
      // The cube (±1, ±1, ±1) with two vertices over each face: (0, ±φ, ±1/φ) and cyclic.
      const double f = 0.5 * (1.0 + std::sqrt(5.0)), g = f - 1.0;
      p.v = {{0, f, g},   {-1, 1, 1}, {-g, 0, f},  {g, 0, f},   {1, 1, 1},
             {0, f, -g},  {1, 1, -1}, {g, 0, -f},  {-g, 0, -f}, {-1, 1, -1},
             {0, -f, g},  {1, -1, 1}, {-1, -1, 1}, {0, -f, -g}, {-1, -1, -1},
             {1, -1, -1}, {f, -g, 0}, {f, g, 0},   {-f, g, 0},  {-f, -g, 0}};
      p.faces = {{0, 1, 2, 3, 4},      {5, 6, 7, 8, 9},    {10, 11, 3, 2, 12},
                 {13, 14, 8, 7, 15},   {3, 11, 16, 17, 4}, {2, 1, 18, 19, 12},
                 {7, 6, 17, 16, 15},   {8, 14, 19, 18, 9}, {17, 6, 5, 0, 4},
                 {16, 11, 10, 13, 15}, {18, 1, 0, 5, 9},   {19, 14, 13, 10, 12}};
      centreNormals(p);
      break;
    }
    case Solid::Icosahedron: {
      // Vertices 0 and 11 on ±x, two pentagons at x = ±1/√5 of radius 2/√5.
      p.v.push_back({1, 0, 0});
      for (int k = 0; k < 5; ++k) {
        const double a = 2.0 * kPi * k / 5.0;
        p.v.push_back({1.0 / std::sqrt(5.0), 2.0 / std::sqrt(5.0) * std::cos(a),
                       2.0 / std::sqrt(5.0) * std::sin(a)});
      }
      for (int k : {1, 5, 4, 3, 2}) p.v.push_back({-p.v[k][0], -p.v[k][1], -p.v[k][2]});
      p.v.push_back({-1, 0, 0});
      p.faces = {{0, 1, 2},   {0, 2, 3},  {0, 3, 4},  {0, 4, 5},  {0, 5, 1},
                 {1, 8, 2},   {2, 7, 3},  {3, 6, 4},  {4, 10, 5}, {5, 9, 1},
                 {1, 9, 8},   {2, 8, 7},  {3, 7, 6},  {4, 6, 10}, {5, 10, 9},
                 {11, 9, 10}, {11, 8, 9}, {11, 7, 8}, {11, 6, 7}, {11, 10, 6}};
      // freeglut's normals here are the plain cross products of two edges, (v1 − v0) × (v2 − v0):
      // of length edge² · √3/2 ≈ 0.957, not unit vectors.
      for (const auto& f : p.faces) {
        const auto &a = p.v[f[0]], &b = p.v[f[1]], &c = p.v[f[2]];
        const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                     w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        p.n.push_back(
            {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]});
      }
      break;
    }
    case Solid::RhombicDodecahedron: {
      const double s = std::sqrt(0.5);
      p.v = {{0, 0, 1},   {s, 0, .5},   {0, s, .5},   {-s, 0, .5}, {0, -s, .5},
             {s, s, 0},   {-s, s, 0},   {-s, -s, 0},  {s, -s, 0},  {s, 0, -.5},
             {0, s, -.5}, {-s, 0, -.5}, {0, -s, -.5}, {0, 0, -1}};
      p.faces = {{0, 1, 5, 2},   {0, 2, 6, 3},    {0, 3, 7, 4},    {0, 4, 8, 1},
                 {5, 10, 6, 2},  {6, 11, 7, 3},   {7, 12, 8, 4},   {8, 9, 5, 1},
                 {5, 9, 13, 10}, {6, 10, 13, 11}, {7, 11, 13, 12}, {8, 12, 13, 9}};
      // freeglut's normals: unit ones for the 4 faces round the equator, but the face's centre
      // (length 1/√2, not a unit vector) for the 8 faces at the poles.
      for (const auto& f : p.faces) {
        std::array<double, 3> m = faceSum(p, f);
        for (double& x : m) x /= 4.0;
        p.n.push_back(m[2] == 0.0 ? normalized(m) : m);
      }
      break;
    }
  }
  return p;
}

// Per-face vertices with the face's normal, then the triangles or the face outlines.
Shape expand(const Polyhedron& p, float size, bool wire) {
  Shape s;
  const int k = static_cast<int>(p.faces[0].size());
  for (std::size_t f = 0; f < p.faces.size(); ++f)
    for (int i : p.faces[f]) {
      const auto& v = p.v[i];
      const auto& n = p.n[f];
      vertex(s, size * f32(v[0]), size * f32(v[1]), size * f32(v[2]), f32(n[0]), f32(n[1]),
             f32(n[2]));
    }
  const int faces = static_cast<int>(p.faces.size());
  Batch b;
  if (wire) {
    b.mode = Mode::LineLoop;
    b.parts = faces;
    b.perPart = k;
  } else if (k == 3) {
    b.parts = 1;
    b.perPart = 3 * faces;
  } else {
    static const int quad[] = {0, 1, 2, 0, 2, 3}, pentagon[] = {0, 1, 2, 0, 2, 4, 4, 2, 3};
    const int* split = k == 4 ? quad : pentagon;
    const int n = k == 4 ? 6 : 9;
    for (int f = 0; f < faces; ++f)
      for (int i = 0; i < n; ++i) b.indices.push_back(idx(f * k + split[i]));
    b.parts = 1;
    b.perPart = static_cast<int>(b.indices.size());
  }
  s.batches.push_back(std::move(b));
  return s;
}

}  // namespace

Shape polyhedron(Solid solid, float size, bool wire) {
  static const Polyhedron shapes[] = {make(Solid::Cube),        make(Solid::Tetrahedron),
                                      make(Solid::Octahedron),  make(Solid::Dodecahedron),
                                      make(Solid::Icosahedron), make(Solid::RhombicDodecahedron)};
  return expand(shapes[static_cast<int>(solid)], solid == Solid::Cube ? size : 1.0f, wire);
}

Shape sierpinskiSponge(int levels, const double offset[3], float scale, bool wire) {
  Shape s;
  if (levels < 0) return s;
  static const Polyhedron t = make(Solid::Tetrahedron);
  float tv[4][3];
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) tv[i][k] = f32(t.v[i][k]);
  // freeglut's recursion: a tetrahedron of half the scale at each vertex of this one; the
  // offsets in double, the vertices as float offset + float scale × vertex.
  auto generate = [&](auto& self, int level, const double* at, float sc) -> void {
    if (level == 0) {
      for (std::size_t f = 0; f < 4; ++f)
        for (int i : t.faces[f])
          vertex(s, static_cast<float>(at[0]) + sc * tv[i][0],
                 static_cast<float>(at[1]) + sc * tv[i][1],
                 static_cast<float>(at[2]) + sc * tv[i][2], f32(t.n[f][0]), f32(t.n[f][1]),
                 f32(t.n[f][2]));
      return;
    }
    const float half = static_cast<float>(sc / 2.0);
    for (int i = 0; i < 4; ++i) {
      const double local[3] = {at[0] + half * tv[i][0], at[1] + half * tv[i][1],
                               at[2] + half * tv[i][2]};
      self(self, level - 1, local, half);
    }
  };
  generate(generate, levels, offset, scale);
  Batch b;
  if (wire) {
    b.mode = Mode::LineLoop;
    b.parts = s.vertexCount() / 3;
    b.perPart = 3;
  } else {
    b.parts = 1;
    b.perPart = s.vertexCount();
  }
  s.batches.push_back(std::move(b));
  return s;
}

namespace {

GLenum glMode(Mode m) {
  switch (m) {
    case Mode::Triangles:
      return GL_TRIANGLES;
    case Mode::TriangleStrip:
      return GL_TRIANGLE_STRIP;
    case Mode::Lines:
      return GL_LINES;
    case Mode::LineStrip:
      return GL_LINE_STRIP;
    case Mode::LineLoop:
      return GL_LINE_LOOP;
  }
  return GL_TRIANGLES;
}

}  // namespace

// freeglut's OpenGL 1.1 path: client-side vertex and normal arrays, and texture coordinates
// where the shape has them (enabled, drawn, then disabled). Client arrays need no vertex array
// object nor buffer bound: any the program has bound are set aside and restored.
void draw(const Shape& s) {
  if (s.vertices.empty()) return;
  GLint vao = 0, arrayBuffer = 0, elementBuffer = 0;
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
  if (vao) glBindVertexArray(0);
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &arrayBuffer);
  glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &elementBuffer);
  if (arrayBuffer) glBindBuffer(GL_ARRAY_BUFFER, 0);
  if (elementBuffer) glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, s.vertices.data());
  glNormalPointer(GL_FLOAT, 0, s.normals.data());
  if (!s.texcoords.empty()) {
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, s.texcoords.data());
  }
  for (const auto& b : s.batches)
    for (int i = 0; i < b.parts; ++i) {
      if (b.indices.empty())
        glDrawArrays(glMode(b.mode), i * b.perPart, b.perPart);
      else
        glDrawElements(glMode(b.mode), b.perPart, GL_UNSIGNED_SHORT,
                       b.indices.data() + static_cast<std::size_t>(i) * b.perPart);
    }
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  if (!s.texcoords.empty()) glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  if (elementBuffer) glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLuint>(elementBuffer));
  if (arrayBuffer) glBindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(arrayBuffer));
  if (vao) glBindVertexArray(static_cast<GLuint>(vao));
}

}  // namespace illum::g3x::glut

namespace {

using illum::g3x::glut::draw;
using illum::g3x::glut::Solid;

namespace glut = illum::g3x::glut;

}  // namespace

extern "C" {

// freeglut's entry points narrow their double arguments to float first.
void glutSolidSphere(double radius, GLint slices, GLint stacks) {
  draw(glut::sphere(static_cast<float>(radius), slices, stacks, false));
}
void glutWireSphere(double radius, GLint slices, GLint stacks) {
  draw(glut::sphere(static_cast<float>(radius), slices, stacks, true));
}
void glutSolidCone(double base, double height, GLint slices, GLint stacks) {
  draw(glut::cone(static_cast<float>(base), static_cast<float>(height), slices, stacks, false));
}
void glutWireCone(double base, double height, GLint slices, GLint stacks) {
  draw(glut::cone(static_cast<float>(base), static_cast<float>(height), slices, stacks, true));
}
void glutSolidCylinder(double radius, double height, GLint slices, GLint stacks) {
  draw(glut::cylinder(static_cast<float>(radius), static_cast<float>(height), slices, stacks,
                      false));
}
void glutWireCylinder(double radius, double height, GLint slices, GLint stacks) {
  draw(
      glut::cylinder(static_cast<float>(radius), static_cast<float>(height), slices, stacks, true));
}
void glutSolidTorus(double innerRadius, double outerRadius, GLint sides, GLint rings) {
  draw(glut::torus(static_cast<float>(innerRadius), static_cast<float>(outerRadius), sides, rings,
                   false));
}
void glutWireTorus(double innerRadius, double outerRadius, GLint sides, GLint rings) {
  draw(glut::torus(static_cast<float>(innerRadius), static_cast<float>(outerRadius), sides, rings,
                   true));
}
void glutSolidCube(double size) {
  draw(glut::polyhedron(Solid::Cube, static_cast<float>(size), false));
}
void glutWireCube(double size) {
  draw(glut::polyhedron(Solid::Cube, static_cast<float>(size), true));
}
void glutSolidTetrahedron(void) { draw(glut::polyhedron(Solid::Tetrahedron, 1.0f, false)); }
void glutWireTetrahedron(void) { draw(glut::polyhedron(Solid::Tetrahedron, 1.0f, true)); }
void glutSolidOctahedron(void) { draw(glut::polyhedron(Solid::Octahedron, 1.0f, false)); }
void glutWireOctahedron(void) { draw(glut::polyhedron(Solid::Octahedron, 1.0f, true)); }
void glutSolidDodecahedron(void) { draw(glut::polyhedron(Solid::Dodecahedron, 1.0f, false)); }
void glutWireDodecahedron(void) { draw(glut::polyhedron(Solid::Dodecahedron, 1.0f, true)); }
void glutSolidIcosahedron(void) { draw(glut::polyhedron(Solid::Icosahedron, 1.0f, false)); }
void glutWireIcosahedron(void) { draw(glut::polyhedron(Solid::Icosahedron, 1.0f, true)); }
void glutSolidRhombicDodecahedron(void) {
  draw(glut::polyhedron(Solid::RhombicDodecahedron, 1.0f, false));
}
void glutWireRhombicDodecahedron(void) {
  draw(glut::polyhedron(Solid::RhombicDodecahedron, 1.0f, true));
}
void glutSolidSierpinskiSponge(int num_levels, double offset[3], double scale) {
  draw(glut::sierpinskiSponge(num_levels, offset, static_cast<float>(scale), false));
}
void glutWireSierpinskiSponge(int num_levels, double offset[3], double scale) {
  draw(glut::sierpinskiSponge(num_levels, offset, static_cast<float>(scale), true));
}

}  // extern "C"
