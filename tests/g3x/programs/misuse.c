/* Misuse gives libg3x's kind of message, never a crash: a NULL function, a reserved key, a
   key set twice, a callback set after g3x_MainStart (from init). */
#include <g3x.h>

static void nothing(void) {}
static void late(void) { g3x_SetDrawFunction(nothing); }
static void draw(void) {
  g3x_Material(G3Xw, .2, .6, .2, .5, 0.);
  glutSolidCube(1.);
}

int main(int argc, char** argv) {
  (void)argc;
  g3x_InitWindow(*argv, 64, 48);
  g3x_SetAnimFunction(NULL);
  g3x_SetKeyAction('x', nothing, "reserved");
  g3x_SetKeyAction('k', nothing, "first");
  g3x_SetKeyAction('k', nothing, "second");
  g3x_CreateScrollv_d("bad", NULL, 0., 1., 1., "no variable");
  g3x_SetInitFunction(late);
  g3x_SetDrawFunction(draw);
  return g3x_MainStart();
}
