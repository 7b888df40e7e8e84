#pragma once
// Float RGB images and their 8-bit conversion (clamp, then round to nearest); files:
// io/image_file.h.

#include <cstdint>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace illum {

/// A linear float RGB image, row 0 at the top.
struct Image {
  int width = 0, height = 0;
  std::vector<glm::vec3> pixels;

  Image() = default;
  Image(int w, int h, glm::vec3 fill = glm::vec3(0.0f))
      : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}
  glm::vec3& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  const glm::vec3& at(int x, int y) const {
    return pixels[static_cast<std::size_t>(y) * width + x];
  }
};

/// An 8-bit RGB image, row 0 at the top.
struct Image8 {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< 3 bytes per pixel
  const std::uint8_t* at(int x, int y) const {
    return &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
  }
};

/// One channel to 8 bits: clamp to [0,1], then round to the nearest of 0..255 (model.md §7).
std::uint8_t toByte(float v);
/// The image in 8 bits; `srgb` applies the sRGB transfer curve first (default off).
Image8 to8bit(const Image& img, bool srgb = false);
/// Places `src` into `dst` with its top-left corner at (x, y) (clipped).
void blit(Image& dst, const Image& src, int x, int y);

}  // namespace illum
