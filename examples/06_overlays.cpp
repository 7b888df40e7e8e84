// Unlit overlays: "switch the light off, draw the lines". At one point P of the sphere, the
// vectors of the formula: N (green), w towards the light (yellow), w_r its mirror (magenta),
// and −u towards the eye (cyan); the axes at the origin.
#include <illum/window/program.h>

#include <glm/geometric.hpp>

int main() {
  illum::Program p("06_overlays", 500, 400);
  p.camera().position = {4, 3, 2.5f};
  p.lights()[0].position = {1, 4, 5};
  p.setDraw([&](illum::Draw& d) {
    d.material({0.2f, 0.5f, 1.0f}, 0.1f, 0.6f, 0.5f, 0.8f);
    d.sphere({0, 0, 0}, 1.0f);
    const glm::vec3 P = glm::normalize(glm::vec3(1, 1, 1)), N = P;
    const glm::vec3 w = glm::normalize(p.lights()[0].position - P);
    const glm::vec3 wr = 2.0f * glm::dot(N, w) * N - w;
    const glm::vec3 toEye = glm::normalize(p.camera().position - P);
    d.arrow(P, N, {0.2f, 1, 0.2f});
    d.arrow(P, w, {1, 1, 0.2f});
    d.arrow(P, wr, {1, 0.3f, 1});
    d.arrow(P, toEye, {0.2f, 1, 1});
    d.axes(1.6f);
  });
  return p.run();
}
