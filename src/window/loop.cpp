// The one window loop (illum/window/loop.h): GLFW's events through the table of actions.

#include "illum/window/loop.h"

#include <epoxy/gl.h>
// GLFW after epoxy.
#include <GLFW/glfw3.h>

#include <cmath>

namespace illum::window {
namespace {
Loop* loopOf(GLFWwindow* w) { return static_cast<Loop*>(glfwGetWindowUserPointer(w)); }
}  // namespace

// The callbacks reach the loop through the window's user pointer (the loop's own).
struct LoopCallbacks {
  static void key(GLFWwindow* w, int key, int, int action, int mods) {
    loopOf(w)->key(key, action, mods);
  }
  static void character(GLFWwindow* w, unsigned c) { loopOf(w)->character(c); }
  static void button(GLFWwindow* w, int button, int action, int) {
    loopOf(w)->button(button, action);
  }
  static void cursor(GLFWwindow* w, double x, double y) { loopOf(w)->cursor(x, y); }
  static void wheel(GLFWwindow* w, double, double dy) { loopOf(w)->wheel(dy); }
};

Loop::Loop(gl::Window& window, Frontend& frontend) : window_(window), frontend_(frontend) {
  GLFWwindow* w = window.handle();
  glfwSetWindowUserPointer(w, this);
  glfwSetKeyCallback(w, LoopCallbacks::key);
  glfwSetCharCallback(w, LoopCallbacks::character);
  glfwSetMouseButtonCallback(w, LoopCallbacks::button);
  glfwSetCursorPosCallback(w, LoopCallbacks::cursor);
  glfwSetScrollCallback(w, LoopCallbacks::wheel);
}

Loop::~Loop() {
  GLFWwindow* w = window_.handle();
  glfwSetKeyCallback(w, nullptr);
  glfwSetCharCallback(w, nullptr);
  glfwSetMouseButtonCallback(w, nullptr);
  glfwSetCursorPosCallback(w, nullptr);
  glfwSetScrollCallback(w, nullptr);
  glfwSetWindowUserPointer(w, nullptr);
}

void Loop::run() {
  while (!window_.shouldClose()) {
    glfwPollEvents();
    if (fullscreen_) {  // here, not in the key callback: between two frames
      window_.toggleFullscreen();
      fullscreen_ = false;
    }
    if (!frontend_.frame(window_)) break;
    window_.swapBuffers();
  }
}

void Loop::dispatch(const Match& m, const Event& e) {
  if (m.action == Action::Quit)
    glfwSetWindowShouldClose(window_.handle(), GLFW_TRUE);
  else if (m.action == Action::Fullscreen)
    fullscreen_ = true;
  else
    frontend_.onAction(m.action, e);
}

void Loop::key(int key, int action, int mods) {
  if (action == GLFW_RELEASE) return;
  repeat_ = action == GLFW_REPEAT;  // GLFW sends the key's character right after this
  if (frontend_.keyboardCaptured()) return;
  Match m;
  if (findKey(key, (mods & GLFW_MOD_CONTROL) != 0, frontend_.frontEnd(), m)) {
    if (!repeat_ || m.repeats) dispatch(m, Event{pointer_.x, pointer_.y});
    return;
  }
  frontend_.onOtherKey(key, mods, repeat_);
}

void Loop::character(unsigned c) {
  if (frontend_.keyboardCaptured()) return;
  Match m;
  if (findChar(c, frontend_.frontEnd(), m)) {
    if (!repeat_ || m.repeats) dispatch(m, Event{pointer_.x, pointer_.y});
    return;
  }
  // The character of a key the table binds (SPACE's ' ') was the key's.
  if (c < 128 && findKey(static_cast<int>(c), false, frontend_.frontEnd(), m)) return;
  frontend_.onOtherChar(c);
}

// Where the motion events left the pointer: querying it at a press would skip moves that a
// loaded machine has not handled yet, and shorten the drag. Queried only before the first one.
void Loop::pointerNow() {
  if (!pointer_.known) glfwGetCursorPos(window_.handle(), &pointer_.x, &pointer_.y);
}

void Loop::button(int button, int action) {
  pointerNow();
  const double x = pointer_.x, y = pointer_.y;
  const bool down = action == GLFW_PRESS;
  if (down && frontend_.mouseCaptured(x, y)) return;  // a release always ends a drag
  const unsigned fe = frontend_.frontEnd();
  Match m;
  if (button == GLFW_MOUSE_BUTTON_LEFT) {
    if (!down && pointer_.left && !pointer_.dragged && findMouse(Input::Click, button, fe, m))
      dispatch(m, Event{x, y});
    pointer_.left = down;
  } else if (button == GLFW_MOUSE_BUTTON_MIDDLE) {
    pointer_.middle = down;
  }
  if (!down) return;
  pointer_.pressX = x;
  pointer_.pressY = y;
  pointer_.dragged = false;
  if (findMouse(Input::Press, button, fe, m)) dispatch(m, Event{x, y});
  frontend_.onPress(button, x, y);
}

void Loop::cursor(double x, double y) {
  Event e{x, y, static_cast<float>(x - pointer_.x), static_cast<float>(y - pointer_.y)};
  pointer_.x = x;
  pointer_.y = y;
  pointer_.known = true;
  const bool dragging = pointer_.left || pointer_.middle;
  frontend_.onMove(x, y, dragging);
  if (!dragging) return;
  // A click moves less than 3 pixels (Manhattan) from its press.
  if (std::abs(x - pointer_.pressX) + std::abs(y - pointer_.pressY) > 2.0) pointer_.dragged = true;
  Match m;
  const int held = pointer_.left ? GLFW_MOUSE_BUTTON_LEFT : GLFW_MOUSE_BUTTON_MIDDLE;
  if (findMouse(Input::Drag, held, frontend_.frontEnd(), m)) dispatch(m, e);
}

void Loop::wheel(double steps) {
  pointerNow();
  if (frontend_.mouseCaptured(pointer_.x, pointer_.y)) return;
  Match m;
  Event e{pointer_.x, pointer_.y};
  e.steps = steps;
  if (findMouse(Input::Wheel, 0, frontend_.frontEnd(), m)) dispatch(m, e);
}

}  // namespace illum::window
