// Image conversion to 8 bits and blitting (the files: io/image_file.cpp).

#include "illum/image.h"

#include <algorithm>
#include <cmath>

namespace illum {

std::uint8_t toByte(float v) {
  // Clamp to [0,1] (model.md §2), then round to the nearest 8-bit value (model.md §7).
  if (!(v > 0.0f)) return 0;  // also maps NaN to 0
  if (v >= 1.0f) return 255;
  return static_cast<std::uint8_t>(std::lround(v * 255.0f));
}

namespace {
float srgbEncode(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}
}  // namespace

Image8 to8bit(const Image& img, bool srgb) {
  Image8 out;
  out.width = img.width;
  out.height = img.height;
  out.rgb.resize(img.pixels.size() * 3);
  for (std::size_t i = 0; i < img.pixels.size(); ++i) {
    const glm::vec3 c = img.pixels[i];
    for (int k = 0; k < 3; ++k) out.rgb[i * 3 + k] = toByte(srgb ? srgbEncode(c[k]) : c[k]);
  }
  return out;
}

void blit(Image& dst, const Image& src, int x, int y) {
  for (int j = 0; j < src.height; ++j) {
    const int yy = y + j;
    if (yy < 0 || yy >= dst.height) continue;
    for (int i = 0; i < src.width; ++i) {
      const int xx = x + i;
      if (xx < 0 || xx >= dst.width) continue;
      dst.at(xx, yy) = src.at(i, j);
    }
  }
}

}  // namespace illum
