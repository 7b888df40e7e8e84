// ③ + specular: spec × shine × (−u·w_r)^(1/(1−shine)) in the light's colour. Four spheres,
// shine = 0.2, 0.5, 0.8, 0.99 from left to right: the highlight shrinks and sharpens.
#include <illum/window/program.h>

#include <glm/geometric.hpp>

int main() {
  illum::Program p("03_specular", 800, 300);
  p.setDraw([](illum::Draw& d) {
    const glm::vec3 across = glm::normalize(glm::vec3(-1, 1, 0));  // left to right on screen
    const float shines[4] = {0.2f, 0.5f, 0.8f, 0.99f};
    for (int k = 0; k < 4; ++k) {
      d.material({0.85f, 0.25f, 0.15f}, 0.1f, 0.5f, 0.5f, shines[k]);
      d.sphere((-3.75f + 2.5f * k) * across, 1.0f);
    }
  });
  return p.run();
}
