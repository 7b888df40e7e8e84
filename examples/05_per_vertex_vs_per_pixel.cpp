// Per vertex (Gouraud, as fixed-function OpenGL and libg3x draw) against per pixel, on the
// same coarse sphere (16 segments): the per-vertex highlight is smeared over whole facets,
// or missed when it falls between vertices.
#include <illum/window/program.h>

#include <illum/primitives.h>

int main() {
  illum::Program p("05_per_vertex_vs_per_pixel", 600, 300);
  const illum::Mesh coarse = illum::makeSphere(1.0f, 16);
  p.camera().position = {0, -7, 2};
  p.lights()[0].position = {2, -6, 5};
  p.setDraw([&](illum::Draw& d) {
    d.material({0.2f, 0.5f, 1.0f}, 0.1f, 0.6f, 0.6f, 0.9f);
    d.shading(illum::gl::Shading::PerVertex);
    d.pushMatrix();
    d.translate({-1.3f, 0, 0});
    d.mesh(coarse);  // left: per vertex
    d.popMatrix();
    d.shading(illum::gl::Shading::PerPixel);
    d.translate({1.3f, 0, 0});
    d.mesh(coarse);  // right: per pixel
  });
  return p.run();
}
