/* The same program compiled as C++ (libg3x programs are often built with g++). */
#include <g3x.h>

static void init(void) {
  g3x_SetPerspective(40., 100., 1.);
  g3x_SetCameraSpheric(0.25 * PI, asin(1. / sqrt(3.)), 5. * sqrt(3.), g3x_Point(0, 0, 0));
  g3x_SetLightPosition(5., 5., 5.);
}

static void draw(void) {
  g3x_Material(G3Xr, 0.1, 0.5, 0.5, 0.8, 0.);
  glutSolidSphere(1., 64, 32);
}

int main(int argc, char** argv) {
  (void)argc;
  g3x_InitWindow(*argv, 400, 300);
  g3x_SetInitFunction(init);
  g3x_SetDrawFunction(draw);
  return g3x_MainStart();
}
