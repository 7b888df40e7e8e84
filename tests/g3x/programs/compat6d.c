/* G3X_COMPAT=6d: libg3x 6d's quirks reproduced, or not (tests/cli/g3x.sh runs this twice).
   Prints where the calls put the camera and the light, and what GL_LIGHT0 holds in draw(). */
#include <g3x.h>

static void init(void) {
  G3Xcamera* c;
  G3Xlight* l;
  printf("light-after-main %.4f %.4f %.4f\n", g3x_GetLight()->pos.x, g3x_GetLight()->pos.y,
         g3x_GetLight()->pos.z);
  g3x_SetCameraCartesian((G3Xpoint){5., 2., 3.}, (G3Xpoint){0., 0., 0.});
  c = g3x_GetCamera();
  printf("camera-cartesian %.4f %.4f %.4f\n", c->pos->x, c->pos->y, c->pos->z);
  g3x_SetCameraTheta(1.0);
  printf("camera-theta %.4f %.4f %.4f\n", c->pos->x, c->pos->y, c->pos->z);
  g3x_SetLightCartesian((G3Xpoint){1., 5., 4.});
  l = g3x_GetLight();
  printf("light-cartesian %.4f %.4f %.4f\n", l->pos.x, l->pos.y, l->pos.z);
  g3x_SetLightAmbient(0.25, 0.5, 0.75); /* in init(): 6d never sends it to GL */
}

static void draw(void) {
  GLfloat a[4];
  glGetLightfv(GL_LIGHT0, GL_AMBIENT, a);
  printf("gl-light-ambient %.2f %.2f %.2f\n", a[0], a[1], a[2]);
  g3x_Material(G3Xr, .2, .6, .4, .5, 1.);
  glutSolidSphere(1., 16, 8);
}

int main(int argc, char** argv) {
  (void)argc;
  g3x_InitWindow(*argv, 64, 48);
  g3x_SetLightPosition(1., 2., 3.); /* in main(): 6d's g3x_MainStart re-places the light */
  g3x_SetInitFunction(init);
  g3x_SetDrawFunction(draw);
  return g3x_MainStart();
}
