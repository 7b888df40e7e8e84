#pragma once
// PNG encoding with zlib, compressed in parallel row bands (each band its own deflate
// segment ending on a byte boundary, as pigz does), so that a 1920x1080 render is written in
// a few tens of milliseconds on all cores.

#include <cstdint>
#include <string>
#include <vector>

namespace illum {

/// The PNG file bytes of an 8-bit RGB image (filter "Up" on every row, zlib level 1).
std::string encodePng(const std::uint8_t* rgb, int width, int height);

}  // namespace illum
