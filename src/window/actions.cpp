// The table of keys and mouse actions (illum/window/actions.h): libg3x's (docs/model.md §6,
// docs/g3x.md "Mouse and keys"), one row per line of the help.

#include "illum/window/actions.h"

#include <GLFW/glfw3.h>

#include <algorithm>

namespace illum::window {
namespace {

constexpr unsigned kProgramAndG3x = kProgram | kG3x;
constexpr unsigned kViewerAndProgram = kViewer | kProgram;

Trigger key(int code, Action a) { return Trigger{Input::Key, code, false, a}; }
Trigger ctrl(int code, Action a) { return Trigger{Input::Key, code, true, a}; }
Trigger chr(unsigned c, Action a) { return Trigger{Input::Char, static_cast<int>(c), false, a}; }
Trigger mouse(Input in, int button, Action a) { return Trigger{in, button, false, a}; }

}  // namespace

const std::vector<Binding>& bindings() {
  static const std::vector<Binding> table = {
      {kEvery,
       false,
       "left drag",
       "orbit the camera about its target: theta -= 0.005 dx, phi += 0.005 dy per pixel (phi "
       "passes the poles, the up axis flips, as in libg3x)",
       {mouse(Input::Drag, GLFW_MOUSE_BUTTON_LEFT, Action::Orbit)}},
      {kEvery,
       false,
       "wheel",
       "zoom: dist × 1.05 per step up, ÷ 1.05 per step down (libg3x 6e)",
       {mouse(Input::Wheel, 0, Action::Zoom)}},
      {kEvery,
       false,
       "middle drag",
       "pan: camera and target move across the view",
       {mouse(Input::Drag, GLFW_MOUSE_BUTTON_MIDDLE, Action::Pan)}},
      {kViewer,
       false,
       "right click, or l",
       "switch the mouse between the camera and the light (libg3x's \"mouse: cam / light\" "
       "menu); the light orbits the origin",
       {mouse(Input::Press, GLFW_MOUSE_BUTTON_RIGHT, Action::MouseMode),
        chr('l', Action::MouseMode)}},
      {kProgramAndG3x,
       false,
       "right click",
       "switch the mouse between the camera and the light (libg3x's \"mouse: cam / light\" "
       "menu); the light orbits the origin",
       {mouse(Input::Press, GLFW_MOUSE_BUTTON_RIGHT, Action::MouseMode)}},
      {kViewer,
       false,
       "left click (no drag)",
       "probe: the surface point under the cursor, its N, w, w_r, -u and the value of each term",
       {mouse(Input::Click, GLFW_MOUSE_BUTTON_LEFT, Action::Probe)}},
      {kEvery,
       false,
       "ESC, Ctrl+q",
       "quit",
       {key(GLFW_KEY_ESCAPE, Action::Quit), ctrl(GLFW_KEY_Q, Action::Quit)}},
      {kViewer,
       false,
       "?",
       "help panel: the keys, the camera's and lights' cartesian and spherical coordinates",
       {chr('?', Action::Help)}},
      {kProgram,
       false,
       "?",
       "help on stdout: the keys, the camera's and lights' coordinates",
       {chr('?', Action::Help)}},
      {kG3x,
       false,
       "?, F12",
       "libg3x's info panel over the drawing area: the keys, the camera and the light, the "
       "controls and key actions (also on stdout)",
       {chr('?', Action::Help), key(GLFW_KEY_F12, Action::Help)}},
      {kViewerAndProgram, false, "Ctrl+f", "full screen", {ctrl(GLFW_KEY_F, Action::Fullscreen)}},
      {kG3x,
       false,
       "Ctrl+f, F11",
       "full screen",
       {ctrl(GLFW_KEY_F, Action::Fullscreen), key(GLFW_KEY_F11, Action::Fullscreen)}},
      {kViewer, false, "Ctrl+r", "axes at the origin", {ctrl(GLFW_KEY_R, Action::Axes)}},
      {kProgramAndG3x,
       false,
       "Ctrl+r",
       "axes at the camera's target (libg3x 6e)",
       {ctrl(GLFW_KEY_R, Action::Axes)}},
      {kEvery, false, "Ctrl+w", "background black / white", {ctrl(GLFW_KEY_W, Action::Background)}},
      {kEvery,
       false,
       "Ctrl+p, Ctrl+j",
       "PNG, JPEG snapshot of the drawing (named name-YYMMDD-HHMM.NN.png, as libg3x names them)",
       {ctrl(GLFW_KEY_P, Action::SnapshotPng), ctrl(GLFW_KEY_J, Action::SnapshotJpg)}},
      {kEvery,
       true,
       "x/X, y/Y, z/Z",
       "move the light (the selected one) by -/+ 0.125 along the world axes",
       {chr('x', Action::LightXMinus), chr('X', Action::LightXPlus), chr('y', Action::LightYMinus),
        chr('Y', Action::LightYPlus), chr('z', Action::LightZMinus), chr('Z', Action::LightZPlus)}},
      {kViewer,
       false,
       "SPACE",
       "start / stop the animation (the selected light turns about Z); it starts paused, as in "
       "libg3x",
       {key(GLFW_KEY_SPACE, Action::Animate)}},
      {kProgramAndG3x,
       false,
       "SPACE",
       "start / stop the animation (the program's anim function); it starts paused, as in libg3x",
       {key(GLFW_KEY_SPACE, Action::Animate)}},
      {kEvery, false, "TAB", "filled / wireframe", {key(GLFW_KEY_TAB, Action::Wireframe)}},
      {kG3x,
       false,
       "Ctrl+m",
       "fixed-function OpenGL / the course model per pixel (G3X_MODEL)",
       {ctrl(GLFW_KEY_M, Action::CourseModel)}},
  };
  return table;
}

namespace {

// The first trigger of the front end's rows that `is` accepts.
template <class Pred>
bool find(unsigned frontEnd, Match& match, Pred is) {
  for (const Binding& b : bindings()) {
    if (!(b.frontEnds & frontEnd)) continue;
    for (const Trigger& t : b.triggers)
      if (is(t)) {
        match = Match{t.action, b.repeats};
        return true;
      }
  }
  return false;
}

}  // namespace

bool findKey(int key, bool ctrlHeld, unsigned frontEnd, Match& match) {
  return find(frontEnd, match, [&](const Trigger& t) {
    return t.input == Input::Key && t.code == key && t.ctrl == ctrlHeld;
  });
}

bool findChar(unsigned codepoint, unsigned frontEnd, Match& match) {
  return find(frontEnd, match, [&](const Trigger& t) {
    return t.input == Input::Char && static_cast<unsigned>(t.code) == codepoint;
  });
}

bool findMouse(Input input, int button, unsigned frontEnd, Match& match) {
  return find(frontEnd, match, [&](const Trigger& t) {
    return t.input == input && (input == Input::Wheel || t.code == button);
  });
}

std::vector<HelpLine> helpLines(unsigned frontEnd) {
  std::vector<HelpLine> lines;
  for (const Binding& b : bindings()) {
    if (!(b.frontEnds & frontEnd)) continue;
    const std::string what = b.what;
    std::size_t end = what.size();
    for (const char* cut : {": ", "; ", " ("}) end = std::min(end, what.find(cut));
    bool mouse = true;
    for (const Trigger& t : b.triggers)
      mouse = mouse && t.input != Input::Key && t.input != Input::Char;
    lines.push_back(
        HelpLine{b.inputs, what, what.substr(0, end), b.triggers.front().action, mouse});
  }
  return lines;
}

std::string helpText(unsigned frontEnd) {
  const std::vector<HelpLine> lines = helpLines(frontEnd);
  std::size_t width = 0;
  for (const HelpLine& l : lines) width = std::max(width, l.inputs.size());
  std::string text;
  for (const HelpLine& l : lines)
    text += l.inputs + std::string(width + 3 - l.inputs.size(), ' ') + l.what + "\n";
  return text;
}

std::string helpMarkdown(unsigned frontEnd) {
  std::string md = "| input | action |\n|---|---|\n";
  for (const HelpLine& l : helpLines(frontEnd)) md += "| " + l.inputs + " | " + l.what + " |\n";
  return md;
}

glm::vec3 toggledBackground(glm::vec3 b) {
  return glm::vec3((b.r + b.g + b.b) / 3.0f < 0.5f ? 1.0f : 0.0f);
}

}  // namespace illum::window
