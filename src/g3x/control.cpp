// libg3x's controls (scrollbars, switches, buttons, pop-ups) and key actions, bound to the
// program's variables by pointer; drawn by the window as panel widgets.

#include <epoxy/gl.h>

#include <cstring>

#include "state.h"

namespace illum::g3x {
namespace {

// The keys libg3x keeps for itself (its own actions).
bool reserved(char key) {
  return key == 27 || key == ' ' || key == '\t' || key == '?' || std::strchr("xXyYzZ", key) != nullptr;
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
  state().controls.push_back(c);
  return static_cast<int>(state().controls.size()) - 1;
}

}  // namespace
}  // namespace illum::g3x

using illum::g3x::Control;
using illum::g3x::state;

extern "C" {

int g3x_CreateScrollh_d(const char* name, double* prm, double min, double max, double mf, const char* info) {
  return illum::g3x::addScroll("g3x_CreateScrollh_d", Control::Kind::ScrollH, name, prm, nullptr, min, max, mf, info);
}
int g3x_CreateScrollh_i(const char* name, int* prm, int min, int max, double mf, const char* info) {
  return illum::g3x::addScroll("g3x_CreateScrollh_i", Control::Kind::ScrollH, name, nullptr, prm, min, max, mf, info);
}
int g3x_CreateScrollv_d(const char* name, double* prm, double min, double max, double mf, const char* info) {
  return illum::g3x::addScroll("g3x_CreateScrollv_d", Control::Kind::ScrollV, name, prm, nullptr, min, max, mf, info);
}
int g3x_CreateScrollv_i(const char* name, int* prm, int min, int max, double mf, const char* info) {
  return illum::g3x::addScroll("g3x_CreateScrollv_i", Control::Kind::ScrollV, name, nullptr, prm, min, max, mf, info);
}

bool g3x_CreateSwitch(const char* txt, bool* flag, const char* info) {
  if (!illum::g3x::checkName("g3x_CreateSwitch", txt, flag)) return false;
  Control c{Control::Kind::Switch, txt, info ? info : ""};
  c.flag = flag;
  state().controls.push_back(c);
  return true;
}

int g3x_CreateButton(const char* text, const char* info) {
  if (!text) {
    illum::g3x::warn("g3x_CreateButton: NULL text (button ignored)");
    return -1;
  }
  state().controls.push_back(Control{Control::Kind::Button, text, info ? info : ""});
  return static_cast<int>(state().controls.size()) - 1;
}

int g3x_GetButton(void) {
  const int b = state().pressedButton;
  state().pressedButton = -1;
  return b;
}

bool g3x_CreatePopUp(const char* name, void (*action)(void), const char* info) {
  if (!name || !action) {
    illum::g3x::warn(std::string("g3x_CreatePopUp: NULL ") + (name ? "action" : "name") + " (pop-up ignored)");
    return false;
  }
  Control c{Control::Kind::PopUp, name, info ? info : ""};
  c.action = action;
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
      illum::g3x::warn(std::string("g3x_SetKeyAction: key '") + key + "' is already used (" + k.info + ")");
      return false;
    }
  state().keys.push_back({key, action, info ? info : ""});
  return true;
}

}  // extern "C"
