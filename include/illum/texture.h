#pragma once
// Textures for the ray tracer: an image (PNG/JPEG) or a procedural pattern, sampled at uv
// coordinates. (0,0) is the image's bottom-left corner and uv repeat outside [0,1], as in
// OpenGL. Values are used as they are (no gamma), like every colour in illum.

#include <cstdint>
#include <cstdio>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <string>

#include "illum/image.h"

namespace illum {

/// A colour or height source over uv space.
struct Texture {
  enum class Kind {
    None,     ///< no texture
    Image,    ///< an image file, bilinear, repeating
    Checker,  ///< squares of two colours, `scale` per unit of uv
    Waves,    ///< the height sin(2π f u)·sin(2π f v) (bump maps), f = `scale`
  };
  Kind kind = Kind::None;
  std::shared_ptr<const Image> image;  ///< Kind::Image: linear floats in [0,1]
  std::string path;                    ///< where the image came from (messages)
  float scale = 8.0f;                  ///< squares or waves per unit of uv (default 8)
  glm::vec3 colorA{1.0f}, colorB{0.0f};  ///< the checker's two colours (default white, black)

  bool present() const { return kind != Kind::None; }
  /// The colour at uv.
  glm::vec3 sample(glm::vec2 uv) const;
  /// The height at uv: the colour's mean for images and checkers, the waves' value otherwise.
  float height(glm::vec2 uv) const;
  /// ∂height/∂u and ∂height/∂v by central differences one texel apart (1/1024 of uv for
  /// procedural patterns).
  glm::vec2 heightGradient(glm::vec2 uv) const;
};

/// Loads an image texture with readImageFile; throws InputError (`path: reason`) when it
/// cannot be read.
Texture loadImageTexture(const std::string& path);

// --- Image files: textures, and libg3x's g3x_ImageRead and g3x_PnmRead ----------------------

/// The largest image file read: 16384 pixels on a side (2^28 pixels, 768 MiB in 8 bits, 3 GiB as
/// a float texture). A larger one is refused from its header, before anything is decoded.
constexpr int kMaxImageSide = 16384;

/// Reads an image file (PNG, JPEG, BMP, GIF, TGA, PSD, HDR, PIC, binary PNM P5/P6: what
/// stb_image reads) into 8-bit RGB. Reads only a regular file, and decodes it only once its
/// header gives a size of 1 to kMaxImageSide pixels a side and, for PNM, a maximum value of 1
/// to 65535 and as many bytes of pixels as the size needs. Throws InputError (`path: reason`,
/// `path:line: reason` for PNM headers) for anything else, corrupt or truncated data included.
Image8 readImageFile(const std::string& path);

/// The header of a Netpbm image (netpbm.sourceforge.net/doc/pnm.html).
struct PnmHeader {
  char kind = 0;              ///< '1' to '6' (P1 to P6)
  int width = 0, height = 0;  ///< 1 to kMaxImageSide each
  int maxValue = 1;           ///< 1 to 65535; 1 for the bitmaps P1 and P4
  int dataLine = 1;           ///< the line the pixels start on, for messages about P1 to P3
};

/// Reads the header of a PNM file from `f`, positioned at its start, and leaves `f` at the
/// first byte of the pixels. Throws InputError (`path:line: reason`) when it is not a PNM
/// header or its size or maximum value is out of the ranges above.
PnmHeader readPnmHeader(std::FILE* f, const std::string& path);

/// The fewest bytes the pixels of `h` take: exactly that for the binary kinds P4 to P6, one a
/// value for P1 (digits need no spaces), two a value but the last for P2 and P3.
std::uint64_t pnmMinDataBytes(const PnmHeader& h);

}  // namespace illum
