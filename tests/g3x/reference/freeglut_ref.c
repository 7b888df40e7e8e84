/* The reference of the freeglut cross-check: what libg3x 6d shows for reference/ff_scene.h,
   rebuilt from its documented behaviour on the real freeglut (Debian's libglut), without
   illum: libg3x's start-up GL state (shared/LIBG3X.md §2), its per-frame display
   (g3x_DrawDisplay, §1.1: clear, gluLookAt, lighting on, the light re-sent positional) and its
   g3x_Material mapping (§1.4). Needs an X display (freeglut). Writes the frame as a binary PPM
   (bottom row last) to argv[1] and exits. Build: cc freeglut_ref.c -lglut -lGLU -lGL -lm */
#include <GL/freeglut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct {
  float r, g, b, a;
} G3Xcolor;

/* libg3x 6d's g3x_Material: ambient, diffuse, specular = coefficient times colour, alpha
   `alpha`, shininess 128 shine, front and back. */
static void g3x_Material(G3Xcolor col, float ambi, float diff, float spec, float shine, float alpha) {
  GLfloat c[4] = {ambi * col.r, ambi * col.g, ambi * col.b, alpha};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, c);
  c[0] = diff * col.r, c[1] = diff * col.g, c[2] = diff * col.b;
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, c);
  c[0] = spec * col.r, c[1] = spec * col.g, c[2] = spec * col.b;
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, c);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shine * 128.f);
}

#include "ff_scene.h"

static const char* out = "ref.ppm";

static void display(void) {
  /* libg3x 6d's spherical camera about the origin, up (0, 0, sign cos φ). */
  const double ex = FF_DIST * cos(FF_THETA) * cos(FF_PHI), ey = FF_DIST * sin(FF_THETA) * cos(FF_PHI),
               ez = FF_DIST * sin(FF_PHI);
  const GLfloat light[4] = {FF_LIGHT_X, FF_LIGHT_Y, FF_LIGHT_Z, 1.f};
  static unsigned char rgb[FF_W * FF_H * 3];
  FILE* f;
  int y;
  glViewport(0, 0, FF_W, FF_H);
  glClearColor(0.f, 0.f, 0.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40., (double)FF_W / FF_H, 1., 100.);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(ex, ey, ez, 0., 0., 0., 0., 0., cos(FF_PHI) > 0. ? 1. : -1.);
  glEnable(GL_LIGHTING);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glPushMatrix();
  ff_scene();
  glPopMatrix();
  glFinish();
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, FF_W, FF_H, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  f = fopen(out, "wb");
  if (!f) {
    perror(out);
    exit(1);
  }
  fprintf(f, "P6\n%d %d\n255\n", FF_W, FF_H);
  for (y = FF_H - 1; y >= 0; --y) fwrite(rgb + (size_t)y * FF_W * 3, 1, FF_W * 3, f);
  fclose(f);
  exit(0);
}

int main(int argc, char** argv) {
  const GLfloat white[4] = {1.f, 1.f, 1.f, 0.f};
  if (argc > 1) out = argv[1];
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(FF_W, FF_H);
  glutInitWindowPosition(0, 0);
  glutCreateWindow("freeglut reference");
  /* libg3x's g3x_MainStart: LIGHT0, depth test, NORMALIZE, white light, white material of
     shininess 0; no glLightModel (OpenGL's defaults). */
  glClearColor(0.f, 0.f, 0.f, 0.f);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  glLightfv(GL_LIGHT0, GL_AMBIENT, white);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, white);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
