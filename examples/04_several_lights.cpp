// Several lights: ambient once, each light adds its own diffuse term (times its diffuse
// colour) and its own highlight (in its specular colour). Red, green and blue lights.
#include <illum/window/program.h>

int main() {
  illum::Program p("04_several_lights", 400, 300);
  p.lights().clear();
  const glm::vec3 positions[3] = {{6, 0, 3}, {0, 6, 3}, {4, 4, 6}};
  const glm::vec3 colors[3] = {{1, 0.2f, 0.2f}, {0.2f, 1, 0.2f}, {0.3f, 0.3f, 1}};
  for (int i = 0; i < 3; ++i) {
    illum::PointLight l;
    l.position = positions[i];
    l.diffuse = l.specular = colors[i];
    p.lights().push_back(l);
  }
  p.setDraw([](illum::Draw& d) {
    d.material({1, 1, 1}, 0.05f, 0.6f, 0.5f, 0.9f);
    d.sphere({0, 0, 0}, 1.0f);
  });
  return p.run();
}
