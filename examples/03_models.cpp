// The same sphere under the four models: course, opengl (what libg3x draws), phong,
// blinn-phong. The opengl highlight is tinted by the object's colour and larger.
#include <illum/render.h>

#include <string>

int main() {
  illum::Scene scene;
  scene.objects.push_back(illum::Object::sphere({0, 0, 0}, 1.0f, {{1.0f, 0.6f, 0.1f}, 0.1f, 0.5f, 0.5f, 0.5f}));
  for (illum::Model m : {illum::Model::Course, illum::Model::OpenGL, illum::Model::Phong,
                         illum::Model::BlinnPhong}) {
    illum::RenderOptions options;
    options.width = 200;
    options.height = 150;
    options.model = m;
    illum::writePng(illum::to8bit(illum::render(scene, options)),
                    std::string("03_models_") + illum::modelName(m) + ".png");
  }
}
