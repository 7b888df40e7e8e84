// libg3x's controls (scrollbars, switches, buttons, pop-ups) and key actions, bound to the
// program's variables by pointer; drawn by the window as panel widgets.

#include <epoxy/gl.h>

#include <cmath>
#include <cstring>

#include "state.h"

namespace illum::g3x {
namespace {

// The keys libg3x keeps for itself (its own actions).
bool reserved(char key) {
  return key == 27 || key == ' ' || key == '\t' || key == '?' ||
         std::strchr("xXyYzZ", key) != nullptr;
}

bool checkName(const char* fn, const char* name, const void* var) {
  if (!name) {
    warn(std::string(fn) + ": NULL name (control ignored)");
    return false;
  }
  if (!var) {
    warn(std::string(fn) + ": NULL variable for \"" + name + "\" (control ignored)");
    return false;
  }
  return true;
}

int addScroll(const char* fn, Control::Kind kind, const char* name, double* d, int* i, double min,
              double max, double mf, const char* info) {
  if (!checkName(fn, name, d ? static_cast<const void*>(d) : i)) return -1;
  if (!(max > min)) {
    warn(std::string(fn) + ": \"" + name + "\" needs min < max (control ignored)");
    return -1;
  }
  Control c{kind, name, info ? info : ""};
  c.d = d;
  c.i = i;
  c.min = min;
  c.max = max;
  c.mf = mf > 0 ? mf : 1.0;
  c.id = state().scrolls++;
  state().controls.push_back(c);
  return c.id;
}

int addAnonymous(const char* fn, Control::Kind kind, const char* name, double init,
                 const char* info) {
  if (!name) {
    warn(std::string(fn) + ": NULL name (control ignored)");
    return -1;
  }
  G3xState& s = state();
  s.anonymous.push_back(init < 0 ? 0 : init > 1 ? 1 : init);
  return addScroll(fn, kind, name, &s.anonymous.back(), nullptr, 0.0, 1.0, 1.0, info);
}

Control* scroll(const char* fn, int id) {
  for (Control& c : state().controls)
    if ((c.kind == Control::Kind::ScrollH || c.kind == Control::Kind::ScrollV) && c.id == id)
      return &c;
  warn(std::string(fn) + ": no scrollbar " + std::to_string(id));
  return nullptr;
}

}  // namespace
}  // namespace illum::g3x

using illum::g3x::Control;
using illum::g3x::state;

extern "C" {

int g3x_CreateScrollh_d(const char* name, double* prm, double min, double max, double mf,
                        const char* info) {
  return illum::g3x::addScroll("g3x_CreateScrollh_d", Control::Kind::ScrollH, name, prm, nullptr,
                               min, max, mf, info);
}
int g3x_CreateScrollh_i(const char* name, int* prm, int min, int max, double mf, const char* info) {
  return illum::g3x::addScroll("g3x_CreateScrollh_i", Control::Kind::ScrollH, name, nullptr, prm,
                               min, max, mf, info);
}
int g3x_CreateScrollv_d(const char* name, double* prm, double min, double max, double mf,
                        const char* info) {
  return illum::g3x::addScroll("g3x_CreateScrollv_d", Control::Kind::ScrollV, name, prm, nullptr,
                               min, max, mf, info);
}
int g3x_CreateScrollv_i(const char* name, int* prm, int min, int max, double mf, const char* info) {
  return illum::g3x::addScroll("g3x_CreateScrollv_i", Control::Kind::ScrollV, name, nullptr, prm,
                               min, max, mf, info);
}

int g3x_CreateAnonymousScrollh(const char* name, double init, const char* info) {
  return illum::g3x::addAnonymous("g3x_CreateAnonymousScrollh", Control::Kind::ScrollH, name, init,
                                  info);
}
int g3x_CreateAnonymousScrollv(const char* name, double init, const char* info) {
  return illum::g3x::addAnonymous("g3x_CreateAnonymousScrollv", Control::Kind::ScrollV, name, init,
                                  info);
}

double g3x_GetScrollCursor(int id) {
  const Control* c = illum::g3x::scroll("g3x_GetScrollCursor", id);
  if (!c) return 0.0;
  const double v = c->d ? *c->d : static_cast<double>(*c->i);
  double t = (v - c->min) / (c->max - c->min);
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  return std::pow(t, 1.0 / c->mf);  // the cursor of value = min + cursor^mf (max - min)
}

void g3x_SetScrollColor(int id, G3Xcolor col) {
  if (Control* c = illum::g3x::scroll("g3x_SetScrollColor", id)) {
    c->coloured = true;
    c->colour = col;
  }
}

void g3x_SetScrollWidth(int width) {
  state().scrollWidth = width < 3 ? 3 : width > 12 ? 12 : width;
}

int g3x_GetSwitch(void) {
  const int k = state().pressedSwitch;
  state().pressedSwitch = -1;
  return k;
}

int g3x_GetPopUp(void) {
  const int k = state().pressedPopUp;
  state().pressedPopUp = -1;
  return k;
}

bool g3x_CreateSwitch(const char* txt, bool* flag, const char* info) {
  if (!illum::g3x::checkName("g3x_CreateSwitch", txt, flag)) return false;
  Control c{Control::Kind::Switch, txt, info ? info : ""};
  c.flag = flag;
  c.id = state().switches++;
  state().controls.push_back(c);
  return true;
}

int g3x_CreateButton(const char* text, const char* info) {
  if (!text) {
    illum::g3x::warn("g3x_CreateButton: NULL text (button ignored)");
    return -1;
  }
  Control c{Control::Kind::Button, text, info ? info : ""};
  c.id = state().buttons++;
  state().controls.push_back(c);
  return c.id;
}

int g3x_GetButton(void) {
  const int b = state().pressedButton;
  state().pressedButton = -1;
  return b;
}

bool g3x_CreatePopUp(const char* name, void (*action)(void), const char* info) {
  if (!name || !action) {
    illum::g3x::warn(std::string("g3x_CreatePopUp: NULL ") + (name ? "action" : "name") +
                     " (pop-up ignored)");
    return false;
  }
  Control c{Control::Kind::PopUp, name, info ? info : ""};
  c.action = action;
  c.id = state().popups++;
  state().controls.push_back(c);
  return true;
}

bool g3x_SetKeyAction(char key, void (*action)(void), const char* info) {
  if (!action) {
    illum::g3x::warn(std::string("g3x_SetKeyAction: NULL action for key '") + key + "'");
    return false;
  }
  if (illum::g3x::reserved(key)) {
    illum::g3x::warn(std::string("g3x_SetKeyAction: key '") + key + "' is reserved by g3x");
    return false;
  }
  for (const auto& k : state().keys)
    if (k.key == key) {
      illum::g3x::warn(std::string("g3x_SetKeyAction: key '") + key + "' is already used (" +
                       k.info + ")");
      return false;
    }
  state().keys.push_back({key, action, info ? info : ""});
  return true;
}

bool g3x_SetSpecialKeyAction(int key, void (*action)(void), const char* info) {
  const std::string k = "special key " + std::to_string(key);
  if (!action) {
    illum::g3x::warn("g3x_SetSpecialKeyAction: NULL action for " + k);
    return false;
  }
  const bool arrows = key >= GLUT_KEY_LEFT && key <= GLUT_KEY_PAGE_DOWN;
  if (key == GLUT_KEY_F11 || key == GLUT_KEY_F12 || (arrows && !state().parameters.empty())) {
    illum::g3x::warn("g3x_SetSpecialKeyAction: " + k + " is reserved by g3x");
    return false;
  }
  for (const auto& s : state().specialKeys)
    if (s.key == key) {
      illum::g3x::warn("g3x_SetSpecialKeyAction: " + k + " is already used (" + s.info + ")");
      return false;
    }
  state().specialKeys.push_back({key, action, info ? info : ""});
  return true;
}

static bool addParameter(const char* fn, double* d, int* i, const char* name, double step,
                         double min, double max, char mode) {
  if (!d && !i) {
    illum::g3x::warn(std::string(fn) + ": NULL parameter (ignored)");
    return false;
  }
  if (!(max > min) || (mode != '+' && mode != '*') || (mode == '*' && step <= 1.0) ||
      (mode == '+' && step <= 0.0)) {
    illum::g3x::warn(std::string(fn) + ": \"" + (name ? name : "?") +
                     "\" needs min < max and mode '+' (step > 0) or '*' (step > 1) (ignored)");
    return false;
  }
  illum::g3x::ControlParameter p;
  p.name = name ? name : "";
  p.d = d;
  p.i = i;
  p.step = step;
  p.min = min;
  p.max = max;
  p.mode = mode;
  state().parameters.push_back(p);
  return true;
}

bool g3x_SetControlParameter_d(double* p, const char* name, double step, double min, double max,
                               char mode) {
  return addParameter("g3x_SetControlParameter_d", p, nullptr, name, step, min, max, mode);
}

bool g3x_SetControlParameter_i(int* p, const char* name, int step, int min, int max, char mode) {
  return addParameter("g3x_SetControlParameter_i", nullptr, p, name, step, min, max, mode);
}

void g3x_ChangeControlParameter(int key) {
  auto& s = state();
  if (s.parameters.empty()) return;
  if (key == GLUT_KEY_PAGE_UP)
    s.selectedParameter = (s.selectedParameter + 1) % s.parameters.size();
  if (key == GLUT_KEY_PAGE_DOWN)
    s.selectedParameter = (s.selectedParameter + s.parameters.size() - 1) % s.parameters.size();
  illum::g3x::ControlParameter& p = s.parameters[s.selectedParameter];
  double v = p.d ? *p.d : *p.i;
  switch (key) {
    case GLUT_KEY_LEFT:
      v = p.min;
      break;
    case GLUT_KEY_RIGHT:
      v = p.max;
      break;
    case GLUT_KEY_UP:
      v = p.mode == '+' ? v + p.step : v * p.step;
      break;
    case GLUT_KEY_DOWN:
      v = p.mode == '+' ? v - p.step : v / p.step;
      break;
    default:
      break;
  }
  v = v < p.min ? p.min : v > p.max ? p.max : v;
  if (p.d)
    *p.d = v;
  else
    *p.i = static_cast<int>(v < 0 ? v - 0.5 : v + 0.5);
}

}  // extern "C"
