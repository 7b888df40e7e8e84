#pragma once
// The state of a libg3x program on illum, in one object: one window (or headless drawing
// area), one camera, one light, the callbacks, the controls, the text settings and the run's
// progress — what libg3x keeps in its modules' statics — and what this layer keeps between
// calls (the arrows' quadrics, the course program, GLUT's clock, glyphs and shape caches, the
// kept images, the timers). The C API reaches it through state().

#include <array>
#include <chrono>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "g3x/g3x.h"
#include "glut_geometry.h"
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

/// The GLU quadrics of the arrows (draw.cpp): made at the first arrow, in the program's
/// context, and kept (as libg3x's).
struct ArrowQuadrics {
  GLUquadric* arrow = nullptr;    // g3x_Arrow's cylinder
  GLUquadric* arrow6d = nullptr;  // 6d's g3x_ArrowVect's cylinder (G3X_COMPAT=6d)
};

/// The course-model program (course.cpp, G3X_MODEL=course): built at the first courseBegin in
/// the current context; its uniforms' locations; whether it is bound for the frame.
struct CourseProgram {
  GLuint program = 0;
  GLint color = -1, ambi = -1, diff = -1, spec = -1, shine = -1, lit = -1;
  bool bound = false;
};

/// GLUT_ELAPSED_TIME's origin (glut.cpp): glutInit, or the first glutGet without it.
struct GlutClock {
  bool set = false;
  std::chrono::steady_clock::time_point start{};
};

/// One glyph of a GLUT bitmap font (glut.cpp), rasterised at its first use.
struct GlutGlyph {
  bool ready = false;
  int width = 0, height = 0;   // the bitmap (0 x 0 for a blank)
  float xorig = 0, yorig = 0;  // the raster position's place in it (glBitmap's origin)
  int advance = 0;             // pixels, as GLUT's glyphs
  std::vector<GLubyte> bits;   // rows from the bottom, most significant bit first, byte-aligned
};

/// The glyphs of GLUT's seven bitmap fonts (glut.cpp's font table gives their order), each
/// made when first drawn or measured.
struct GlutFonts {
  static constexpr int kFonts = 7;
  std::array<std::array<GlutGlyph, 256>, kFonts> glyphs{};
};

/// One shape of freeglut's teaset (teapot.cpp): the normals and index lists made at the first
/// call, the vertices again when the size changes.
struct TeasetCache {
  bool ready = false;
  float scale = 0.0f;
  glut::Shape shape;
};

/// What freeglut's shapes remember (glut_shapes.cpp, teapot.cpp).
struct GlutShapes {
  std::vector<std::string> warnedTooMany;  // the shapes told once that their indices wrap
  TeasetCache teasets[3][2];               // teapot, teacup, teaspoon; solid then wire
};

/// The images g3x_ImageRead keeps for reuse (RELOAD false), by file name (pnm.cpp); freed
/// with the state, at exit.
struct KeptImages {
  KeptImages() = default;
  KeptImages(const KeptImages&) = delete;
  KeptImages& operator=(const KeptImages&) = delete;
  ~KeptImages();
  std::map<std::string, G3Xpnm*> byName;
};

/// One of libg3x's timers (tools.cpp): its origin, re-taken at the next call after a reset,
/// and the buffer it returns (libg3x returns a static buffer).
struct Timer {
  bool start = true;
  double origin = 0.0;
  char text[64] = {};
};

/// g3x_ProcTimer's (processor time) and g3x_Chrono's (real time) timers.
struct Timers {
  Timer proc, real;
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

  // What the drawing helpers, GLUT, the images and the timers keep between calls.
  ArrowQuadrics arrows;
  CourseProgram course;
  GlutClock glutClock;
  GlutFonts glutFonts;
  GlutShapes glutShapes;
  KeptImages keptImages;
  Timers timers;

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
