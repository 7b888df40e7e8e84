#pragma once
// The state of a libg3x program on illum, in one object: one window (or headless drawing
// area), one camera, one light, the callbacks, the controls, the text settings and the run's
// progress — what libg3x keeps in its modules' statics. The C API reaches it through state().

#include <deque>
#include <string>
#include <vector>

#include "g3x/g3x.h"
#include "illum/camera.h"

namespace illum::g3x {

struct Control {
  enum class Kind { ScrollH, ScrollV, Switch, Button, PopUp } kind;
  std::string name, info;
  double* d = nullptr;
  int* i = nullptr;
  bool* flag = nullptr;
  double min = 0, max = 1, mf = 1;
  void (*action)(void) = nullptr;
  int id = -1;            // libg3x's number: scrollbars and buttons are counted apart
  bool coloured = false;  // g3x_SetScrollColor
  G3Xcolor colour{0, 0, 0, 0};
};

struct KeyAction {
  char key;
  void (*action)(void);
  std::string info;
};

struct SpecialKey {
  int key;
  void (*action)(void);
  std::string info;
};

struct ControlParameter {
  std::string name;
  double* d = nullptr;
  int* i = nullptr;
  double step, min, max;
  char mode;
};

/// 6e's g3x_SetFontAttributes (libg3x: Helvetica 10/12/18, Times 24; the baseline sits
/// vOffset pixels below the given y).
struct TextAttributes {
  int size = 12;
  int vOffset = 4;
  char style = 'n';  // 'n', 'b' (drawn twice, 1 pixel apart), 'B' (three times)
  char pos = 'l';    // 'l', 'c', 'r'
};

/// Everything a libg3x program's calls set or read (one per process, as libg3x's).
struct G3xState {
  /// The defaults of libg3x's statics; the camera's points are ours (until
  /// g3x_SetCameraTracking); G3X_COMPAT read from the environment.
  G3xState();
  G3xState(const G3xState&) = delete;  // cam.pos and cam.tar point into it
  G3xState& operator=(const G3xState&) = delete;

  std::string name = "g3x";
  int width = 512, height = 512;  // the drawing area (libg3x's DFT_PIXWIDTH/HEIGHT)
  bool initialised = false, started = false;
  void (*init)(void) = nullptr;
  void (*ctrl)(void) = nullptr;
  void (*evts)(void) = nullptr;
  void (*draw)(void) = nullptr;
  void (*anim)(void) = nullptr;
  void (*exit)(void) = nullptr;
  int refreshFreq = 1;
  bool running = false;  // the animation: paused until SPACE (or g3x_SetRefreshFreq)
  double bkg = 0.0;
  bool fill = true, axes = false, help = false;
  bool mouseMovesLight = false;
  bool courseModel = false;  // G3X_MODEL=course: the course model per pixel
  bool lighting = true;      // what the program last asked of GL_LIGHTING

  // Camera (6d layout: position and target by pointer; ours unless tracking).
  G3Xpoint camPos{5, 5, 5}, camTar{0, 0, 0};
  G3Xcamera cam{};
  // Light.
  G3Xlight light{};

  std::vector<Control> controls;
  std::deque<double> anonymous;  // the values of the anonymous scrollbars (stable addresses)
  int scrolls = 0, buttons = 0, switches = 0, popups = 0;  // how many of each, for their ids
  int scrollWidth = 6;  // g3x_SetScrollWidth (libg3x: 3..12, default 6)
  std::vector<KeyAction> keys;
  std::vector<SpecialKey> specialKeys;
  std::vector<ControlParameter> parameters;
  std::size_t selectedParameter = 0;
  int pressedButton = -1;
  int pressedSwitch = -1, pressedPopUp = -1;  // the last one used (g3x_GetSwitch, g3x_GetPopUp)
  bool quit = false;
  bool looping = false;   // the window's loop or the headless frames are running (g3x_Quit)
  bool exitDone = false;  // the program's exit function ran (it runs once)
  bool compat6d = false;  // G3X_COMPAT=6d (see compat6d())
  int fontSize = 12;      // 6d: g3x_SelectFont
  TextAttributes text;    // 6e: g3x_SetFontAttributes

  // Mouse (6d/6e): the pointer in drawing-area pixels, (0,0) at the bottom left; the last
  // left click in the drawing area, until g3x_GetClic takes it; the passive-move action.
  G3Xpoint mousePos{0, 0, 0}, clicPos{0, 0, 0};
  bool clic = false;
  void (*mouseMoveAction)(G3Xpoint) = nullptr;
  double mouseSpeed = 0.005;  // 6e: radians per pixel of a left drag

  /// The illum camera of the current g3x camera (gluLookAt(pos, tar, upv), gluPerspective).
  Camera camera() const;
};

/// The program's state: the one G3xState of the process, made on first use.
G3xState& state();

/// G3X_COMPAT=6d: reproduce libg3x 6d's quirks where illum otherwise does what the calls say
/// (docs/g3x.md, "What differs"): the Cartesian setters re-placing from θ = atan(x/y), the
/// θ/φ/dist setters storing only, the light re-placed from its spherical coordinates and its
/// colours sent once in g3x_MainStart, 6d's g3x_ArrowVect. Read once, when the state is made.
bool compat6d();

/// libg3x's kind of message on stderr: "[g3x] <what>".
void warn(const std::string& what);

/// Text for the library's own overlays (the ? panel), leaving the program's font settings alone:
/// baseline at window pixel (x, y) from the bottom left, left aligned.
void drawOverlayText(int x, int y, const G3Xcolor& col, int sizePx, bool bold,
                     const std::string& text);

/// The course-model program (G3X_MODEL=course): compiled on first use in the current context.
void courseBegin();  ///< binds it for the frame
void courseEnd();    ///< unbinds it
void courseMaterial(const G3Xcolor& col, float ambi, float diff, float spec, float shine);
void courseLighting(bool on);  ///< GL_LIGHTING switched by the program

}  // namespace illum::g3x
