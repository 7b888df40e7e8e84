/* A course's libg3x program, unchanged, on illum's libg3x layer: a sphere, a torus and a cube
   with g3x_Material, scrollbars for the coefficients, the normal drawn with the light off.
   Build: cc 14_libg3x_program.c $(pkg-config --cflags --libs g3x)   (PKG_CONFIG_PATH=build)
   Run:   ./a.out, or headless: G3X_SNAPSHOT=out.png ./a.out, or G3X_MODEL=course ./a.out */
#include <g3x.h>

static double ambi = 0.2, diff = 0.6, spec = 0.6, shine = 0.6;

static void init(void) {
  g3x_SetPerspective(40., 100., 1.);
  g3x_SetCameraSpheric(0.25 * PI, 0.2 * PI, 7., (G3Xpoint){0., 0., 0.});
  g3x_SetLightPosition(5., 3., 6.);
}

static void ctrl(void) {
  g3x_CreateScrollv_d("ambi", &ambi, 0., 1., 1., "ambient coefficient");
  g3x_CreateScrollv_d("diff", &diff, 0., 1., 1., "diffuse coefficient");
  g3x_CreateScrollv_d("spec", &spec, 0., 1., 1., "specular coefficient");
  g3x_CreateScrollv_d("shine", &shine, 0., 1., 1., "shininess");
}

static void draw(void) {
  g3x_Material(G3Xr, ambi, diff, spec, shine, 0.);
  glutSolidSphere(1., 40, 20);
  g3x_Material(G3Xya, ambi, diff, spec, shine, 0.);
  glPushMatrix();
  glTranslated(0., 2.4, 0.);
  glutSolidTorus(0.3, 0.8, 24, 48);
  glPopMatrix();
  g3x_Material(G3Xc, ambi, diff, spec, shine, 0.);
  glPushMatrix();
  glTranslated(2.2, -0.5, -0.3);
  glRotated(30., 0., 0., 1.);
  glutSolidCube(1.2);
  glPopMatrix();
  glDisable(GL_LIGHTING); /* switch the light off, draw the line, switch it back on */
  glColor3f(1., 1., 1.);
  glBegin(GL_LINES);
  glVertex3d(0.958, 0., 0.287); /* the normal at a point of the sphere */
  glVertex3d(1.916, 0., 0.575);
  glEnd();
  glEnable(GL_LIGHTING);
}

int main(int argc, char** argv) {
  (void)argc;
  g3x_InitWindow(*argv, 480, 360);
  g3x_SetInitFunction(init);
  g3x_SetCtrlFunction(ctrl);
  g3x_SetDrawFunction(draw);
  return g3x_MainStart();
}
