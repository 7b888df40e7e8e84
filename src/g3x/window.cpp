// libg3x's window API (g3x_window.h, 6d's g3x_basix.h) on illum: g3x_InitWindow, the
// callbacks, g3x_MainStart (a window, or headless when G3X_SNAPSHOT is set: runtime.h),
// g3x_Quit, the animation, the background and the mouse (docs/g3x.md; shared/LIBG3X.md §1.1).

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "illum/gl/context.h"
#include "runtime.h"

namespace illum::g3x {
namespace {

void setCallback(void (*&slot)(void), void (*f)(void), const char* fn) {
  G3xState& s = state();
  if (s.started) {
    warn(std::string(fn) + ": called after g3x_MainStart (ignored)");
    return;
  }
  if (!f) {
    warn(std::string(fn) + ": NULL function (ignored)");
    return;
  }
  slot = f;
}

}  // namespace
}  // namespace illum::g3x

using illum::g3x::state;

extern "C" {

void g3x_InitWindow(char* windname, int w, int h) {
  illum::g3x::G3xState& s = state();
  if (s.started) {
    illum::g3x::warn("g3x_InitWindow: called after g3x_MainStart (ignored)");
    return;
  }
  s.name = windname && *windname ? windname : "g3x";
  const auto slash = s.name.find_last_of('/');  // programs pass *argv
  if (slash != std::string::npos) s.name = s.name.substr(slash + 1);
  if (w <= 0 || h <= 0) {
    illum::g3x::warn("g3x_InitWindow: the window size must be positive; 512x512 used");
    w = h = 512;
  }
  s.width = w;
  s.height = h;
  illum::g3x::defaults(s);
  s.initialised = true;
  int argc = 1;
  char arg0[] = "g3x";
  char* argv[] = {arg0, nullptr};
  glutInit(&argc, argv);  // as libg3x: GLUT_ELAPSED_TIME counts from here
}

void g3x_SetInitFunction(void (*f)(void)) {
  illum::g3x::setCallback(state().init, f, "g3x_SetInitFunction");
}
void g3x_SetCtrlFunction(void (*f)(void)) {
  illum::g3x::setCallback(state().ctrl, f, "g3x_SetCtrlFunction");
}
void g3x_SetEvtsFunction(void (*f)(void)) {
  illum::g3x::setCallback(state().evts, f, "g3x_SetEvtsFunction");
}
void g3x_SetDrawFunction(void (*f)(void)) {
  illum::g3x::setCallback(state().draw, f, "g3x_SetDrawFunction");
}
void g3x_SetAnimFunction(void (*f)(void)) {
  illum::g3x::setCallback(state().anim, f, "g3x_SetAnimFunction");
}
void g3x_SetExitFunction(void (*f)(void)) {
  illum::g3x::setCallback(state().exit, f, "g3x_SetExitFunction");
}

int g3x_MainStart(void) {
  illum::g3x::G3xState& s = state();
  if (s.started) {
    illum::g3x::warn("g3x_MainStart: called twice (ignored)");
    return 1;
  }
  if (!s.initialised) {
    illum::g3x::warn("g3x_MainStart: g3x_InitWindow was not called; a 512x512 window is used");
    illum::g3x::defaults(s);
    s.initialised = true;
  }
  if (!s.draw) illum::g3x::warn("g3x_MainStart: no draw function set");
  s.started = true;
  std::atexit(illum::g3x::runExit);
  if (const char* m = std::getenv("G3X_MODEL")) {
    if (std::strcmp(m, "course") == 0)
      s.courseModel = true;
    else if (*m && std::strcmp(m, "opengl") != 0)
      illum::g3x::warn(std::string("G3X_MODEL must be \"course\" or \"opengl\", got \"") + m +
                       "\"; opengl used");
  }
  illum::gl::keepFrameMemory();  // frame after frame on llvmpipe (illum/gl/context.h)
  const char* snap = std::getenv("G3X_SNAPSHOT");
  if (snap && *snap) return illum::g3x::runHeadless(snap);
  return illum::g3x::runWindow();
}

void g3x_Quit(void) {
  illum::g3x::G3xState& s = state();
  if (s.started && s.looping) {
    s.quit = true;  // the loop ends, runs the exit function and closes the window (or saves
    return;         // the headless picture)
  }
  illum::g3x::runExit();
  std::exit(0);
}

void g3x_SetRefreshFreq(int F) {
  state().refreshFreq = F > 0 ? F : 1;
  state().running = true;  // libg3x installs its idle function here
}

void g3x_SetBkgCol(double bkg) { state().bkg = bkg < 0 ? 0 : bkg > 1 ? 1 : bkg; }
double g3x_GetBkgCol(void) { return state().bkg; }
void g3x_SetBkGdCol(double bkg) { g3x_SetBkgCol(bkg); }
double g3x_GetBkGdCol(void) { return g3x_GetBkgCol(); }
int g3x_GetPixWidth(void) { return state().width; }
int g3x_GetPixHeight(void) { return state().height; }
void g3x_AutoStartVideo(void) {
  illum::g3x::warn("g3x_AutoStartVideo: video recording is not supported; the animation starts");
  state().running = true;
}

void g3x_Refresh(void) {}  // every frame is drawn anyway
void g3x_Show(void) {}
void g3x_Stop(void) { state().running = false; }
void g3x_Continue(void) { state().running = true; }
bool g3x_Running(void) { return state().running; }
void g3x_SetAutoDisplay(bool) {}  // obsolete in libg3x: nothing to do
void g3x_ToggleAutoDisplay(void) {}

double g3x_GetMouseSpeed(void) { return state().mouseSpeed; }
void g3x_SetMouseSpeed(double speed) {
  if (!(speed > 0.0)) {
    illum::g3x::warn("g3x_SetMouseSpeed: the speed must be positive (ignored)");
    return;
  }
  state().mouseSpeed = speed;
}

void g3x_SetMouseMoveAction(void (*action)(G3Xpoint)) { state().mouseMoveAction = action; }
G3Xpoint g3x_GetMousePosition(void) { return state().mousePos; }
G3Xpoint* g3x_GetClic(void) {
  illum::g3x::G3xState& s = state();
  if (!s.clic) return nullptr;
  s.clic = false;
  return &s.clicPos;
}

}  // extern "C"
