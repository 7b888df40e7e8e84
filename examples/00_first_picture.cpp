// The first lit picture: a red sphere of the course's model, seen and lit from (5,5,5).
#include <illum/cpu/render.h>
#include <illum/io/image_file.h>

int main() {
  illum::Scene scene;  // default camera and light at (5,5,5), course model
  illum::Material red({1, 0, 0}, /*ambi*/ 0.1f, /*diff*/ 0.5f, /*spec*/ 0.5f, /*shine*/ 0.8f);
  scene.objects.push_back(illum::Object::sphere({0, 0, 0}, 1.0f, red));
  illum::Image image = illum::render(scene, {/*width*/ 400, /*height*/ 300});
  illum::writePng(illum::to8bit(image), "00_first_picture.png");
}
