/* The rest of libg3x's API that course programs use, run headless and checked from inside:
   6d's g3x_basix.h / g3x_tools.h headers, the constants and short types, anonymous scrollbars
   and cursors, the ids of buttons, switches and pop-ups, the mouse functions, the animation
   switches, g3x_Snapshot, the 6e text API (a box whose colours the test script reads back:
   libg3x's G3Xrb background, a white border) and libg3x's colour table. Prints "FAIL: ..."
   for each check that does not hold; the script greps them. */
#include <g3x.h>
#include <g3x_basix.h>
#include <g3x_tools.h>

static int failures = 0;
static int frame = 0;
static double level = 0.5, gamma_ = 0.5;
static int count = 3;
static bool flag = false;
static int anonymous = -1, bound = -1, curved = -1, button = -1;
static void nothing(void) {}

static void check(bool ok, const char* what) {
  if (!ok) {
    printf("FAIL: %s\n", what);
    failures++;
  }
}

static void moved(G3Xpoint p) { (void)p; }

static void init(void) {
  g3x_SetPerspective(40., 100., 1.);
  g3x_SetCameraSpheric(0.25 * PI, 0.25 * PI, 6., (G3Xpoint){0., 0., 0.});
  g3x_SetLightPosition(10., 10., 10.);
  check(fabs(180. * DegToRad - PI) < 1e-12 && fabs(PI_2 * RadToDeg - 90.) < 1e-9,
        "DegToRad/RadToDeg constants");
  check(sizeof(uint) == sizeof(unsigned int) && sizeof(uchar) == 1, "uint/uchar");
  check(fabs(g3x_Degcos(60.) - 0.5) < 1e-12, "g3x_Degcos(60)");
}

static void ctrl(void) {
  anonymous = g3x_CreateAnonymousScrollv("anon", 0.25, "an anonymous cursor");
  bound = g3x_CreateScrollh_d("level", &level, 0., 2., 1., "a level");
  curved = g3x_CreateScrollv_d("gamma", &gamma_, 0., 1., 2., "value = cursor^2");
  g3x_CreateScrollv_i("count", &count, 1, 5, 1., "an integer");
  button = g3x_CreateButton("go", "a button");
  g3x_CreateSwitch("flag", &flag, "a switch");
  g3x_CreatePopUp("pop", nothing, "a pop-up");
  g3x_SetScrollColor(bound, G3Xr);
  g3x_SetScrollWidth(8);
  g3x_SetMouseMoveAction(moved);
  check(anonymous == 0 && bound == 1 && curved == 2, "scrollbars numbered 0, 1, 2");
  check(button == 0, "the first button is number 0");
  check(fabs(g3x_GetScrollCursor(anonymous) - 0.25) < 1e-12, "anonymous cursor 0.25");
  check(fabs(g3x_GetScrollCursor(bound) - 0.25) < 1e-12, "cursor of 0.5 in [0, 2]");
  check(fabs(g3x_GetScrollCursor(curved) - sqrt(0.5)) < 1e-12, "cursor of 0.5 with mf = 2");
  check(g3x_GetButton() == -1 && g3x_GetSwitch() == -1 && g3x_GetPopUp() == -1,
        "nothing pressed yet");
  check(g3x_GetClic() == NULL, "no click yet");
  check(g3x_GetMousePosition().x == 0. && g3x_GetMousePosition().y == 0., "mouse at (0, 0)");
  check(fabs(g3x_GetMouseSpeed() - 0.005) < 1e-15, "mouse speed 0.005");
  g3x_SetMouseSpeed(0.01);
  check(fabs(g3x_GetMouseSpeed() - 0.01) < 1e-15, "mouse speed set");
  check(!g3x_Running(), "the animation starts paused");
  g3x_Continue();
  check(g3x_Running(), "g3x_Continue starts it");
  g3x_Stop();
  check(!g3x_Running(), "g3x_Stop stops it");
  check(!g3x_Snapshot("gif", "nope", 8, 8), "g3x_Snapshot refuses gif");
  check(strncmp(g3x_Chrono(false), "real. : ", 8) == 0, "g3x_Chrono text");
}

static void draw(void) {
  G3Xcolor map[6];
  g3x_ColorMapHSV360(map, 6);
  g3x_Material(map[2], 0.2, 0.6, 0.4, 0.5, 1.); /* green */
  glutSolidSphere(1., 32, 16);
  g3x_SetFontAttributes('m', 'n', 'l');
  g3x_StaticTextBox(20, 40, 6, G3Xw, G3Xrb, 2, "box %d", 1);
  g3x_SetFontAttributes('L', 'b', 'r');
  g3x_StaticPrint(g3x_GetPixWidth() - 10, g3x_GetPixHeight() - 30, G3Xy, "6e text");
  g3x_Refresh();
  if (++frame == 2) check(g3x_Snapshot("png", "apisnap", 64, 32), "g3x_Snapshot png");
}

static void quit(void) { printf("api_more: %d failure(s)\n", failures); }

int main(int argc, char** argv) {
  (void)argc;
  g3x_InitWindow(*argv, 320, 240);
  g3x_SetInitFunction(init);
  g3x_SetCtrlFunction(ctrl);
  g3x_SetDrawFunction(draw);
  g3x_SetExitFunction(quit);
  return g3x_MainStart();
}
