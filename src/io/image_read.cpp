// Image files read (textures, libg3x's g3x_ImageRead and g3x_PnmRead), checked before
// stb_image decodes them (illum/io/image_file.h). Portable: the web page compiles this file
// too (web/CMakeLists.txt), with stb_image and the POSIX stat and stdio calls alone.

#include "illum/io/image_file.h"

#include <stb_image.h>
#include <sys/stat.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "illum/error.h"
#include "input_file.h"

namespace illum {

Image8 readImage8(const std::string& path) {
  // The checked reader (texture.h): regular files only, the size bounded before decoding.
  return readImageFile(path);
}

Texture loadImageTexture(const std::string& path) {
  const Image8 img8 = readImageFile(path);
  auto img = std::make_shared<Image>(img8.width, img8.height);
  for (std::size_t i = 0; i < img->pixels.size(); ++i)
    img->pixels[i] = glm::vec3(img8.rgb[i * 3], img8.rgb[i * 3 + 1], img8.rgb[i * 3 + 2]) / 255.0f;
  Texture t;
  t.kind = Texture::Kind::Image;
  t.image = std::move(img);
  t.path = path;
  return t;
}

// --- Image files -------------------------------------------------------------------------
//
// stb_image decodes what it is given: it allocates what a header declares (up to 2^24 pixels a
// side), reads a negative PNM size as an empty image, a maximum value of 0 as valid, a
// truncated PNM as complete (black), and overruns its buffer on 16-bit PNM. So PNM is read
// here, and for the other formats the size is taken from the header first (our own reading
// for PNG, stbi_info for the others) and checked before stb_image decodes them.

namespace {

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

// The most pixels a byte of an image file can encode, compressed (see readImageFile).
constexpr std::uint64_t kMaxPixelsPerByte = 2048;

std::string sizeText(long long w, long long h) {
  return std::to_string(w) + " x " + std::to_string(h);
}

// Refuses a size out of 1..kMaxImageSide a side.
void checkImageSize(const std::string& path, long long w, long long h) {
  if (w < 1 || h < 1)
    throw InputError(path + ": the image is " + sizeText(w, h) + " pixels, an empty image");
  if (w > kMaxImageSide || h > kMaxImageSide)
    throw InputError(path + ": the image is " + sizeText(w, h) + " pixels, larger than the " +
                     sizeText(kMaxImageSide, kMaxImageSide) + " accepted");
}

// stb_image's reason for a failure, made printable: it has been seen to be a bare newline.
std::string stbReason() {
  const char* r = stbi_failure_reason();
  std::string out;
  for (const char* c = r ? r : ""; *c && out.size() < 60; ++c)
    if (std::isprint(static_cast<unsigned char>(*c))) out += *c;
  return out.empty() ? "no reason given" : out;
}

// A PNG's size, from its IHDR chunk (bytes 16 to 23, big-endian): stbi_info reports a PNG
// that it finds too large as "unknown image type".
bool pngSize(const unsigned char* b, std::size_t n, long long& w, long long& h) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (n < 24 || std::memcmp(b, kSignature, 8) != 0 || std::memcmp(b + 12, "IHDR", 4) != 0)
    return false;
  const auto be32 = [](const unsigned char* p) {
    return static_cast<long long>(p[0]) << 24 | p[1] << 16 | p[2] << 8 | p[3];
  };
  w = be32(b + 16);
  h = be32(b + 20);
  return true;
}

// The next character of a PNM header, counting lines.
int pnmGet(std::FILE* f, int& line) {
  const int c = std::fgetc(f);
  if (c == '\n') ++line;
  return c;
}

// The next number of a PNM header (comments from '#' to the end of a line skipped), or a
// message naming `what`; `at` is set to its line. The single blank after it is consumed, as
// the format says.
int pnmNumber(std::FILE* f, const std::string& path, int& line, const char* what, long lo, long hi,
              int& at) {
  int c = pnmGet(f, line);
  for (;;) {
    if (c == '#') {
      while (c != EOF && c != '\n') c = pnmGet(f, line);
    } else if (c == EOF || !std::isspace(c)) {
      break;
    }
    c = pnmGet(f, line);
  }
  at = line;
  std::string word;
  while (c != EOF && !std::isspace(c) && c != '#' && word.size() < 24) {
    word += static_cast<char>(c);
    c = pnmGet(f, line);
  }
  if (c == '#') std::ungetc(c, f);
  long long v = 0;  // 64 bits on the web too (wasm32 has a 32-bit long)
  bool digits = !word.empty();
  for (char d : word) {
    if (d < '0' || d > '9') {
      digits = false;
      break;
    }
    v = v > 100000000000LL ? v : v * 10 + (d - '0');
  }
  const std::string place = path + ":" + std::to_string(at) + ": ";
  if (word.empty()) throw InputError(place + "the header ends before the " + what);
  if (!digits) {
    std::string shown;
    for (char d : word) shown += std::isprint(static_cast<unsigned char>(d)) ? d : '?';
    throw InputError(place + "the " + what + " must be a whole number, got \"" + shown + "\"");
  }
  if (v < lo || v > hi)  // `word` as written: v saturates
    throw InputError(place + "the " + what + " must be " + std::to_string(lo) + " to " +
                     std::to_string(hi) + ", got " + word);
  return static_cast<int>(v);
}

}  // namespace

PnmHeader readPnmHeader(std::FILE* f, const std::string& path) {
  PnmHeader h;
  int line = 1;
  const int p = pnmGet(f, line), k = pnmGet(f, line);
  if (p != 'P' || k < '1' || k > '6')
    throw InputError(path + ": not a PNM image (it must start with P1 to P6)");
  h.kind = static_cast<char>(k);
  // The size limit is checked on the pair, to name both in the message.
  int at = 1;
  h.width = pnmNumber(f, path, line, "width", 1, 1000000000, at);
  h.height = pnmNumber(f, path, line, "height", 1, 1000000000, at);
  if (h.width > kMaxImageSide || h.height > kMaxImageSide)
    throw InputError(path + ":" + std::to_string(at) + ": the image is " +
                     sizeText(h.width, h.height) + " pixels, larger than the " +
                     sizeText(kMaxImageSide, kMaxImageSide) + " accepted");
  if (h.kind != '1' && h.kind != '4')
    h.maxValue = pnmNumber(f, path, line, "maximum value", 1, 65535, at);
  h.dataLine = line;
  return h;
}

std::uint64_t pnmMinDataBytes(const PnmHeader& h) {
  const std::uint64_t w = static_cast<std::uint64_t>(h.width),
                      ht = static_cast<std::uint64_t>(h.height);
  const std::uint64_t sample = h.maxValue > 255 ? 2 : 1;
  switch (h.kind) {
    case '1':
      return w * ht;
    case '2':
      return 2 * w * ht - 1;
    case '3':
      return 2 * 3 * w * ht - 1;
    case '4':
      return (w + 7) / 8 * ht;
    case '5':
      return w * ht * sample;
    default:
      return 3 * w * ht * sample;
  }
}

namespace {

// P5 and P6, read here rather than by stb_image, whose reading of 16-bit PNM overruns its
// buffer (2.27). The values are those stb_image gives: 8-bit samples as they are (the maximum
// value does not scale them), 16-bit ones (big-endian) by their high byte; grey is repeated
// in R, G and B.
Image8 readBinaryPnm(const std::string& path, std::FILE* f, std::uint64_t size) {
  const PnmHeader h = readPnmHeader(f, path);
  if (h.kind != '5' && h.kind != '6')
    throw InputError(path + ": a P" + std::string(1, h.kind) +
                     " image: textures read the binary PNM kinds P5 and P6 (and PNG, JPEG, ...)");
  const long offset = std::ftell(f);
  const std::uint64_t rest = offset < 0 ? 0 : size - static_cast<std::uint64_t>(offset);
  const std::uint64_t need = pnmMinDataBytes(h);
  if (rest < need)
    throw InputError(path + ": truncated: its " + sizeText(h.width, h.height) + " pixels take " +
                     std::to_string(need) + " bytes, the file has " + std::to_string(rest) +
                     " after the header");
  std::vector<unsigned char> data(need);
  if (std::fread(data.data(), 1, data.size(), f) != data.size())
    throw InputError(path + ": cannot read image: " + std::strerror(errno));
  const std::size_t channels = h.kind == '6' ? 3 : 1, bytes = h.maxValue > 255 ? 2 : 1;
  Image8 img;
  img.width = h.width;
  img.height = h.height;
  img.rgb.resize(static_cast<std::size_t>(h.width) * h.height * 3);
  for (std::size_t i = 0; i < img.rgb.size(); ++i) {
    const std::size_t pixel = i / 3, channel = channels == 3 ? i % 3 : 0;
    img.rgb[i] = data[(pixel * channels + channel) * bytes];  // the high byte of 16 bits
  }
  return img;
}

}  // namespace

Image8 readImageFile(const std::string& path) {
  std::uint64_t size = 0;
  const File file(openRegularFile(path, "cannot read image", size), std::fclose);
  std::FILE* f = file.get();
  if (size == 0) throw InputError(path + ": cannot read image: the file is empty");
  unsigned char head[32] = {};
  const std::size_t n = std::fread(head, 1, sizeof head, f);
  std::rewind(f);
  long long w = 0, h = 0;
  int channels = 0;
  if (n >= 2 && head[0] == 'P' && head[1] >= '1' && head[1] <= '6')
    return readBinaryPnm(path, f, size);
  if (pngSize(head, n, w, h)) checkImageSize(path, w, h);
  int iw = 0, ih = 0;
  if (!stbi_info_from_file(f, &iw, &ih, &channels))
    throw InputError(path + ": cannot read image: not a format stb_image reads (PNG, JPEG, BMP, " +
                     "GIF, TGA, PSD, HDR, PIC, PNM P5/P6), or a corrupt header (stb_image: " +
                     stbReason() + ")");
  checkImageSize(path, iw, ih);
  // stb_image fills an image whose data ends early (a 21-byte "TGA" of 16384 x 16384 took
  // seconds and gigabytes); no format packs more than about 1400 pixels in a byte (GIF's LZW
  // at best; PNG's deflate about 340, run lengths 128).
  if (static_cast<std::uint64_t>(iw) * static_cast<std::uint64_t>(ih) > size * kMaxPixelsPerByte)
    throw InputError(path + ": the header declares " + sizeText(iw, ih) + " pixels, more than " +
                     std::to_string(size) + " bytes can hold");
  std::rewind(f);
  int lw = 0, lh = 0;
  unsigned char* data = stbi_load_from_file(f, &lw, &lh, &channels, 3);
  if (!data)
    throw InputError(
        path + ": cannot read image: corrupt or truncated data (stb_image: " + stbReason() + ")");
  const std::unique_ptr<unsigned char, void (*)(void*)> owned(data, stbi_image_free);
  if (lw != iw || lh != ih)
    throw InputError(path + ": cannot read image: its header says " + sizeText(iw, ih) +
                     " pixels, its data " + sizeText(lw, lh));
  Image8 img;
  img.width = lw;
  img.height = lh;
  img.rgb.assign(data, data + static_cast<std::size_t>(lw) * lh * 3);
  return img;
}

}  // namespace illum
