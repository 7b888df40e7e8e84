// freeglut's shapes as libg3x draws them, captured from OpenGL itself: a headless g3x program
// (in a child process, as g3x_MainStart runs once per process) draws each shape under a
// transform-feedback shader that records the object-space vertices and normals of every
// primitive OpenGL assembles. They are compared, triangle by triangle in drawing order, with
// the layout computed here by hand from freeglut's description: ring and pole vertices, which
// diagonal splits each quad, the winding, the normals (the icosahedron's and the rhombic
// dodecahedron's are not unit vectors in freeglut). Tolerance 2e-6: the shapes are computed in
// float, the expectations in double. Degenerate triangles of the strips (at poles and apexes)
// are left out. Also the bitmap fonts: raster advances, line steps and the glyphs' place. The
// teaset (teapot, teacup, teaspoon) against facts computed here from its patches
// (src/g3x/teapot_data.h, evaluated by de Casteljau in double) and by hand.

#define GL_GLEXT_PROTOTYPES 1
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

// After the system headers: the g3x headers define short macros (PI, MIN, ...).
#include "../../src/g3x/teapot_data.h"
#include "g3x/g3x.h"

namespace {

using V3 = std::array<double, 3>;
struct Vertex {
  V3 p, n;
};
using Prim = std::vector<Vertex>;  // 2 (lines) or 3 (triangles) vertices

constexpr double kTol = 2e-6;
const double kPi = std::acos(-1.0);

// --- the child: draws and records -----------------------------------------------------------

FILE* gOut = nullptr;
GLuint gProgram = 0, gBuffer = 0, gQuery = 0;

void setUpCapture() {
  const char* vs =
      "#version 150 compatibility\n"
      "out vec3 p; out vec3 n;\n"
      "void main() { p = gl_Vertex.xyz; n = gl_Normal; gl_Position = ftransform(); }\n";
  const GLuint s = glCreateShader(GL_VERTEX_SHADER);
  glShaderSource(s, 1, &vs, nullptr);
  glCompileShader(s);
  gProgram = glCreateProgram();
  glAttachShader(gProgram, s);
  const char* varyings[] = {"p", "n"};
  glTransformFeedbackVaryings(gProgram, 2, varyings, GL_INTERLEAVED_ATTRIBS);
  glLinkProgram(gProgram);
  glGenBuffers(1, &gBuffer);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, gBuffer);
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, 1 << 20, nullptr, GL_STATIC_READ);
  glGenQueries(1, &gQuery);
}

template <class F>
void capture(const char* name, bool lines, F draw) {
  glUseProgram(gProgram);
  glEnable(GL_RASTERIZER_DISCARD);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, gBuffer);
  glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, gQuery);
  glBeginTransformFeedback(lines ? GL_LINES : GL_TRIANGLES);
  draw();
  glEndTransformFeedback();
  glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
  glDisable(GL_RASTERIZER_DISCARD);
  glUseProgram(0);
  GLuint prims = 0;
  glGetQueryObjectuiv(gQuery, GL_QUERY_RESULT, &prims);
  const int per = lines ? 2 : 3;
  std::vector<float> d(static_cast<std::size_t>(prims) * per * 6);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, gBuffer);
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0,
                     static_cast<GLsizeiptr>(d.size() * sizeof(float)), d.data());
  std::fprintf(gOut, "shape %s %d %u\n", name, per, prims);
  for (float x : d) std::fprintf(gOut, "%a\n", static_cast<double>(x));
}

void value(const char* name, double v) { std::fprintf(gOut, "value %s %a\n", name, v); }

void rasterPosition(const char* name) {
  GLfloat p[4];
  glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
  value((std::string(name) + ".x").c_str(), p[0]);
  value((std::string(name) + ".y").c_str(), p[1]);
}

void drawAndRecord() {
  setUpCapture();
  capture("cube", false, [] { glutSolidCube(2.0); });
  capture("sphere", false, [] { glutSolidSphere(2.0, 4, 3); });
  capture("cone", false, [] { glutSolidCone(1.0, 2.0, 4, 2); });
  capture("cylinder", false, [] { glutSolidCylinder(1.0, 3.0, 3, 1); });
  capture("torus", false, [] { glutSolidTorus(0.5, 2.0, 4, 3); });
  capture("tetrahedron", false, [] { glutSolidTetrahedron(); });
  capture("octahedron", false, [] { glutSolidOctahedron(); });
  capture("dodecahedron", false, [] { glutSolidDodecahedron(); });
  capture("icosahedron", false, [] { glutSolidIcosahedron(); });
  capture("rhombic", false, [] { glutSolidRhombicDodecahedron(); });
  capture("wirecube", true, [] { glutWireCube(1.0); });
  capture("wiresphere", true, [] { glutWireSphere(2.0, 4, 3); });
  capture("wiretorus", true, [] { glutWireTorus(0.5, 2.0, 4, 3); });
  capture("teapot", false, [] { glutSolidTeapot(1.0); });
  capture("wireteapot", true, [] { glutWireTeapot(1.0); });
  capture("teacup", false, [] { glutSolidTeacup(1.0); });
  capture("wireteacup", true, [] { glutWireTeacup(1.0); });
  capture("teaspoon", false, [] { glutSolidTeaspoon(1.0); });
  capture("wireteaspoon", true, [] { glutWireTeaspoon(1.0); });
  capture("none", false, [] {
    glutSolidSphere(1.0, 0, 4);  // nothing, as freeglut: no slices, too few stacks or rings
    glutSolidSphere(1.0, 4, 1);
    glutSolidTorus(0.5, 1.0, 1, 4);
    glutSolidCone(1.0, 1.0, 4, 0);
  });
  // The bitmap fonts, in white, unlit, into the drawing area (cleared black).
  void* font = GLUT_BITMAP_HELVETICA_18;
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glColor3f(1.f, 1.f, 1.f);
  glWindowPos2i(20, 30);
  rasterPosition("start");
  glutBitmapCharacter(font, 'W');
  rasterPosition("afterW");
  glFinish();
  std::vector<unsigned char> rgb(128 * 96 * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, 128, 96, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  int x0 = 1000, x1 = -1, y0 = 1000, y1 = -1, lit = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 128; ++x)
      if (rgb[(y * 128 + x) * 3] == 255) {
        ++lit;
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  value("W.lit", lit);
  value("W.x0", x0), value("W.x1", x1), value("W.y0", y0), value("W.y1", y1);
  glWindowPos2i(20, 80);
  glutBitmapString(font, reinterpret_cast<const unsigned char*>("ab\ncd"));
  rasterPosition("afterString");
  glEnable(GL_LIGHTING);
  glEnable(GL_DEPTH_TEST);
  std::fflush(gOut);
}

// --- the parent: reads what the child recorded ------------------------------------------------

struct Recorded {
  std::map<std::string, std::vector<Prim>> shapes;
  std::map<std::string, double> values;
};

Recorded run() {
  const std::string dir = ::testing::TempDir();
  const std::string data = dir + "glut_shapes_" + std::to_string(getpid()) + ".txt";
  const std::string png = dir + "glut_shapes_" + std::to_string(getpid()) + ".png";
  const pid_t child = fork();
  if (child == 0) {
    gOut = std::fopen(data.c_str(), "w");
    setenv("G3X_SNAPSHOT", png.c_str(), 1);
    unsetenv("G3X_MODEL");
    g3x_InitWindow(const_cast<char*>("glut_shapes_test"), 128, 96);
    g3x_SetDrawFunction(drawAndRecord);
    const int rc = g3x_MainStart();
    std::fclose(gOut);
    _exit(rc);
  }
  int status = -1;
  waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the headless g3x program failed";
  Recorded r;
  std::ifstream in(data);
  std::string kind;
  while (in >> kind) {
    std::string name, x;
    in >> name;
    if (kind == "value") {
      in >> x;
      r.values[name] = std::strtod(x.c_str(), nullptr);
      continue;
    }
    int per = 0;
    unsigned count = 0;
    in >> per >> count;
    auto& prims = r.shapes[name];
    for (unsigned i = 0; i < count; ++i) {
      Prim p(static_cast<std::size_t>(per));
      for (Vertex& v : p)
        for (double* c : {&v.p[0], &v.p[1], &v.p[2], &v.n[0], &v.n[1], &v.n[2]}) {
          in >> x;
          *c = std::strtod(x.c_str(), nullptr);
        }
      prims.push_back(p);
    }
  }
  std::remove(data.c_str());
  std::remove(png.c_str());
  return r;
}

const Recorded& recorded() {
  static const Recorded r = run();
  return r;
}

// --- comparisons --------------------------------------------------------------------------------

V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const V3& a) { return std::sqrt(dot(a, a)); }
bool near(const V3& a, const V3& b) { return norm(sub(a, b)) < kTol * std::max(1.0, norm(b)); }

bool degenerate(const Prim& t) {
  return near(t[0].p, t[1].p) || near(t[1].p, t[2].p) || near(t[2].p, t[0].p);
}

std::vector<Prim> solid(const std::string& name) {
  std::vector<Prim> out;
  for (const Prim& t : recorded().shapes.at(name))
    if (!degenerate(t)) out.push_back(t);
  return out;
}

bool same(const Vertex& a, const Vertex& b) { return near(a.p, b.p) && near(a.n, b.n); }

// The same triangle with the same winding: equal up to a rotation of its vertices.
bool sameTriangle(const Prim& got, const Prim& want) {
  for (int r = 0; r < 3; ++r)
    if (same(got[r], want[0]) && same(got[(r + 1) % 3], want[1]) && same(got[(r + 2) % 3], want[2]))
      return true;
  return false;
}

std::string str(const Prim& t) {
  std::ostringstream s;
  for (const Vertex& v : t)
    s << "(" << v.p[0] << " " << v.p[1] << " " << v.p[2] << " | " << v.n[0] << " " << v.n[1] << " "
      << v.n[2] << ") ";
  return s.str();
}

void expectTriangles(const std::string& name, const std::vector<Prim>& want) {
  const std::vector<Prim> got = solid(name);
  ASSERT_EQ(got.size(), want.size()) << name;
  for (std::size_t i = 0; i < want.size(); ++i)
    EXPECT_TRUE(sameTriangle(got[i], want[i]))
        << name << " triangle " << i << ": got " << str(got[i]) << " want " << str(want[i]);
}

// Every triangle counter-clockwise seen from outside (the shape is star-shaped about `c`).
void expectOutward(const std::string& name, const V3& c = {0, 0, 0}) {
  for (const Prim& t : solid(name)) {
    const V3 g = {(t[0].p[0] + t[1].p[0] + t[2].p[0]) / 3, (t[0].p[1] + t[1].p[1] + t[2].p[1]) / 3,
                  (t[0].p[2] + t[1].p[2] + t[2].p[2]) / 3};
    EXPECT_GT(dot(cross(sub(t[1].p, t[0].p), sub(t[2].p, t[0].p)), sub(g, c)), 0.0)
        << name << ": " << str(t);
  }
}

Vertex vtx(V3 p, V3 n) { return {p, n}; }
Prim tri(const Vertex& a, const Vertex& b, const Vertex& c) { return {a, b, c}; }

}  // namespace

TEST(GlutShapes, CubeFacesSplitAlongTheFirstCornersDiagonal) {
  // glutSolidCube(2): faces +z, +x, +y, −x, −y, −z, corners from (1,1,1) or its nearest, each
  // quad split 0-1-2 / 0-2-3, the face's normal at its corners.
  const double c[6][4][3] = {{{1, 1, 1}, {-1, 1, 1}, {-1, -1, 1}, {1, -1, 1}},
                             {{1, 1, 1}, {1, -1, 1}, {1, -1, -1}, {1, 1, -1}},
                             {{1, 1, 1}, {1, 1, -1}, {-1, 1, -1}, {-1, 1, 1}},
                             {{-1, 1, 1}, {-1, 1, -1}, {-1, -1, -1}, {-1, -1, 1}},
                             {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}},
                             {{1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}}};
  const V3 n[6] = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  std::vector<Prim> want;
  for (int f = 0; f < 6; ++f) {
    Vertex q[4];
    for (int k = 0; k < 4; ++k) q[k] = vtx({c[f][k][0], c[f][k][1], c[f][k][2]}, n[f]);
    want.push_back(tri(q[0], q[1], q[2]));
    want.push_back(tri(q[0], q[2], q[3]));
  }
  expectTriangles("cube", want);
  expectOutward("cube");
}

TEST(GlutShapes, SphereRingsClockwiseAndQuadsSplitUpperLeftToLowerRight) {
  // glutSolidSphere(2, 4, 3): poles N, S and rings A (60° from +z), B (120°), their points at
  // azimuths 0, −90°, −180°, −270° (clockwise seen from +z); normal = position / radius. Caps
  // (A_j, N, A_j+1), (S, B_j, B_j+1); in the band, the quad A_j A_j+1 B_j+1 B_j is split along
  // A_j–B_j+1.
  auto P = [](double polar, int j) {
    const double a = -kPi / 2 * j;
    const V3 n = {std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar)};
    return vtx({2 * n[0], 2 * n[1], 2 * n[2]}, n);
  };
  const Vertex N = vtx({0, 0, 2}, {0, 0, 1}), S = vtx({0, 0, -2}, {0, 0, -1});
  std::vector<Prim> want;
  for (int j = 0; j < 4; ++j) want.push_back(tri(P(kPi / 3, j), N, P(kPi / 3, j + 1)));
  for (int j = 0; j < 4; ++j) {
    const Vertex a0 = P(kPi / 3, j), a1 = P(kPi / 3, j + 1), b0 = P(2 * kPi / 3, j),
                 b1 = P(2 * kPi / 3, j + 1);
    want.push_back(tri(b0, a0, b1));
    want.push_back(tri(b1, a0, a1));
  }
  for (int j = 0; j < 4; ++j) want.push_back(tri(S, P(2 * kPi / 3, j), P(2 * kPi / 3, j + 1)));
  expectTriangles("sphere", want);
  expectOutward("sphere");
}

TEST(GlutShapes, ConeBaseAndSideRingsHaveTheirOwnNormals) {
  // glutSolidCone(1, 2, 4, 2): the base (centre O, ring Q, normal −z), then side rings at
  // z = 0, 1, 2 of radius 1, 1/2, 0 with the side normal (2cos a, 2sin a, 1)/√5; each side quad
  // split along (upper j)–(lower j+1); the apex's triangles are degenerate but for one each.
  auto side = [](int k, int j) {
    const double a = -kPi / 2 * j, r = 1.0 - 0.5 * k;
    return vtx(
        {r * std::cos(a), r * std::sin(a), double(k)},
        {2 / std::sqrt(5.0) * std::cos(a), 2 / std::sqrt(5.0) * std::sin(a), 1 / std::sqrt(5.0)});
  };
  auto base = [](int j) {
    return vtx({std::cos(-kPi / 2 * j), std::sin(-kPi / 2 * j), 0}, {0, 0, -1});
  };
  const Vertex O = vtx({0, 0, 0}, {0, 0, -1});
  std::vector<Prim> want;
  for (int j = 0; j < 4; ++j) want.push_back(tri(O, base(j), base(j + 1)));
  for (int j = 0; j < 4; ++j) {
    want.push_back(tri(side(0, j), side(1, j), side(0, j + 1)));
    want.push_back(tri(side(0, j + 1), side(1, j), side(1, j + 1)));
  }
  for (int j = 0; j < 4; ++j) want.push_back(tri(side(1, j), side(2, j), side(1, j + 1)));
  expectTriangles("cone", want);
  expectOutward("cone", {0, 0, 0.5});
}

TEST(GlutShapes, CylinderCapsAndSide) {
  // glutSolidCylinder(1, 3, 3, 1): bottom cap (normal −z), the side (radial normals), the top
  // cap (normal +z, centre at z = 3); azimuths 0, −120°, −240°.
  auto ring = [](double z, int j, V3 n) {
    const double a = -2 * kPi / 3 * j;
    if (n[2] == 0) n = {std::cos(a), std::sin(a), 0};
    return vtx({std::cos(a), std::sin(a), z}, n);
  };
  const V3 down = {0, 0, -1}, up = {0, 0, 1}, radial = {0, 0, 0};
  std::vector<Prim> want;
  for (int j = 0; j < 3; ++j)
    want.push_back(tri(vtx({0, 0, 0}, down), ring(0, j, down), ring(0, j + 1, down)));
  for (int j = 0; j < 3; ++j) {
    want.push_back(tri(ring(0, j, radial), ring(3, j, radial), ring(0, j + 1, radial)));
    want.push_back(tri(ring(0, j + 1, radial), ring(3, j, radial), ring(3, j + 1, radial)));
  }
  for (int j = 0; j < 3; ++j)
    want.push_back(tri(ring(3, j + 1, up), ring(3, j, up), vtx({0, 0, 3}, up)));
  expectTriangles("cylinder", want);
  expectOutward("cylinder", {0, 0, 1.5});
}

TEST(GlutShapes, TorusStripsRunAlongTheRings) {
  // glutSolidTorus(0.5, 2, 4, 3): V(j, i) at ring angle 120°·j (counter-clockwise) and tube
  // angle −90°·i; one strip per tube side i, round the rings, each quad split along
  // V(j, i+1)–V(j+1, i).
  auto V = [](int j, int i) {
    const double psi = 2 * kPi / 3 * j, phi = -kPi / 2 * i, d = 2 + 0.5 * std::cos(phi);
    return vtx({d * std::cos(psi), d * std::sin(psi), 0.5 * std::sin(phi)},
               {std::cos(psi) * std::cos(phi), std::sin(psi) * std::cos(phi), std::sin(phi)});
  };
  std::vector<Prim> want;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) {
      want.push_back(tri(V(j, i), V(j, i + 1), V(j + 1, i)));
      want.push_back(tri(V(j + 1, i), V(j, i + 1), V(j + 1, i + 1)));
    }
  expectTriangles("torus", want);
  for (const Prim& t : solid("torus")) {  // outward: along the vertices' normals
    const V3 m = cross(sub(t[1].p, t[0].p), sub(t[2].p, t[0].p));
    EXPECT_GT(dot(m, t[0].n) + dot(m, t[1].n) + dot(m, t[2].n), 0.0) << str(t);
  }
}

TEST(GlutShapes, PolyhedraAreFlatWithFreeglutsNormals) {
  struct Case {
    const char* name;
    std::size_t triangles;
    double radius;  // of every vertex
  };
  for (const Case& c : {Case{"tetrahedron", 4, 1.0}, Case{"octahedron", 8, 1.0},
                        Case{"dodecahedron", 36, std::sqrt(3.0)}, Case{"icosahedron", 20, 1.0},
                        Case{"rhombic", 24, 1.0}}) {
    const std::vector<Prim> got = solid(c.name);
    EXPECT_EQ(got.size(), c.triangles) << c.name;
    for (const Prim& t : got) {
      const V3 m = cross(sub(t[1].p, t[0].p), sub(t[2].p, t[0].p));
      EXPECT_TRUE(near(t[1].n, t[0].n) && near(t[2].n, t[0].n))
          << c.name << ": one normal per face";
      EXPECT_GT(dot(m, t[0].n), (1 - 1e-6) * norm(m) * norm(t[0].n))
          << c.name << ": the normal of the face";
      if (std::string(c.name) == "rhombic") continue;  // its vertices are at 1 and √3/2
      for (const Vertex& v : t) EXPECT_NEAR(norm(v.p), c.radius, kTol) << c.name;
    }
    expectOutward(c.name);
  }
  // The tetrahedron: its first face is the one opposite vertex (1,0,0), of normal (−1,0,0)
  // (each face's normal is minus the vertex opposite).
  const Prim t = solid("tetrahedron").at(0);
  EXPECT_TRUE(near(t[0].n, {-1, 0, 0})) << str(t);
  // The icosahedron's normals are the cross products (v1 − v0) × (v2 − v0) of its faces, of
  // length edge² · √3/2 ≈ 0.9574 (the first face: (1,0,0), (1/√5, 2/√5, 0), and the next
  // vertex of the pentagon at x = 1/√5).
  const double e2 = 2 - 2 / std::sqrt(5.0);  // edge² for circumradius 1
  for (const Prim& f : solid("icosahedron"))
    EXPECT_NEAR(norm(f[0].n), e2 * std::sqrt(3.0) / 2, 1e-6);
  const V3 v0 = {1, 0, 0}, v1 = {1 / std::sqrt(5.0), 2 / std::sqrt(5.0), 0},
           v2 = {1 / std::sqrt(5.0), 2 / std::sqrt(5.0) * std::cos(2 * kPi / 5),
                 2 / std::sqrt(5.0) * std::sin(2 * kPi / 5)};
  const Prim i0 = solid("icosahedron").at(0);
  EXPECT_TRUE(near(i0[0].p, v0) && near(i0[1].p, v1) && near(i0[2].p, v2)) << str(i0);
  EXPECT_TRUE(near(i0[0].n, cross(sub(v1, v0), sub(v2, v0)))) << str(i0);
  // The rhombic dodecahedron: unit normals on the 4 faces at the equator, (±√2/4, ±√2/4, ±1/2)
  // (length 1/√2) on the 8 at the poles.
  int unit = 0, slanted = 0;
  for (const Prim& f : solid("rhombic")) {
    if (std::abs(norm(f[0].n) - 1) < 1e-6) ++unit;
    if (std::abs(norm(f[0].n) - std::sqrt(0.5)) < 1e-6 &&
        std::abs(std::abs(f[0].n[2]) - 0.5) < 1e-6)
      ++slanted;
  }
  EXPECT_EQ(unit, 8);      // 4 faces, 2 triangles each
  EXPECT_EQ(slanted, 16);  // 8 faces
}

TEST(GlutShapes, WireShapesAreLinesOnTheSameVertices) {
  // glutWireCube: a line loop per face (6 × 4 segments). glutWireSphere(2, 4, 3): 4 meridians
  // from N through A_j and B_j to S (3 segments each), then the 2 parallels (4 each).
  // glutWireTorus(0.5, 2, 4, 3): a loop round the tube at each ring (3 × 4), then one along
  // each side (4 × 3).
  const auto& r = recorded().shapes;
  EXPECT_EQ(r.at("wirecube").size(), 24u);
  ASSERT_EQ(r.at("wiresphere").size(), 20u);
  const Prim& first = r.at("wiresphere")[0];
  EXPECT_TRUE(near(first[0].p, {0, 0, 2}) && near(first[1].p, {2 * std::sin(kPi / 3), 0, 1}))
      << str(first);
  const Prim& parallel = r.at("wiresphere")[12];
  EXPECT_TRUE(near(parallel[0].p, {std::sqrt(3.0), 0, 1}) &&
              near(parallel[1].p, {0, -std::sqrt(3.0), 1}))
      << str(parallel);
  EXPECT_EQ(r.at("wiretorus").size(), 24u);
  EXPECT_TRUE(r.at("none").empty());
}

namespace {

// The teapot's patches by de Casteljau, in double: a patch's point at (u, v) (rows along u),
// put into GLUT's frame for glutSolidTeapot(1): (x, y, z) -> (x, z - 1.575, -y) / 2.
V3 casteljau(V3 p[4], double t) {
  for (int n = 3; n > 0; --n)
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) p[i][k] = (1 - t) * p[i][k] + t * p[i + 1][k];
  return p[0];
}

V3 teapotPoint(const illum::g3x::teaset::Patch& patch, double u, double v) {
  V3 rows[4];
  for (int r = 0; r < 4; ++r) {
    V3 c[4];
    for (int j = 0; j < 4; ++j) c[j] = {patch.cp[r][j][0], patch.cp[r][j][1], patch.cp[r][j][2]};
    rows[r] = casteljau(c, v);
  }
  const V3 p = casteljau(rows, u);
  return {p[0] / 2, (p[2] - 1.575) / 2, -p[1] / 2};
}

}  // namespace

TEST(GlutTeapot, FreeglutsGridOfTrianglesOnThirtyTwoPatches) {
  namespace ts = illum::g3x::teaset;
  // 6 patches of revolution in 4 quadrants and 4 halves mirrored: 32 patches of 8 x 8 points
  // (7 x 7 cells, 2 triangles each), all drawn, the degenerate ones at the poles too.
  const std::vector<Prim>& t = recorded().shapes.at("teapot");
  ASSERT_EQ(t.size(), 32u * 7 * 7 * 2);
  // Vertex 0: the rim's first control point (1.4, 0, 2.4), its normal from the tangents
  // 3(P01 - P00) = (0, 0, 1.176) along v and 3(P10 - P00) = (-0.09375, 0.196875, 0) along u:
  // their cross product is along (-2.1, -1, 0). The first triangle is vertices 0, 8, 9:
  // (u, v) = (0, 0), (1/7, 0), (1/7, 1/7).
  const double l = std::sqrt(2.1 * 2.1 + 1);
  EXPECT_TRUE(same(t[0][0], vtx({0.7, 0.4125, 0}, {-2.1 / l, -1 / l, 0}))) << str(t[0]);
  EXPECT_TRUE(near(t[0][1].p, teapotPoint(ts::kTeapotRound[0], 1 / 7.0, 0))) << str(t[0]);
  EXPECT_TRUE(near(t[0][2].p, teapotPoint(ts::kTeapotRound[0], 1 / 7.0, 1 / 7.0))) << str(t[0]);
  // The copies follow their patch (98 triangles each): the rim's first point turned by 90°,
  // 180°, 270° about y ((x, y, z) -> (z, y, -x), ...); the handle's first patch (the 25th),
  // from its first corner (-1.6, 0, 2.025), then its mirror image, rows reversed: from the
  // corner (-2.7, 0, 1.8) of its last row.
  EXPECT_TRUE(near(t[98][0].p, {0, 0.4125, -0.7})) << str(t[98]);
  EXPECT_TRUE(near(t[2 * 98][0].p, {-0.7, 0.4125, 0})) << str(t[2 * 98]);
  EXPECT_TRUE(near(t[3 * 98][0].p, {0, 0.4125, 0.7})) << str(t[3 * 98]);
  EXPECT_TRUE(near(t[24 * 98][0].p, {-0.8, 0.225, 0})) << str(t[24 * 98]);
  EXPECT_TRUE(near(t[25 * 98][0].p, {-1.35, 0.1125, 0})) << str(t[25 * 98]);
  // The last vertex: the spout tip's corner (3.3, 0, 2.4) (the last patch is the tip's mirror
  // image, its rows reversed), in the last triangle (u, v) = (6/7, 6/7), (1, 1), (6/7, 1).
  const Prim& last = t.back();
  EXPECT_TRUE(near(last[1].p, {1.65, 0.4125, 0})) << str(last);
  auto mirrored = [](V3 p) { return V3{p[0], p[1], -p[2]}; };
  EXPECT_TRUE(near(last[0].p, mirrored(teapotPoint(ts::kTeapotHalf[3], 1 / 7.0, 6 / 7.0))))
      << str(last);
  EXPECT_TRUE(near(last[2].p, mirrored(teapotPoint(ts::kTeapotHalf[3], 1 / 7.0, 1.0))))
      << str(last);
  // Unit normals everywhere (the knob's top and the bottom's centre, points, have (0, ±1, 0)).
  int up = 0, down = 0;
  for (const Prim& p : t)
    for (const Vertex& v : p) {
      EXPECT_NEAR(norm(v.n), 1.0, 1e-6);
      up += near(v.p, {0, 0.7875, 0}) && near(v.n, {0, 1, 0});
      down += near(v.p, {0, -0.7875, 0}) && near(v.n, {0, -1, 0});
    }
  EXPECT_GT(up, 0);
  EXPECT_GT(down, 0);
  // freeglut's winding: (a, a + 8, a + 9) goes along u then v, and its normal is ∂v × ∂u, so
  // the triangles turn clockwise seen from where their normals point; but for the slivers (an
  // edge under 1e-3) along the knob's and the bottom's first rows, of points at or about their
  // pole: 2 x 7 x 4 of them.
  int clockwise = 0, slivers = 0;
  for (const Prim& p : t) {
    if (norm(sub(p[1].p, p[0].p)) < 1e-3 || norm(sub(p[2].p, p[1].p)) < 1e-3 ||
        norm(sub(p[0].p, p[2].p)) < 1e-3) {
      ++slivers;
      continue;
    }
    const V3 m = cross(sub(p[1].p, p[0].p), sub(p[2].p, p[0].p));
    clockwise += dot(m, p[0].n) + dot(m, p[1].n) + dot(m, p[2].n) < 0;
  }
  EXPECT_EQ(slivers, 2 * 7 * 4);
  EXPECT_EQ(clockwise + slivers, static_cast<int>(t.size()));
}

TEST(GlutTeapot, BoundingBoxOfTheEvaluatedGrid) {
  namespace ts = illum::g3x::teaset;
  // The grid points of every patch and copy (quarter turns about y: (x, y, z) -> (z, y, -x),
  // (-x, y, -z), (-z, y, x); mirror: z -> -z), by de Casteljau at k/7.
  V3 lo = {1e9, 1e9, 1e9}, hi = {-1e9, -1e9, -1e9};
  auto add = [&](const V3& p) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  };
  for (int i = 0; i < 10; ++i)
    for (int a = 0; a < 8; ++a)
      for (int b = 0; b < 8; ++b) {
        const V3 p = i < 6 ? teapotPoint(ts::kTeapotRound[i], a / 7.0, b / 7.0)
                           : teapotPoint(ts::kTeapotHalf[i - 6], a / 7.0, b / 7.0);
        add(p);
        if (i < 6) {
          add({p[2], p[1], -p[0]});
          add({-p[0], p[1], -p[2]});
          add({-p[2], p[1], p[0]});
        } else {
          add({p[0], p[1], -p[2]});
        }
      }
  // By hand: the knob's top (z = 3.15) and the bottom (z = 0) at y = ±(3.15 - 1.575)/2, the
  // belly's radius 2 at z = ±1 (and x = 1), the handle's back x = -3 at -1.5.
  // (The data are floats: 1e-6.)
  EXPECT_NEAR(lo[1], -0.7875, 1e-6);
  EXPECT_NEAR(hi[1], 0.7875, 1e-6);
  EXPECT_NEAR(lo[2], -1.0, 1e-6);
  EXPECT_NEAR(hi[2], 1.0, 1e-6);
  EXPECT_NEAR(lo[0], -1.5, 1e-6);
  EXPECT_GT(hi[0], 1.65);  // the spout's lip, beyond its tip's corner
  EXPECT_LT(hi[0], 1.7625);
  V3 glo = {1e9, 1e9, 1e9}, ghi = {-1e9, -1e9, -1e9};
  for (const Prim& p : recorded().shapes.at("teapot"))
    for (const Vertex& v : p)
      for (int k = 0; k < 3; ++k)
        glo[k] = std::min(glo[k], v.p[k]), ghi[k] = std::max(ghi[k], v.p[k]);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(glo[k], lo[k], kTol) << k;
    EXPECT_NEAR(ghi[k], hi[k], kTol) << k;
  }
}

TEST(GlutTeapot, WireIsLineStripsAndTheTeacupAndTeaspoonToo) {
  // glutWireTeapot: 10 x 10 points a patch, a line strip down each of its 10 columns, then one
  // along each of its 10 rows: 32 x 20 strips of 9 segments; the first runs from vertex 0 down
  // the rim's first column (v = 0) to u = 1/9.
  const std::vector<Prim>& w = recorded().shapes.at("wireteapot");
  ASSERT_EQ(w.size(), 32u * 20 * 9);
  EXPECT_TRUE(near(w[0][0].p, {0.7, 0.4125, 0})) << str(w[0]);
  EXPECT_TRUE(near(w[0][1].p, teapotPoint(illum::g3x::teaset::kTeapotRound[0], 1 / 9.0, 0)))
      << str(w[0]);
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    if ((i + 1) % 9 == 0) continue;  // the next strip
    EXPECT_TRUE(same(w[i][1], w[i + 1][0])) << "strip break at " << i;
  }
  // The teacup: 6 patches in 4 quadrants and its handle twice (26 patches); the teaspoon: 16
  // patches as they are.
  EXPECT_EQ(recorded().shapes.at("teacup").size(), 26u * 7 * 7 * 2);
  EXPECT_EQ(recorded().shapes.at("wireteacup").size(), 26u * 20 * 9);
  EXPECT_EQ(recorded().shapes.at("teaspoon").size(), 16u * 7 * 7 * 2);
  EXPECT_EQ(recorded().shapes.at("wireteaspoon").size(), 16u * 20 * 9);
  for (const Prim& p : recorded().shapes.at("teacup"))
    for (const Vertex& v : p) EXPECT_NEAR(norm(v.n), 1.0, 1e-6);
}

TEST(GlutFonts, RasterAdvancesAndLineSteps) {
  void* font = GLUT_BITMAP_HELVETICA_18;
  const auto& v = recorded().values;
  const int w = glutBitmapWidth(font, 'W');
  EXPECT_GT(w, 8);
  EXPECT_DOUBLE_EQ(v.at("start.x"), 20.0);
  EXPECT_DOUBLE_EQ(v.at("afterW.x"), 20.0 + w);  // glBitmap's move by the advance
  EXPECT_DOUBLE_EQ(v.at("afterW.y"), 30.0);
  // The glyph in white, left of the next raster position, on the baseline and above.
  EXPECT_GT(v.at("W.lit"), 30.0);
  EXPECT_GE(v.at("W.x0"), 19.0);
  EXPECT_LE(v.at("W.x1"), 20.0 + w);
  EXPECT_GE(v.at("W.y0"), 30.0);
  EXPECT_LE(v.at("W.y1"), 30.0 + 18.0);
  // "ab\ncd": back to x = 20, one line (23 pixels) down, then "cd".
  const unsigned char ab[] = "ab", cd[] = "cd", both[] = "ab\ncd";
  EXPECT_DOUBLE_EQ(v.at("afterString.x"), 20.0 + glutBitmapLength(font, cd));
  EXPECT_DOUBLE_EQ(v.at("afterString.y"), 80.0 - 23.0);
  EXPECT_EQ(glutBitmapLength(font, both),
            std::max(glutBitmapLength(font, ab), glutBitmapLength(font, cd)));
  EXPECT_EQ(glutBitmapLength(font, ab), glutBitmapWidth(font, 'a') + glutBitmapWidth(font, 'b'));
}

TEST(GlutFonts, FreeglutsHeightsAndRanges) {
  EXPECT_EQ(glutBitmapHeight(GLUT_BITMAP_8_BY_13), 14);
  EXPECT_EQ(glutBitmapHeight(GLUT_BITMAP_9_BY_15), 16);
  EXPECT_EQ(glutBitmapHeight(GLUT_BITMAP_TIMES_ROMAN_10), 14);
  EXPECT_EQ(glutBitmapHeight(GLUT_BITMAP_TIMES_ROMAN_24), 29);
  EXPECT_EQ(glutBitmapHeight(GLUT_BITMAP_HELVETICA_10), 14);
  EXPECT_EQ(glutBitmapHeight(GLUT_BITMAP_HELVETICA_12), 16);
  EXPECT_EQ(glutBitmapHeight(GLUT_BITMAP_HELVETICA_18), 23);
  EXPECT_EQ(glutBitmapHeight(nullptr), 0);
  EXPECT_EQ(glutBitmapWidth(GLUT_BITMAP_HELVETICA_12, 0), 0);
  EXPECT_EQ(glutBitmapWidth(GLUT_BITMAP_HELVETICA_12, 256), 0);
  EXPECT_EQ(glutBitmapWidth(GLUT_BITMAP_HELVETICA_12, '\n'), 0);
  EXPECT_GT(glutBitmapWidth(GLUT_BITMAP_TIMES_ROMAN_24, 'M'),
            glutBitmapWidth(GLUT_BITMAP_HELVETICA_10, 'M'));
}

TEST(GlutState, GetAnswersFromTheDrawingArea) {
  g3x_InitWindow(const_cast<char*>("test"), 64, 48);
  EXPECT_EQ(glutGet(GLUT_WINDOW_WIDTH), 64);
  EXPECT_EQ(glutGet(GLUT_WINDOW_HEIGHT), 48);
  EXPECT_EQ(glutGet(GLUT_SCREEN_WIDTH), 64);
  EXPECT_EQ(glutGet(GLUT_SCREEN_HEIGHT), 48);
  EXPECT_EQ(glutGet(GLUT_WINDOW_WIDTH + 100), 0);
  // GLUT_ELAPSED_TIME counts the steady clock's milliseconds since glutInit: it advances, and
  // never faster than the clock. Waited on as a condition (no fixed delay), 10 s at most.
  const auto before = std::chrono::steady_clock::now();
  const int t0 = glutGet(GLUT_ELAPSED_TIME);
  int t1 = t0;
  while (t1 - t0 < 15 && std::chrono::steady_clock::now() - before < std::chrono::seconds(10))
    t1 = glutGet(GLUT_ELAPSED_TIME);
  const double realMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - before).count();
  EXPECT_GE(t0, 0);
  EXPECT_GE(t1 - t0, 15);
  EXPECT_LE(t1 - t0, realMs + 1.0);
  EXPECT_EQ(glutGetWindow(), 1);
  EXPECT_EQ(glutGetModifiers(), 0);
  EXPECT_EQ(GLUT_KEY_F1, 1);
  EXPECT_EQ(GLUT_KEY_INSERT, 108);
  EXPECT_EQ(GLUT_ELAPSED_TIME, 0x02BC);
}
