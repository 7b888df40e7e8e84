// ② + diffuse (Lambert): diff × (N·w) × Col^Ω brightest where the light is at the zenith,
// fading to the horizon; the light here is off to the left, so the right side is dark.
#include <illum/window/program.h>

int main() {
  illum::Program p("02_diffuse", 400, 300);
  p.lights()[0].position = {6.0f, -2.0f, 4.0f};
  p.setDraw([](illum::Draw& d) {
    d.material({0.2f, 0.5f, 1.0f}, 0.1f, 0.8f, 0.0f, 0.0f);
    d.sphere({0, 0, 0}, 1.0f);
  });
  return p.run();
}
