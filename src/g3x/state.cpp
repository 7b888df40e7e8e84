// The libg3x layer's one state object (state.h) and its accessor, libg3x's defaults, the exit
// function run once, and libg3x's kind of message.

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "runtime.h"

namespace illum::g3x {
namespace {

// G3X_COMPAT: "6d" or unset; anything else is said and ignored.
bool readCompat() {
  const char* c = std::getenv("G3X_COMPAT");
  if (!c || !*c) return false;
  if (std::strcmp(c, "6d") == 0) return true;
  warn(std::string("G3X_COMPAT must be \"6d\" (or unset), got \"") + c + "\"; ignored");
  return false;
}

}  // namespace

G3xState::G3xState() {
  cam.pos = &camPos;  // the camera's points are ours until g3x_SetCameraTracking
  cam.tar = &camTar;
  compat6d = readCompat();
}

G3xState& state() {
  static G3xState s;
  return s;
}

void warn(const std::string& what) { std::fprintf(stderr, "[g3x] %s\n", what.c_str()); }

bool compat6d() { return state().compat6d; }

void defaults(G3xState& s) {
  // libg3x's InitWindow: camera θ = φ = π/4, dist 10 (its position stays (5,5,5) until the
  // first move, as in libg3x), gluPerspective(20°, w/h, 0.1, 100); the light at
  // (π/4, π/4, 10) ≈ (5, 5, 7.07), white, steps 0.125.
  s.camPos = G3Xpoint{5, 5, 5};
  s.camTar = G3Xpoint{0, 0, 0};
  s.cam.upv = G3Xvector{0, 0, 1};
  s.cam.theta = s.cam.phi = 0.25 * 3.14159265358979323846;
  s.cam.dist = 10.0;
  s.cam.near = 20.0;
  s.cam.far = 100.0;
  s.cam.open = 0.1;
  g3x_SetLightSpheric(0.25 * 3.14159265358979323846, 0.25 * 3.14159265358979323846, 10.0);
  s.light.ambi = s.light.diff = s.light.spec = G3Xcolor{1, 1, 1, 0};
  s.light.dx = s.light.dy = s.light.dz = 0.125;
}

// The program's exit function, once: at the end of the loop, from g3x_Quit, or (as libg3x 6e,
// which registers it with atexit) when the program calls exit() itself.
void runExit() {
  G3xState& s = state();
  if (s.exitDone || !s.exit) return;
  s.exitDone = true;
  s.exit();
}

}  // namespace illum::g3x
