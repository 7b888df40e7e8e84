// Texture sampling: bilinear images with repeat, checkers, waves (the files: io/image_file.cpp).

#include "illum/texture.h"

#include <cmath>

namespace illum {
namespace {

// x modulo 1, in [0, 1); 0 for NaN and infinities (a uv without meaning samples the corner).
float wrap(float x) {
  if (!std::isfinite(x)) return 0.0f;
  const float w = x - std::floor(x);
  return w < 1.0f ? w : 0.0f;  // -1e-9 - floor(-1e-9) rounds to 1
}

glm::vec3 texel(const Image& img, int x, int y) {
  x %= img.width;
  y %= img.height;
  if (x < 0) x += img.width;
  if (y < 0) y += img.height;
  return img.at(x, img.height - 1 - y);  // v = 0 is the bottom row of the picture
}

}  // namespace

glm::vec3 Texture::sample(glm::vec2 uv) const {
  switch (kind) {
    case Kind::None:
      return glm::vec3(1.0f);
    case Kind::Checker: {
      // The parity of floor(u·scale) + floor(v·scale), in floats: an int would overflow for
      // large uv.
      const float i = std::floor(uv.x * scale) + std::floor(uv.y * scale);
      return std::fabs(std::fmod(i, 2.0f)) == 1.0f ? colorB : colorA;
    }
    case Kind::Waves:
      return glm::vec3(height(uv));
    case Kind::Image: {
      const Image& img = *image;
      // Bilinear between the four texel centres around uv (texel centres at (i + 0.5)/w).
      const float x = wrap(uv.x) * img.width - 0.5f, y = wrap(uv.y) * img.height - 0.5f;
      const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
      const float fx = x - x0, fy = y - y0;
      const glm::vec3 a = texel(img, x0, y0), b = texel(img, x0 + 1, y0);
      const glm::vec3 c = texel(img, x0, y0 + 1), d = texel(img, x0 + 1, y0 + 1);
      return (1 - fy) * ((1 - fx) * a + fx * b) + fy * ((1 - fx) * c + fx * d);
    }
  }
  return glm::vec3(1.0f);
}

float Texture::height(glm::vec2 uv) const {
  if (kind == Kind::Waves) {
    const float k = 6.2831853f * scale;
    return std::sin(k * uv.x) * std::sin(k * uv.y);
  }
  const glm::vec3 c = sample(uv);
  return (c.x + c.y + c.z) / 3.0f;
}

glm::vec2 Texture::heightGradient(glm::vec2 uv) const {
  float du = 1.0f / 1024.0f, dv = 1.0f / 1024.0f;
  if (kind == Kind::Image) {
    du = 1.0f / image->width;
    dv = 1.0f / image->height;
  }
  return glm::vec2((height(uv + glm::vec2(du, 0)) - height(uv - glm::vec2(du, 0))) / (2 * du),
                   (height(uv + glm::vec2(0, dv)) - height(uv - glm::vec2(0, dv))) / (2 * dv));
}

}  // namespace illum
