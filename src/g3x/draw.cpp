// The GLUT shapes without a GLUT window, and libg3x's arrows and axes, in OpenGL 1.x calls
// (the program's compatibility context; fixed-function lighting or the course model).

#include <epoxy/gl.h>

#include <cmath>

#include "state.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

// A parametric grid of nu x nv quads, two triangles each, with per-vertex normals:
// f(u, v, p, n) for u, v in [0,1]; counter-clockwise when n = ∂p/∂u × ∂p/∂v.
template <class F>
void grid(int nu, int nv, F f) {
  glBegin(GL_TRIANGLES);
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      double p[4][3], n[4][3];
      const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
      for (int k = 0; k < 4; ++k) f(double(i + di[k]) / nu, double(j + dj[k]) / nv, p[k], n[k]);
      for (int k : {0, 1, 2, 0, 2, 3}) {
        glNormal3dv(n[k]);
        glVertex3dv(p[k]);
      }
    }
  glEnd();
}

void disc(double r, double z, bool up, int slices) {
  const double s = up ? 1.0 : -1.0;
  glBegin(GL_TRIANGLE_FAN);
  glNormal3d(0, 0, s);
  glVertex3d(0, 0, z);
  for (int i = 0; i <= slices; ++i) {
    const double a = s * 2 * kPi * i / slices;
    glVertex3d(r * std::cos(a), r * std::sin(a), z);
  }
  glEnd();
}

template <class F>
void wire(F solid) {
  glPushAttrib(GL_POLYGON_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  solid();
  glPopAttrib();
}

}  // namespace

extern "C" {

void glutSolidSphere(double radius, int slices, int stacks) {
  if (slices < 3 || stacks < 2) return;
  // The layout of illum::makeSphere: θ = 2πu, φ = −π/2 + πv.
  grid(slices, stacks, [radius](double u, double v, double* p, double* n) {
    const double t = 2 * kPi * u, f = -0.5 * kPi + kPi * v;
    n[0] = std::cos(t) * std::cos(f);
    n[1] = std::sin(t) * std::cos(f);
    n[2] = std::sin(f);
    for (int k = 0; k < 3; ++k) p[k] = radius * n[k];
  });
}
void glutWireSphere(double radius, int slices, int stacks) { wire([&] { glutSolidSphere(radius, slices, stacks); }); }

void glutSolidCube(double size) {
  const double h = 0.5 * size;
  const double faces[6][3][3] = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                 {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                                 {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}}};
  glBegin(GL_QUADS);
  for (const auto& f : faces) {
    glNormal3dv(f[0]);
    const double c[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& q : c)
      glVertex3d(h * (f[0][0] + q[0] * f[1][0] + q[1] * f[2][0]), h * (f[0][1] + q[0] * f[1][1] + q[1] * f[2][1]),
                 h * (f[0][2] + q[0] * f[1][2] + q[1] * f[2][2]));
  }
  glEnd();
}
void glutWireCube(double size) { wire([&] { glutSolidCube(size); }); }

void glutSolidCone(double base, double height, int slices, int stacks) {
  if (slices < 3 || stacks < 1) return;
  const double len = std::sqrt(base * base + height * height);
  grid(slices, stacks, [&](double u, double v, double* p, double* n) {
    const double a = 2 * kPi * u, r = base * (1 - v);
    p[0] = r * std::cos(a);
    p[1] = r * std::sin(a);
    p[2] = height * v;
    n[0] = height / len * std::cos(a);
    n[1] = height / len * std::sin(a);
    n[2] = base / len;
  });
  disc(base, 0.0, false, slices);
}
void glutWireCone(double base, double height, int slices, int stacks) {
  wire([&] { glutSolidCone(base, height, slices, stacks); });
}

void glutSolidTorus(double innerRadius, double outerRadius, int sides, int rings) {
  if (sides < 3 || rings < 3) return;
  grid(rings, sides, [&](double u, double v, double* p, double* n) {
    const double a = 2 * kPi * u, b = 2 * kPi * v;
    n[0] = std::cos(b) * std::cos(a);
    n[1] = std::cos(b) * std::sin(a);
    n[2] = std::sin(b);
    p[0] = outerRadius * std::cos(a) + innerRadius * n[0];
    p[1] = outerRadius * std::sin(a) + innerRadius * n[1];
    p[2] = innerRadius * n[2];
  });
}
void glutWireTorus(double innerRadius, double outerRadius, int sides, int rings) {
  wire([&] { glutSolidTorus(innerRadius, outerRadius, sides, rings); });
}

void glutSolidCylinder(double radius, double height, int slices, int stacks) {
  if (slices < 3 || stacks < 1) return;
  grid(slices, stacks, [&](double u, double v, double* p, double* n) {
    const double a = 2 * kPi * u;
    n[0] = std::cos(a);
    n[1] = std::sin(a);
    n[2] = 0;
    p[0] = radius * n[0];
    p[1] = radius * n[1];
    p[2] = height * v;
  });
  disc(radius, height, true, slices);
  disc(radius, 0.0, false, slices);
}
void glutWireCylinder(double radius, double height, int slices, int stacks) {
  wire([&] { glutSolidCylinder(radius, height, slices, stacks); });
}

void g3x_Arrow(double r, double h, G3Xcolor col) {
  g3x_Material(col, 0.2f, 0.8f, 0.0f, 0.0f, 0.0f);
  glutSolidCylinder(r, 0.8 * h, 12, 1);
  glPushMatrix();
  glTranslated(0, 0, 0.8 * h);
  glutSolidCone(4 * r, 0.2 * h, 12, 1);
  glPopMatrix();
}

void g3x_ArrowVect(G3Xpoint O, G3Xvector V, double r, double h, G3Xcolor col) {
  const double len = std::sqrt(V.x * V.x + V.y * V.y + V.z * V.z);
  if (len <= 0) return;
  glPushMatrix();
  glTranslated(O.x, O.y, O.z);
  // Rotate +z onto V: about z × V by the angle between them.
  const double c = V.z / len;
  const double ax = -V.y, ay = V.x;
  if (std::sqrt(ax * ax + ay * ay) > 1e-12) glRotated(std::acos(c) * 180.0 / kPi, ax, ay, 0.0);
  else if (c < 0) glRotated(180.0, 1, 0, 0);
  g3x_Arrow(r, h, col);
  glPopMatrix();
}

void g3x_Repere(void) {
  const G3Xpoint t = *illum::g3x::state().cam.tar;
  g3x_ArrowVect(t, G3Xvector{1, 0, 0}, 0.025, 1.0, G3Xcolor{1.f, .2f, .2f, .5f});
  g3x_ArrowVect(t, G3Xvector{0, 1, 0}, 0.025, 1.0, G3Xcolor{.2f, 1.f, .2f, .5f});
  g3x_ArrowVect(t, G3Xvector{0, 0, 1}, 0.025, 1.0, G3Xcolor{.3f, .3f, 1.f, .5f});
}

}  // extern "C"
