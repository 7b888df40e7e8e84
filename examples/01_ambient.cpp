// ① Ambient alone: every point of the sphere gets ambi × Col^Ω, so the sphere is a flat
// disc — its 3D shape is invisible (the source's first component).
#include <illum/window/program.h>

int main() {
  illum::Program p("01_ambient", 400, 300);
  p.setDraw([](illum::Draw& d) {
    d.material({0.2f, 0.5f, 1.0f}, /*ambi*/ 0.5f, /*diff*/ 0.0f, /*spec*/ 0.0f, /*shine*/ 0.0f);
    d.sphere({0, 0, 0}, 1.0f);
  });
  return p.run();
}
