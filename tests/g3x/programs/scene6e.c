/* libg3x 6e style: the 3-argument spherical camera, controls, a key action, an animation,
   lines drawn with the light off, the matrix stack and several GLUT shapes. */
#include <g3x.h>

static double ambi = 0.2, diff = 0.6, spec = 0.4, shine = 0.5;
static int slices = 48;
static bool show_normal = true;
static double angle = 0.;

static void toggle(void) { show_normal = !show_normal; }

static void init(void) {
  g3x_SetPerspective(40., 100., 1.);
  g3x_SetCameraSpheric(0.3 * PI, 0.2 * PI, 7.);
  g3x_SetLightPosition(4., 2., 6.);
}

static void ctrl(void) {
  g3x_CreateScrollv_d("ambi", &ambi, 0., 1., 1., "ambient coefficient");
  g3x_CreateScrollv_d("diff", &diff, 0., 1., 1., "diffuse coefficient");
  g3x_CreateScrollv_i("slices", &slices, 3, 100, 1., "sphere slices");
  g3x_CreateSwitch("normal", &show_normal, "draw the normal");
  g3x_SetKeyAction('n', toggle, "normal on/off");
}

static void anim(void) { angle += 10.; }

static void draw(void) {
  g3x_Material(G3Xb, ambi, diff, spec, shine, 0.);
  glPushMatrix();
  glTranslated(-1.2, 0., 0.);
  glutSolidSphere(1., slices, slices / 2);
  glPopMatrix();
  g3x_Material(G3Xya, ambi, diff, spec, shine, 0.);
  glPushMatrix();
  glTranslated(1.3, 0., -0.5);
  glRotated(angle, 0., 0., 1.);
  glutSolidTorus(0.25, 0.7, 24, 48);
  glPopMatrix();
  g3x_Material(G3Xgb, ambi, diff, spec, shine, 0.);
  glPushMatrix();
  glTranslated(0., 1.6, -1.);
  glutSolidCube(0.8);
  glPopMatrix();
  g3x_Print(10, 12, G3Xw, 'l', "angle %.0f", angle);
  if (show_normal) {
    glDisable(GL_LIGHTING);
    glColor3f(1., 1., 1.);
    glBegin(GL_LINES);
    glVertex3d(-1.2, 0., 1.);
    glVertex3d(-1.2, 0., 2.);
    glEnd();
    glEnable(GL_LIGHTING);
  }
}

int main(int argc, char** argv) {
  (void)argc;
  g3x_InitWindow(*argv, 480, 360);
  g3x_SetInitFunction(init);
  g3x_SetCtrlFunction(ctrl);
  g3x_SetDrawFunction(draw);
  g3x_SetAnimFunction(anim);
  return g3x_MainStart();
}
