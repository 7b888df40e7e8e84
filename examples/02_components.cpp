// The three terms of the model one at a time: ambient, diffuse, specular, then the sum.
#include <illum/render.h>

#include <string>

int main() {
  illum::Scene scene;
  scene.objects.push_back(illum::Object::sphere({0, 0, 0}, 1.0f, {{0.2f, 0.5f, 1.0f}, 0.1f, 0.6f, 0.5f, 0.8f}));
  const char* names[] = {"ambient", "diffuse", "specular", "sum"};
  const int masks[] = {illum::Ambient, illum::Diffuse, illum::Specular, illum::AllComponents};
  for (int k = 0; k < 4; ++k) {
    illum::RenderOptions options;
    options.width = 200;
    options.height = 150;
    options.components = masks[k];  // switch terms off with the component mask
    illum::writePng(illum::to8bit(illum::render(scene, options)),
                    std::string("02_components_") + names[k] + ".png");
  }
}
