/* The freeglut cross-check's scene (reference/ff_scene.h) as a libg3x program. */
#include <g3x.h>

#include "../reference/ff_scene.h"

static void init(void) {
  g3x_SetPerspective(40., 100., 1.);
  g3x_SetCameraSpheric(FF_THETA, FF_PHI, FF_DIST, (G3Xpoint){0., 0., 0.});
  g3x_SetLightPosition(FF_LIGHT_X, FF_LIGHT_Y, FF_LIGHT_Z);
}

int main(int argc, char** argv) {
  (void)argc;
  g3x_InitWindow(*argv, FF_W, FF_H);
  g3x_SetInitFunction(init);
  g3x_SetDrawFunction(ff_scene);
  return g3x_MainStart();
}
