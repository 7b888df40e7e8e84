/* The libg3x demo's idiom: a teapot drawn with culling switched off around it. */
#include <g3x.h>

static void init(void) {
  g3x_SetPerspective(40., 100., 1.);
  g3x_SetCameraSpheric(0.3 * PI, 0.15 * PI, 5., (G3Xpoint){0., 0., 0.});
  g3x_SetLightPosition(4., 3., 5.);
}

static void draw(void) {
  g3x_Material(G3Xo, 0.2, 0.6, 0.8, 0.7, 0.);
  glDisable(GL_CULL_FACE);
  glPushMatrix();
  glRotated(90., 1., 0., 0.); /* GLUT's teapot is Y-up; libg3x's world is Z-up */
  glutSolidTeapot(1.);
  glPopMatrix();
  glEnable(GL_CULL_FACE);
}

int main(int argc, char** argv) {
  (void)argc;
  g3x_InitWindow(*argv, 400, 300);
  g3x_SetInitFunction(init);
  g3x_SetDrawFunction(draw);
  return g3x_MainStart();
}
