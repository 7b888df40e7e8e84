/* The scene of the freeglut cross-check (tests/cli/g3x_freeglut.sh), shared by a libg3x
   program (programs/ffscene.c, built on illum's libg3x.so) and by the reference
   (reference/freeglut_ref.c: real freeglut + libg3x's GL state written out by hand, from
   docs/libg3x.md §1.4 and §2). Only OpenGL 1.x, GLUT shapes and g3x_Material, with
   colours as literals, so that the reference needs no g3x header. */
#define FF_W 480
#define FF_H 360
/* The camera (6d's four-argument g3x_SetCameraSpheric: about the origin), the projection
   (g3x_SetPerspective(40, 100, 1)) and the light (g3x_SetLightPosition). */
#define FF_THETA (0.3 * 3.14159265358979323846)
#define FF_PHI (0.2 * 3.14159265358979323846)
#define FF_DIST 9.0
#define FF_LIGHT_X 6.0
#define FF_LIGHT_Y 2.0
#define FF_LIGHT_Z 8.0

static void ff_scene(void) {
  const G3Xcolor red = {1.f, 0.f, 0.f, 1.f}, gold = {1.f, .75f, .2f, 1.f},
                 blue = {.2f, .4f, 1.f, 1.f}, green = {.2f, .9f, .3f, 1.f},
                 grey = {.8f, .8f, .8f, 1.f}, copper = {.85f, .45f, .25f, 1.f};
  g3x_Material(red, 0.2f, 0.6f, 0.9f, 0.4f, 1.f);
  glPushMatrix();
  glTranslated(-1.4, -0.6, 0.);
  glutSolidSphere(1., 40, 20);
  glPopMatrix();

  g3x_Material(gold, 0.15f, 0.7f, 0.6f, 0.8f, 1.f);
  glPushMatrix();
  glTranslated(1.5, -0.8, 0.2);
  glRotated(35., 1., 0., 0.);
  glutSolidTorus(0.3, 0.8, 24, 48);
  glPopMatrix();

  g3x_Material(blue, 0.3f, 0.5f, 0.4f, 0.2f, 1.f);
  glPushMatrix();
  glTranslated(0.2, 1.8, -0.3);
  glRotated(30., 0., 0., 1.);
  glutSolidCube(1.1);
  glPopMatrix();

  g3x_Material(green, 0.2f, 0.7f, 0.5f, 0.6f, 1.f);
  glPushMatrix();
  glTranslated(-0.3, -2.4, -0.8);
  glScaled(1., 1., 1.5);
  glutSolidCone(0.7, 1.4, 32, 8);
  glPopMatrix();

  /* GLUT's teapot (Y up) stood on its bottom in libg3x's Z-up world. */
  g3x_Material(copper, 0.2f, 0.7f, 0.7f, 0.5f, 1.f);
  glPushMatrix();
  glTranslated(1.8, 1.6, 0.6);
  glRotated(90., 1., 0., 0.);
  glutSolidTeapot(0.7);
  glPopMatrix();

  /* A lit polygon with its own normals, as the course's parametric shapes are drawn. */
  g3x_Material(grey, 0.25f, 0.6f, 0.3f, 0.3f, 1.f);
  glBegin(GL_QUADS);
  glNormal3d(0., 0., 1.);
  glVertex3d(-3., -3., -1.2);
  glVertex3d(3., -3., -1.2);
  glVertex3d(3., 3., -1.2);
  glVertex3d(-3., 3., -1.2);
  glEnd();

  /* Lines with the light off. */
  glDisable(GL_LIGHTING);
  glColor3f(1.f, 1.f, 0.f);
  glBegin(GL_LINES);
  glVertex3d(-1.4, -0.6, 1.);
  glVertex3d(-1.4, -0.6, 2.2);
  glEnd();
  glEnable(GL_LIGHTING);
}
