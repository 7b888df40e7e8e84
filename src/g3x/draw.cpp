// GLUT's teapot without a GLUT window, and libg3x's arrows and axes, in OpenGL 1.x calls
// (the program's compatibility context; fixed-function lighting or the course model). The
// other GLUT shapes, freeglut's own geometry, are in glut_shapes.cpp.

#include <epoxy/gl.h>
// GLU after epoxy.
#include <GL/glu.h>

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

template <class F>
void wire(F solid) {
  glPushAttrib(GL_POLYGON_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  solid();
  glPopAttrib();
}

struct P2 {
  double r, z;
};

P2 bezier(const P2* c, double t) {
  const double u = 1 - t, a = u * u * u, b = 3 * u * u * t, d = 3 * u * t * t, e = t * t * t;
  return {a * c[0].r + b * c[1].r + d * c[2].r + e * c[3].r, a * c[0].z + b * c[1].z + d * c[2].z + e * c[3].z};
}

P2 bezierTangent(const P2* c, double t) {
  const double u = 1 - t;
  return {3 * (u * u * (c[1].r - c[0].r) + 2 * u * t * (c[2].r - c[1].r) + t * t * (c[3].r - c[2].r)),
          3 * (u * u * (c[1].z - c[0].z) + 2 * u * t * (c[2].z - c[1].z) + t * t * (c[3].z - c[2].z))};
}

// A surface of revolution about z of a cubic Bézier profile (r(t), z(t)).
void revolve(const P2* c, int steps, int slices) {
  grid(slices, steps, [c](double u, double v, double* p, double* n) {
    const double a = 2 * kPi * u;
    const P2 q = bezier(c, 1 - v), t = bezierTangent(c, 1 - v);
    // Outward normal of the profile traversed from t = 0 to 1 is (−dz, dr); v runs backwards.
    double nr = -t.z, nz = t.r;
    const double l = std::sqrt(nr * nr + nz * nz);
    if (l > 0) nr /= l, nz /= l;
    p[0] = q.r * std::cos(a);
    p[1] = q.r * std::sin(a);
    p[2] = q.z;
    n[0] = nr * std::cos(a);
    n[1] = nr * std::sin(a);
    n[2] = nz;
  });
}

// A tube along a cubic Bézier centreline in the xz plane, elliptical section of half-widths
// wy (along y) and wn (in the plane), each interpolated from start to end.
void tube(const P2* c, double wy0, double wy1, double wn0, double wn1, int steps, int sides) {
  grid(sides, steps, [=](double u, double v, double* p, double* n) {
    const P2 q = bezier(c, v), t = bezierTangent(c, v);
    const double l = std::sqrt(t.r * t.r + t.z * t.z);
    const double tx = l > 0 ? t.r / l : 1, tz = l > 0 ? t.z / l : 0;
    const double nx = -tz, nz = tx;  // in-plane normal of the centreline
    const double a = 2 * kPi * u, wy = wy0 + (wy1 - wy0) * v, wn = wn0 + (wn1 - wn0) * v;
    const double cy = std::cos(a), cn = std::sin(a);
    p[0] = q.r + wn * cn * nx;
    p[1] = wy * cy;
    p[2] = q.z + wn * cn * nz;
    // Normal of the ellipse (cos a / wy, sin a / wn) in (y, n), renormalised.
    double ny = cy / wy, nn = cn / wn;
    const double ln = std::sqrt(ny * ny + nn * nn);
    ny /= ln;
    nn /= ln;
    n[0] = nn * nx;
    n[1] = ny;
    n[2] = nn * nz;
  });
}

// A teapot after the Utah teapot: its rotational parts (lid, rim, body, bottom) from the
// classic profile curves, the handle and the spout as swept tubes of similar shape — an
// approximation of GLUT's teapot, not its patches (docs/g3x.md).
void teapot(double size) {
  static const P2 lid[2][4] = {{{0, 3.15}, {0.8, 3.15}, {0, 2.85}, {0.2, 2.7}},
                               {{0.2, 2.7}, {0.4, 2.55}, {1.3, 2.55}, {1.3, 2.4}}};
  static const P2 body[4][4] = {{{1.4, 2.4}, {1.3375, 2.53125}, {1.4375, 2.53125}, {1.5, 2.4}},
                                {{1.5, 2.4}, {1.75, 1.875}, {2.0, 1.35}, {2.0, 0.9}},
                                {{2.0, 0.9}, {2.0, 0.45}, {1.5, 0.225}, {1.5, 0.15}},
                                {{1.5, 0.15}, {1.5, 0.075}, {0.75, 0.0}, {0.0, 0.0}}};
  static const P2 handle[2][4] = {{{-1.6, 2.025}, {-2.3, 2.025}, {-2.7, 2.025}, {-2.7, 1.8}},
                                  {{-2.7, 1.8}, {-2.7, 1.575}, {-2.5, 1.125}, {-2.0, 0.9}}};
  static const P2 spout[2][4] = {{{1.7, 0.9}, {2.6, 1.1}, {2.3, 1.95}, {2.7, 2.25}},
                                 {{2.7, 2.25}, {2.8, 2.325}, {2.9, 2.4}, {3.0, 2.4}}};
  glPushMatrix();
  // GLUT's placement: Y up, half size, the teapot's middle at the origin.
  glRotated(270.0, 1.0, 0.0, 0.0);
  glScaled(0.5 * size, 0.5 * size, 0.5 * size);
  glTranslated(0.0, 0.0, -1.5);
  for (const auto& c : lid) revolve(c, 8, 32);
  for (const auto& c : body) revolve(c, 10, 32);
  tube(handle[0], 0.3, 0.3, 0.1, 0.1, 8, 12);
  tube(handle[1], 0.3, 0.25, 0.1, 0.09, 8, 12);
  tube(spout[0], 0.5, 0.22, 0.45, 0.2, 10, 16);
  tube(spout[1], 0.22, 0.25, 0.2, 0.2, 4, 16);
  glPopMatrix();
}

}  // namespace

extern "C" {

void glutSolidTeapot(double size) { teapot(size); }
void glutWireTeapot(double size) { wire([&] { teapot(size); }); }

// libg3x 6d/6e's arrow along +z: an uncapped GLU cylinder of radius r and length 0.8h (8
// slices, 1 stack), then GLUT's cone of radius 4r and height 0.2h (4 slices, 1 stack), with
// g3x_Material(col, .2, .8, 0, 0, 0), filled whatever the polygon mode.
void g3x_Arrow(double r, double h, G3Xcolor col) {
  static GLUquadric* quadric = nullptr;
  if (!quadric) quadric = gluNewQuadric();
  GLint modes[2] = {GL_FILL, GL_FILL};
  glGetIntegerv(GL_POLYGON_MODE, modes);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glPushMatrix();
  g3x_Material(col, 0.2f, 0.8f, 0.0f, 0.0f, 0.0f);
  gluQuadricDrawStyle(quadric, GLU_FILL);
  gluCylinder(quadric, r, r, 0.8 * h, 8, 1);
  glTranslatef(0.f, 0.f, static_cast<GLfloat>(0.8 * h));
  glutSolidCone(4.0 * r, 0.2 * h, 4, 1);
  glPopMatrix();
  glPolygonMode(GL_FRONT, static_cast<GLenum>(modes[0]));
  glPolygonMode(GL_BACK, static_cast<GLenum>(modes[1]));
}

// libg3x 6e's arrow from O along V (its length is h, not |V|): +z turned onto V by φ =
// acos(Vz/|V|) about y, then θ about z, θ = ±acos(Vx / (|V| sin φ)) with the sign of Vy.
void g3x_ArrowVect(G3Xpoint O, G3Xvector V, double r, double h, G3Xcolor col) {
  const double l = std::sqrt(V.x * V.x + V.y * V.y + V.z * V.z);
  if (!(l > 0)) return;
  const double phi = std::acos(V.z / l), sinphi = std::sin(phi);
  double theta = 0.0;
  if (!G3Xiszero(sinphi)) {
    const double c = V.x / (l * sinphi);
    theta = (V.y > 0 ? 1.0 : -1.0) * std::acos(c < -1 ? -1 : c > 1 ? 1 : c);
  }
  glPushMatrix();
  glTranslatef(static_cast<GLfloat>(O.x), static_cast<GLfloat>(O.y), static_cast<GLfloat>(O.z));
  glRotated(RadToDeg * theta, 0., 0., 1.);
  glRotated(RadToDeg * phi, 0., 1., 0.);
  g3x_Arrow(r, h, col);
  glPopMatrix();
}

// 6e's axes at the camera's target: z, then y (−90° about x), then x (+90° about y), each
// g3x_Arrow(0.025, 1).
void g3x_Repere(void) {
  const G3Xpoint t = *illum::g3x::state().cam.tar;
  g3x_glEnable(GL_LIGHTING);
  glPushMatrix();
  glTranslated(t.x, t.y, t.z);
  g3x_Arrow(0.025, 1.0, G3Xcolor{.3f, .3f, 1.f, .5f});
  glPushMatrix();
  glRotatef(-90.f, 1.f, 0.f, 0.f);
  g3x_Arrow(0.025, 1.0, G3Xcolor{.2f, 1.f, .2f, .5f});
  glPopMatrix();
  glPushMatrix();
  glRotatef(90.f, 0.f, 1.f, 0.f);
  g3x_Arrow(0.025, 1.0, G3Xcolor{1.f, .2f, .2f, .5f});
  glPopMatrix();
  glPopMatrix();
}

}  // extern "C"
