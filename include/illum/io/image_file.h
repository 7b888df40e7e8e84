#pragma once
// Image files: PNG and JPEG written atomically, and images read with their size checked
// before decoding (textures, libg3x's g3x_ImageRead and g3x_PnmRead).

#include <cstdint>
#include <cstdio>
#include <string>

#include "illum/image.h"
#include "illum/texture.h"

namespace illum {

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

/// Loads an image texture with readImageFile; throws InputError (`path: reason`) when it
/// cannot be read.
Texture loadImageTexture(const std::string& path);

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
