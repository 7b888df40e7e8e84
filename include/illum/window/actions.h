#pragma once
// The keys and mouse actions of every front end — the viewer (`illum view`), the program API
// (illum::Program) and the libg3x layer (libg3x.so) — in one table: libg3x's mouse and keys
// (docs/model.md §6, docs/g3x.md "Mouse and keys"). The front ends differ only by the table's
// columns (which front end has a binding) and the help text each shows is generated from it.
// To add a key: a row in src/window/actions.cpp, and its action in each front end's onAction.

#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace illum::window {

/// What an input does. Quit and Fullscreen are done by the loop itself (illum/window/loop.h).
enum class Action {
  Quit,         ///< close the window (the program's exit function runs)
  Help,         ///< the help panel / text with the camera's and lights' coordinates
  Fullscreen,   ///< windowed <-> full screen
  Axes,         ///< axes on / off
  Background,   ///< background black <-> white (toggledBackground)
  SnapshotPng,  ///< PNG snapshot of the drawing, named <name>-YYMMDD-HHMM.NN.png
  SnapshotJpg,  ///< the same in JPEG
  LightXMinus,
  LightXPlus,
  LightYMinus,
  LightYPlus,
  LightZMinus,
  LightZPlus,   ///< x/X y/Y z/Z
  Animate,      ///< start / stop the animation (paused at start, as in libg3x)
  Wireframe,    ///< filled / wireframe
  MouseMode,    ///< the mouse moves the camera / the light
  CourseModel,  ///< libg3x layer: fixed-function OpenGL / the course model per pixel
  Orbit,        ///< left drag: orbit the camera (or the light)
  Pan,          ///< middle drag: pan
  Zoom,         ///< wheel: zoom (or move the light nearer / farther)
  Probe,        ///< left click without drag: probe the surface point
};

/// The front ends, as bits: a binding names those that have it.
enum FrontEnd : unsigned {
  kViewer = 1u,   ///< `illum view`
  kProgram = 2u,  ///< illum::Program (include/illum/window/program.h)
  kG3x = 4u,      ///< the libg3x layer (src/g3x)
  kEvery = 7u,
};

/// How an input is given.
enum class Input {
  Key,    ///< a key (GLFW key code), pressed with or without Ctrl
  Char,   ///< a typed character (Unicode code point): x/X, ?, ...
  Press,  ///< a mouse button pressed
  Drag,   ///< the pointer moved while the button is held
  Click,  ///< the button pressed and released without a drag (less than 3 pixels)
  Wheel,  ///< the wheel turned (code unused)
};

/// One input of a binding: how it is given, its code, and the action it gives.
struct Trigger {
  Input input;
  int code;   ///< GLFW key, Unicode code point or GLFW mouse button (Wheel: 0)
  bool ctrl;  ///< Key only: with Ctrl held (and without it otherwise)
  Action action;
};

/// One row of the table, one line of the help: the inputs, the front ends that have them,
/// whether a held key repeats them, and how the help names and explains them.
struct Binding {
  unsigned frontEnds;  ///< FrontEnd bits
  bool repeats;        ///< a held key repeats the action (moves do; toggles, snapshots do not)
  const char* inputs;  ///< as the help names them ("ESC, Ctrl+q")
  const char* what;    ///< what they do: a short clause, then details after ": ", "; " or " ("
                       ///< (ASCII and Latin-1: the panels' fonts have no more)
  std::vector<Trigger> triggers;
};

/// The table, in the order the help lists it.
const std::vector<Binding>& bindings();

/// What a matching input gives: its action and whether a held key repeats it.
struct Match {
  Action action;
  bool repeats;
};
/// The binding of a key (GLFW key code, Ctrl held or not) for a front end; false if none.
bool findKey(int key, bool ctrl, unsigned frontEnd, Match& match);
/// The binding of a typed character for a front end; false if none.
bool findChar(unsigned codepoint, unsigned frontEnd, Match& match);
/// The binding of a mouse input (Press, Drag, Click of a GLFW button; Wheel) for a front end.
bool findMouse(Input input, int button, unsigned frontEnd, Match& match);

/// One line of a front end's help: the inputs ("ESC, Ctrl+q") and what they do.
struct HelpLine {
  std::string inputs, what;
  std::string brief;  ///< `what` up to its first ": ", "; " or " (" (the libg3x panel's text)
  Action action;      ///< the action of its first input
  bool mouse;         ///< its inputs are the mouse's
};
/// A front end's help, generated from the table (one line per action it has).
std::vector<HelpLine> helpLines(unsigned frontEnd);
/// The same as text: one line per action, the inputs padded to a column, then what they do.
std::string helpText(unsigned frontEnd);
/// The same as a Markdown table (`| input | action |`), as docs/viewer.md lists it.
std::string helpMarkdown(unsigned frontEnd);

/// Ctrl+w: the background after the key, white if its mean brightness is below 1/2, black
/// otherwise. On libg3x's black and white backgrounds this is libg3x's bkg = 1 - bkg; on a
/// coloured or grey one it gives black or white, as the viewer's tests expect.
glm::vec3 toggledBackground(glm::vec3 background);

}  // namespace illum::window
