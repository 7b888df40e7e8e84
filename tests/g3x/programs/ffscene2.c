/* The freeglut cross-check's second scene (reference/ff_scene2.h) as a libg3x 6e program. */
#include <g3x.h>

#include "../reference/ff_scene2.h"

static void init(void) {
  g3x_SetPerspective(FF_FOVY, FF_ZFAR, FF_ZNEAR);
  g3x_SetCameraTar((G3Xpoint){FF_TX, FF_TY, FF_TZ});
  g3x_SetCameraSpheric(FF_THETA, FF_PHI, FF_DIST); /* 6e: about the target */
  g3x_SetLightSpheric(FF_LTHETA, FF_LPHI, FF_LDIST);
  g3x_SetBkgCol(FF_BKG);
}

int main(int argc, char** argv) {
  (void)argc;
  g3x_InitWindow(*argv, FF_W, FF_H);
  /* Before g3x_MainStart: libg3x sends the light's colours to GL there, once. */
  g3x_SetLightAmbient(0.5, 0.5, 0.5);
  g3x_SetLightDiffuse(1., 0.9, 0.8);
  g3x_SetLightSpecular(0.8, 0.8, 1.);
  g3x_SetInitFunction(init);
  g3x_SetDrawFunction(ff_scene);
  return g3x_MainStart();
}
