// The ? key (and F12): libg3x's info panel over the drawing area and its text on stdout; the
// predefined keys come from the window layer's table (illum/window/actions.h, column kG3x).

#include <epoxy/gl.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "illum/window/actions.h"
#include "runtime.h"

namespace illum::g3x {

void printHelp() {
  const G3xState& s = state();
  std::printf(
      "[g3x] keys and mouse:\n%s"
      "camera (%.3f, %.3f, %.3f) theta %.3f phi %.3f dist %.3f\n"
      "light  (%.3f, %.3f, %.3f) theta %.3f phi %.3f dist %.3f\n",
      window::helpText(window::kG3x).c_str(), s.cam.pos->x, s.cam.pos->y, s.cam.pos->z, s.cam.theta,
      s.cam.phi, s.cam.dist, s.light.pos.x, s.light.pos.y, s.light.pos.z, s.light.theta,
      s.light.phi, s.light.dist);
  for (const KeyAction& k : s.keys) std::printf("key '%c': %s\n", k.key, k.info.c_str());
  for (const Control& c : s.controls)
    if (!c.info.empty()) std::printf("%s: %s\n", c.name.c_str(), c.info.c_str());
  std::fflush(stdout);
}

// libg3x's info panel (the ? key, F12): a translucent dark panel over the drawing area with
// the predefined keys, the camera and the light, the controls and the key actions.
void drawHelp() {
  const G3xState& s = state();
  glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_CURRENT_BIT | GL_POLYGON_BIT);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glOrtho(0, s.width, 0, s.height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  GLint program = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  glUseProgram(0);
  glColor4f(0.f, 0.f, 0.f, 0.5f);  // 6e: G3Xk_b
  glRecti(10, 10, s.width - 10, s.height - 10);
  glUseProgram(static_cast<GLuint>(program));
  const G3Xcolor white{1, 1, 1, 1}, green{0, 1, 0, 1}, cyan{0, 1, 1, 1};
  int y = s.height - 32;
  auto line = [&](int x, const G3Xcolor& c, bool bold, const std::string& t) {
    drawOverlayText(x, y, c, 12, bold, t);
    y -= 16;
  };
  line(20, white, true, "libg3x on illum");
  line(20, white, true, "predefined keys");
  for (const window::HelpLine& l : window::helpLines(window::kG3x))  // the table's keys
    if (!l.mouse && (l.action != window::Action::Animate || s.anim))
      line(20, white, false, l.inputs + ": " + l.brief);
  char buf[160];
  const int right = 20 + s.width / 2;
  const int top = y;
  if (!s.controls.empty()) {
    line(20, green, true, "controls");
    for (const Control& c : s.controls)
      line(20, cyan, false, c.name + ": " + (c.info.empty() ? "-" : c.info));
  }
  y = s.height - 48;
  line(right, white, true, "camera");
  std::snprintf(buf, sizeof buf, "(%+.3f, %+.3f, %+.3f)", s.cam.pos->x, s.cam.pos->y, s.cam.pos->z);
  line(right, white, false, buf);
  std::snprintf(buf, sizeof buf, "theta %+.3f phi %+.3f", s.cam.theta, s.cam.phi);
  line(right, white, false, buf);
  std::snprintf(buf, sizeof buf, "dist %.3f", s.cam.dist);
  line(right, white, false, buf);
  line(right, white, true, "light");
  std::snprintf(buf, sizeof buf, "(%+.3f, %+.3f, %+.3f)", s.light.pos.x, s.light.pos.y,
                s.light.pos.z);
  line(right, white, false, buf);
  std::snprintf(buf, sizeof buf, "theta %+.3f phi %+.3f", s.light.theta, s.light.phi);
  line(right, white, false, buf);
  std::snprintf(buf, sizeof buf, "dist %.3f", s.light.dist);
  line(right, white, false, buf);
  if (!s.keys.empty() || !s.specialKeys.empty()) {
    y = std::min(y, top);
    line(right, green, true, "key actions");
    for (const KeyAction& k : s.keys)
      line(right, cyan, false, std::string("<") + k.key + "> " + k.info);
    for (const SpecialKey& k : s.specialKeys)
      line(right, cyan, false, "<" + std::to_string(k.key) + "> " + k.info);
  }
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
  glPopAttrib();
}

}  // namespace illum::g3x
