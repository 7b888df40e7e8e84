/* A course-style program that calls GLUT itself: freeglut's shapes placed with the matrix
   stack, each in a pure colour of its own (so a pixel tells which shape covers it), and two
   lines of bitmap text in an orthographic projection. tests/cli/g3x_glut.sh checks the
   picture against the camera's closed forms and reads the values printed at start-up. */
#include <GL/glut.h>
#include <g3x.h>

#define W 480
#define H 360

static const unsigned char text[] = "glut shapes\nline 2";

static void init(void) {
  G3Xpoint pos = {0., -12., 3.}, tar = {0., 0., 0.75};
  g3x_SetPerspective(30., 100., 1.);
  g3x_SetCameraCartesian(pos, tar);
  g3x_SetLightPosition(-4., -10., 8.);
  printf("length %d height %d char %d window %d %d screen %d %d win %d mods %d elapsed %d\n",
         glutBitmapLength(GLUT_BITMAP_HELVETICA_18, text),
         glutBitmapHeight(GLUT_BITMAP_HELVETICA_18), glutBitmapWidth(GLUT_BITMAP_HELVETICA_18, 'g'),
         glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT), glutGet(GLUT_SCREEN_WIDTH),
         glutGet(GLUT_SCREEN_HEIGHT), glutGetWindow(), glutGetModifiers(),
         glutGet(GLUT_ELAPSED_TIME));
  fflush(stdout);
}

static void shape(G3Xcolor col, double x, double y, double z) {
  g3x_Material(col, 0.2f, 0.6f, 0.4f, 0.5f, 1.f);
  glPushMatrix();
  glTranslatef((GLfloat)x, (GLfloat)y, (GLfloat)z);
}

static void draw(void) {
  shape(G3Xr, -2.4, 0., -1.);
  glutSolidSphere(0.8, 48, 24);
  glPopMatrix();
  shape(G3Xg, 0., 0., -1.);
  glutSolidCube(1.2);
  glPopMatrix();
  shape(G3Xb, 2.4, 0., -1.7); /* base at z = -1.7, apex at z = -0.3 */
  glutSolidCone(0.7, 1.4, 24, 3);
  glPopMatrix();
  shape(G3Xy, -2.4, 0., 0.9);
  glRotatef(90.f, 1.f, 0.f, 0.f); /* the ring faces the camera */
  glutSolidTorus(0.2, 0.6, 16, 32);
  glPopMatrix();
  shape(G3Xm, 0., 0., 0.4); /* from z = 0.4 to 1.4 */
  glutSolidCylinder(0.4, 1.0, 20, 2);
  glPopMatrix();
  shape(G3Xc, 2.4, 0., 0.9);
  glScalef(0.45f, 0.45f, 0.45f);
  glutSolidDodecahedron();
  glPopMatrix();
  shape(G3Xw, 0., 0., 2.6);
  glScalef(0.6f, 0.6f, 0.6f);
  glutSolidIcosahedron();
  glPopMatrix();

  /* Text in window pixels, orange, unlit. */
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  gluOrtho2D(0., W, 0., H);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glDisable(GL_LIGHTING);
  glColor3f(1.f, 0.5f, 0.f);
  glRasterPos2i(10, H - 24);
  glutBitmapString(GLUT_BITMAP_HELVETICA_18, text);
  glEnable(GL_LIGHTING);
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  g3x_InitWindow(*argv, W, H);
  g3x_SetInitFunction(init);
  g3x_SetDrawFunction(draw);
  return g3x_MainStart();
}
