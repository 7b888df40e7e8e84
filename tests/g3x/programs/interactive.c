/* For the scripted window test: prints, at exit, what the mouse, keys and controls changed. */
#include <g3x.h>

static double level = 0.5, curve = 1.0;
static int presses = 0;
static bool flag = false;

static int moves = 0, clics = 0, switched = -1;
static G3Xpoint lastMove = {0., 0., 0.}, lastClic = {0., 0., 0.};

static void press(void) { ++presses; }
static void moved(G3Xpoint p) {
  ++moves;
  lastMove = p;
}
static void init(void) {
  g3x_SetPerspective(40., 100., 1.);
  g3x_SetCameraSpheric(0.25 * PI, 0.25 * PI, 8.);
  g3x_SetLightPosition(5., 5., 5.);
}
static void ctrl(void) {
  g3x_CreateScrollv_d("level", &level, 0., 1., 1., "a level");
  g3x_CreateSwitch("flag", &flag, "a flag");
  g3x_CreateScrollv_d("curve", &curve, 0., 1., 2., "value = cursor^2");
  g3x_SetKeyAction('n', press, "count presses");
  g3x_SetMouseMoveAction(moved);
}
static void draw(void) {
  g3x_Material(G3Xg, .2, .6, .4, .5, 0.);
  glutSolidSphere(1., 32, 16);
  G3Xpoint* c = g3x_GetClic();
  if (c) {
    ++clics;
    lastClic = *c;
  }
  const int s = g3x_GetSwitch();
  if (s >= 0) switched = s;
}
static void quit(void) {
  G3Xcamera* c = g3x_GetCamera();
  G3Xlight* l = g3x_GetLight();
  printf("theta %.6f phi %.6f dist %.6f\n", c->theta, c->phi, c->dist);
  printf("light %.6f %.6f %.6f\n", l->pos.x, l->pos.y, l->pos.z);
  printf("bkg %.3f presses %d\n", g3x_GetBkgCol(), presses);
  printf("level %.3f flag %d curve %.3f\n", level, flag ? 1 : 0, curve);
  printf("moves %d movex %.0f movey %.0f\n", moves, lastMove.x, lastMove.y);
  printf("clics %d clicx %.0f clicy %.0f switched %d\n", clics, lastClic.x, lastClic.y, switched);
  fflush(stdout);
}

int main(int argc, char** argv) {
  (void)argc;
  g3x_InitWindow(*argv, 400, 300);
  g3x_SetInitFunction(init);
  g3x_SetCtrlFunction(ctrl);
  g3x_SetDrawFunction(draw);
  g3x_SetExitFunction(quit);
  return g3x_MainStart();
}
