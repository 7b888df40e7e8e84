#pragma once
// Float RGB images, their 8-bit conversion (clamp, then round to nearest) and PNG output.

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

/// One channel to 8 bits: clamp to [0,1], then round to the nearest of 0..255 (SPEC §7).
std::uint8_t toByte(float v);
/// The image in 8 bits; `srgb` applies the sRGB transfer curve first (default off).
Image8 to8bit(const Image& img, bool srgb = false);
/// Writes a PNG atomically (temporary file in the same folder, then rename); throws
/// InputError if the file cannot be written. Nothing is left behind on failure.
void writePng(const Image8& img, const std::string& path);
/// Writes a JPEG (quality 1..100, default 95) atomically, like writePng.
void writeJpeg(const Image8& img, const std::string& path, int quality = 95);
/// Writes `bytes` to `path` atomically, like writePng (any file format); throws InputError.
void writeFileAtomically(const std::string& path, const std::string& bytes);
/// Reads a PNG (or any format stb_image reads, PNM) into 8-bit RGB, as readImageFile
/// (texture.h) checks it; throws InputError (`path: cannot read image: reason`).
Image8 readImage8(const std::string& path);

/// Places `src` into `dst` with its top-left corner at (x, y) (clipped).
void blit(Image& dst, const Image& src, int x, int y);

}  // namespace illum
