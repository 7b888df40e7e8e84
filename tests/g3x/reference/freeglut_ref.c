/* The reference of the freeglut cross-check: what libg3x 6d shows for reference/ff_scene.h,
   rebuilt from its documented behaviour on the real freeglut (Debian's libglut), without
   illum: libg3x's start-up GL state (docs/libg3x.md §2), its per-frame display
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
static void g3x_Material(G3Xcolor col, float ambi, float diff, float spec, float shine,
                         float alpha) {
  GLfloat c[4] = {ambi * col.r, ambi * col.g, ambi * col.b, alpha};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, c);
  c[0] = diff * col.r, c[1] = diff * col.g, c[2] = diff * col.b;
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, c);
  c[0] = spec * col.r, c[1] = spec * col.g, c[2] = spec * col.b;
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, c);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shine * 128.f);
}

/* The scene: reference/ff_scene.h, or another given with -DFF_SCENE_H='"ff_scene2.h"'. A
   scene may define FF_EYE/FF_TARGET/FF_UP (the camera), FF_LIGHT (the light's position),
   FF_LIGHT_AMBIENT/DIFFUSE/SPECULAR and FF_BKG; by default the camera is 6d's spherical one
   about the origin and the light is white. */
#ifndef FF_SCENE_H
#define FF_SCENE_H "ff_scene.h"
#endif
#include FF_SCENE_H

#ifndef FF_EYE
#define FF_EYE                                                                  \
  {                                                                             \
    FF_DIST *cos(FF_THETA) * cos(FF_PHI), FF_DIST *sin(FF_THETA) * cos(FF_PHI), \
        FF_DIST *sin(FF_PHI)                                                    \
  }
#define FF_TARGET \
  { 0., 0., 0. }
#define FF_UP \
  { 0., 0., cos(FF_PHI) > 0. ? 1. : -1. }
#endif
#ifndef FF_LIGHT
#define FF_LIGHT \
  { FF_LIGHT_X, FF_LIGHT_Y, FF_LIGHT_Z }
#endif
#ifndef FF_LIGHT_AMBIENT
#define FF_LIGHT_AMBIENT \
  { 1.f, 1.f, 1.f, 0.f }
#define FF_LIGHT_DIFFUSE \
  { 1.f, 1.f, 1.f, 0.f }
#define FF_LIGHT_SPECULAR \
  { 1.f, 1.f, 1.f, 0.f }
#endif
#ifndef FF_BKG
#define FF_BKG 0.f
#endif
#ifndef FF_FOVY
#define FF_FOVY 40.
#define FF_ZNEAR 1.
#define FF_ZFAR 100.
#endif

static const char* out = "ref.ppm";

static void display(void) {
  const double eye[3] = FF_EYE, target[3] = FF_TARGET, up[3] = FF_UP, l[3] = FF_LIGHT;
  const GLfloat light[4] = {(GLfloat)l[0], (GLfloat)l[1], (GLfloat)l[2], 1.f};
  static unsigned char rgb[FF_W * FF_H * 3];
  FILE* f;
  int y;
  glViewport(0, 0, FF_W, FF_H);
  glClearColor(FF_BKG, FF_BKG, FF_BKG, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(FF_FOVY, (GLfloat)FF_W / (GLfloat)FF_H, FF_ZNEAR, FF_ZFAR); /* libg3x's reshape */
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(eye[0], eye[1], eye[2], target[0], target[1], target[2], up[0], up[1], up[2]);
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
  const GLfloat la[4] = FF_LIGHT_AMBIENT, ld[4] = FF_LIGHT_DIFFUSE, ls[4] = FF_LIGHT_SPECULAR;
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
  glLightfv(GL_LIGHT0, GL_AMBIENT, la);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, ld);
  glLightfv(GL_LIGHT0, GL_SPECULAR, ls);
  /* the initial material is the light's colours (libg3x passes &spot.ambi, ...) */
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, la);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, ld);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ls);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.f);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
