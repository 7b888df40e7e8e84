// The course's figures, made by illum itself (docs/illumination.md shows them).

#include "illum/cpu/figures.h"

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

#include "illum/io/text.h"
#include "illum/shading/shading.h"

namespace illum {
namespace {

const float kShines[4] = {0.2f, 0.5f, 0.8f, 0.99f};

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace

Scene shineFigureScene() {
  // Four unit spheres in a row across the view from (5,5,5), i.e. along (-1,1,0)/√2, 2.5

  Scene s;
  const glm::vec3 across = glm::normalize(glm::vec3(-1.0f, 1.0f, 0.0f));  // left to right on screen
  for (int k = 0; k < 4; ++k) {
    const Material m(glm::vec3(0.85f, 0.25f, 0.15f), 0.1f, 0.5f, 0.5f, kShines[k], 0.0f);
    Object o = Object::sphere((-3.75f + 2.5f * k) * across, 1.0f, m);
    o.name = "shine " + format("%.2g", kShines[k]);
    s.objects.push_back(o);
  }
  return s;
}

Image shineFigure(const RenderOptions& options) {
  const Scene s = shineFigureScene();
  Image img = render(s, options);
  // Label each sphere just under its silhouette: "shine = 0.2" and its exponent.
  const float size = std::max(12.0f, options.height / 22.0f);
  for (int k = 0; k < 4; ++k) {
    const glm::vec3 c(s.objects[k].worldFromObject[3]);
    float x = 0, y = 0, xb = 0, yb = 0;
    s.camera.project(c, options.width, options.height, x, y);
    glm::vec3 r, u, f;
    s.camera.basis(r, u, f);
    s.camera.project(c - 1.0f * u, options.width, options.height, xb, yb);
    const float base = yb + 1.6f * size;
    drawText(img, "shine = " + format("%.2g", kShines[k]), x, base, size, glm::vec3(1.0f), 1);
    drawText(img, "exponent " + format("%.3g", glsl::illum_course_exponent(kShines[k])), x,
             base + 1.2f * size, 0.8f * size, glm::vec3(0.75f), 1);
  }
  drawText(img, "diff = spec = 0.5, ambi = 0.1: lit and seen from (5,5,5)", 0.5f * options.width,
           1.5f * size, size, glm::vec3(0.9f), 1);
  return img;
}

Image decomposition(const Scene& scene, const RenderOptions& options) {
  const char* labels[4] = {"\u2460 ambient", "\u2461 + diffuse", "\u2462 + specular", "= sum"};
  const int masks[4] = {Ambient, Diffuse, Specular, AllComponents};
  Image out(options.width * 4, options.height);
  const float size = std::max(12.0f, options.height / 16.0f);
  for (int k = 0; k < 4; ++k) {
    RenderOptions o = options;
    o.components = masks[k] & options.components;
    Image panel = render(scene, o);
    drawText(panel, labels[k], 0.5f * options.width, options.height - 0.6f * size, size,
             glm::vec3(1.0f), 1);
    blit(out, panel, k * options.width, 0);
    if (k > 0)
      fillRect(out, k * options.width, 0, k * options.width + 1, options.height, glm::vec3(0.5f));
  }
  return out;
}

Image falloffPlot(int width, int height) {
  Image img(width, height, glm::vec3(1.0f));
  const float left = 0.12f * width, right = 0.96f * width;
  const float top = 0.1f * height, bottom = 0.85f * height;
  const float size = std::max(11.0f, height / 28.0f);
  const glm::vec3 black(0.0f), grey(0.85f);
  auto X = [&](float deg) { return left + (right - left) * deg / 90.0f; };
  auto Y = [&](float v) { return bottom - (bottom - top) * v; };
  for (int d = 0; d <= 90; d += 15) {
    drawLine(img, X(d), top, X(d), bottom, 1.0f, grey);
    drawText(img, std::to_string(d) + "\u00b0", X(d), bottom + 1.3f * size, size, black, 1);
  }
  for (int k = 0; k <= 4; ++k) {
    const float v = 0.25f * k;
    drawLine(img, left, Y(v), right, Y(v), 1.0f, grey);
    drawText(img, format("%.2f", v), left - 0.4f * size, Y(v) + 0.35f * size, size, black, 2);
  }
  drawLine(img, left, bottom, right, bottom, 1.5f, black);
  drawLine(img, left, top, left, bottom, 1.5f, black);
  drawText(img, "angle between -u and w_r", 0.5f * (left + right), bottom + 2.7f * size, size,
           black, 1);
  drawText(img, "(-u\u00b7w_r)^(1/(1-shine)), the course's highlight falloff",
           0.5f * (left + right), top - 0.8f * size, size, black, 1);
  const glm::vec3 colors[4] = {
      {0.85f, 0.2f, 0.15f}, {0.9f, 0.6f, 0.0f}, {0.15f, 0.55f, 0.2f}, {0.2f, 0.3f, 0.85f}};
  for (int k = 0; k < 4; ++k) {
    float px = 0, py = 0;
    for (int s = 0; s <= 360; ++s) {
      const float deg = 90.0f * s / 360.0f;
      const float v = glsl::illum_course_highlight(std::cos(glm::radians(deg)), kShines[k]);
      const float x = X(deg), y = Y(v);
      if (s > 0) drawLine(img, px, py, x, y, 2.5f, colors[k]);
      px = x;
      py = y;
    }
    const float ly = top + (0.8f + 1.4f * k) * size;
    drawLine(img, X(50.0f), ly - 0.3f * size, X(50.0f) + 1.5f * size, ly - 0.3f * size, 2.5f,
             colors[k]);
    drawText(img,
             "shine " + format("%.2g", kShines[k]) + "  (exponent " +
                 format("%.3g", glsl::illum_course_exponent(kShines[k])) + ")",
             X(50.0f) + 2.0f * size, ly, size, black, 0);
  }
  return img;
}

}  // namespace illum
