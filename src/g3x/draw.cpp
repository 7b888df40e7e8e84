// libg3x's arrows and axes, in OpenGL 1.x calls (the program's compatibility context;
// fixed-function lighting or the course model). The GLUT shapes, freeglut's own geometry, are
// in glut_shapes.cpp and teapot.cpp.

#include <epoxy/gl.h>
// GLU after epoxy.
#include <GL/glu.h>

#include <cmath>

#include "state.h"

extern "C" {

// libg3x 6d/6e's arrow along +z: an uncapped GLU cylinder of radius r and length 0.8h (8
// slices, 1 stack), then GLUT's cone of radius 4r and height 0.2h (4 slices, 1 stack), with
// g3x_Material(col, .2, .8, 0, 0, 0), filled whatever the polygon mode.
void g3x_Arrow(double r, double h, G3Xcolor col) {
  GLUquadric*& quadric = illum::g3x::state().arrows.arrow;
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
  if (illum::g3x::compat6d()) {
    // 6d's own arrow: ambient (.1, .4, 0, 1), the colour as diffuse with alpha 1, a GLU
    // cylinder of 8 x 2 and a GLUT cone of 10 slices. 6d also calls glMaterialf(GL_SPECULAR, 0),
    // which the GL spec rejects and Mesa reads as a 4-vector past its one argument (stack
    // contents): its specular is unpredictable; here the previous specular stays.
    GLUquadric*& quadric = illum::g3x::state().arrows.arrow6d;
    if (!quadric) quadric = gluNewQuadric();
    GLint modes[2] = {GL_FILL, GL_FILL};
    glGetIntegerv(GL_POLYGON_MODE, modes);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    const GLfloat ambient[4] = {0.1f, 0.4f, 0.0f, 1.0f}, diffuse[4] = {col.r, col.g, col.b, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    gluQuadricDrawStyle(quadric, GLU_FILL);
    gluCylinder(quadric, r, r, 0.8 * h, 8, 2);
    glTranslatef(0.f, 0.f, static_cast<GLfloat>(0.8 * h));
    glutSolidCone(4.0 * r, 0.2 * h, 10, 1);
    glPolygonMode(GL_FRONT, static_cast<GLenum>(modes[0]));
    glPolygonMode(GL_BACK, static_cast<GLenum>(modes[1]));
  } else {
    g3x_Arrow(r, h, col);
  }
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
