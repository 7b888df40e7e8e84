#pragma once
// The one window loop of the front ends (the viewer, the program API, the libg3x layer): it
// polls GLFW's events, turns them into the actions of the table (illum/window/actions.h) —
// key repeat as the table says, the pointer as the motion events give it, drags, clicks and
// the wheel —, does Quit and Fullscreen itself, and has the front end draw each frame.

#include "illum/window/actions.h"
#include "illum/window/window.h"

namespace illum::window {

/// Where the pointer is, in window pixels from the top left, and what a drag or the wheel
/// moved, for an action.
struct Event {
  double x = 0, y = 0;   ///< the pointer
  float dx = 0, dy = 0;  ///< Drag: the motion since the last event, in pixels
  double steps = 0;      ///< Wheel: steps up (> 0) or down
};

/// A front end driven by Loop: what it does with the table's actions, the inputs the table
/// leaves to it, and one frame.
class Frontend {
 public:
  virtual ~Frontend() = default;
  /// Its column of the table (a FrontEnd bit).
  virtual unsigned frontEnd() const = 0;
  /// An action of the table (all but Quit and Fullscreen, which the loop does).
  virtual void onAction(Action action, const Event& event) = 0;
  /// A key the table does not bind for it (GLFW key and mods; `repeat` for a held key).
  virtual void onOtherKey(int key, int mods, bool repeat) { (void)key, (void)mods, (void)repeat; }
  /// A character the table does not bind for it.
  virtual void onOtherChar(unsigned codepoint) { (void)codepoint; }
  /// A mouse button pressed in the view (after the table's Press action, if any).
  virtual void onPress(int button, double x, double y) { (void)button, (void)x, (void)y; }
  /// The pointer moved (`dragging`: with the left or middle button held).
  virtual void onMove(double x, double y, bool dragging) { (void)x, (void)y, (void)dragging; }
  /// True while its UI takes the keyboard (the table's keys are not looked at then).
  virtual bool keyboardCaptured() const { return false; }
  /// True when a press or the wheel at (x, y) belongs to its UI rather than to the view.
  virtual bool mouseCaptured(double x, double y) const { return (void)x, (void)y, false; }
  /// Draws one frame into the window, before the loop swaps the buffers; false ends the loop
  /// (without a swap).
  virtual bool frame(gl::Window& window) = 0;
};

/// The loop of one window and one front end.
class Loop {
 public:
  /// Installs the window's input callbacks; a UI toolkit installed after it chains to them.
  Loop(gl::Window& window, Frontend& frontend);
  ~Loop();
  Loop(const Loop&) = delete;
  Loop& operator=(const Loop&) = delete;
  /// Runs until the window is asked to close (Quit, the window's close button) or frame()
  /// returns false: poll the events, toggle full screen if asked, frame(), swap.
  void run();

 private:
  friend struct LoopCallbacks;
  struct Pointer {
    double x = 0, y = 0;
    bool known = false;  // x, y come from a motion event
    bool left = false, middle = false, dragged = false;
    double pressX = 0, pressY = 0;
  };
  void dispatch(const Match& m, const Event& e);
  void key(int key, int action, int mods);
  void character(unsigned codepoint);
  void button(int button, int action);
  void cursor(double x, double y);
  void wheel(double steps);
  void pointerNow();

  gl::Window& window_;
  Frontend& frontend_;
  Pointer pointer_;
  bool repeat_ = false;  // the last key event was a held key's repeat (its character follows)
  bool fullscreen_ = false;
};

}  // namespace illum::window
