// G3X_SNAPSHOT=out.png [G3X_FRAMES=N]: a libg3x program without a display (docs/g3x.md,
// "Running"), on the window layer's headless runner: a compatibility context, an 8-bit drawing
// area of the program's size (as a window holds it), init, ctrl, the frames, the PNG.

#include <exception>

#include "illum/window/headless_run.h"
#include "runtime.h"

namespace illum::g3x {

int runHeadless(const char* out) {
  G3xState& s = state();
  try {
    // G3X_FRAMES=N: N times anim + draw; unset or 0: one draw and no anim, the picture libg3x
    // opens with (its animation starts paused).
    const int frames = window::headlessFrames("G3X_FRAMES", 0, 0);
    window::HeadlessRun run;
    run.profile = gl::Profile::Compatibility;
    run.area = gl::ColorFormat::Rgba8;
    run.width = s.width;
    run.height = s.height;
    run.frames = frames > 0 ? frames : 1;
    run.snapshot = out;
    run.start = [&] {
      initialState();
      if (s.init) s.init();
      if (s.ctrl) s.ctrl();
      s.looping = true;
    };
    // A g3x_Quit() from anim or draw ends the run after that step, with the last frame drawn
    // saved (libg3x would exit at once; a grader wants the picture).
    run.frame = [&](int i) {
      if (frames > 0) {
        if (s.anim) s.anim();
        if (s.quit && i > 0) return false;  // quit in anim: the screen shows the previous frame
      }
      drawFrame();
      return !s.quit;
    };
    run.finish = [&] {
      s.looping = false;
      runExit();
    };
    window::runHeadless(run);
    return 0;
  } catch (const std::exception& e) {
    s.looping = false;
    warn(e.what());
    return 1;
  }
}

}  // namespace illum::g3x
