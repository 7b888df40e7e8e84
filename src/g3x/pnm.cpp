// libg3x's PNM images (include/g3x/g3x_pnm.h): our own reader and writer of the Netpbm formats
// P1-P6 (netpbm.sourceforge.net/doc/pnm.html), and any other format through illum's image
// reader (illum::readImageFile, stb_image). The readers check the header (size at most
// illum::kMaxImageSide a side, maximum value) and the data's length before allocating, and
// refuse truncated or bad data with a message naming the file (and the line, in ASCII data).
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "g3x/g3x_pnm.h"
#include "illum/error.h"
#include "illum/image.h"
#include "illum/io/image_file.h"
#include "illum/texture.h"
#include "state.h"

// The kept images (state.h) are freed with the state, at exit.
illum::g3x::KeptImages::~KeptImages() {
  for (auto& k : byName) {
    std::free(k.second->map);
    std::free(k.second);
  }
}

namespace {

void message(const std::string& what) { std::fprintf(stderr, "[g3x] %s\n", what.c_str()); }

// The images g3x_ImageRead keeps for reuse (RELOAD false), by file name; freed at exit.
std::map<std::string, G3Xpnm*>& kept() { return illum::g3x::state().keptImages.byName; }

bool isKept(const G3Xpnm* img) {
  for (const auto& k : kept())
    if (k.second == img) return true;
  return false;
}

// Opens a file to read, a regular one only: a device (/dev/zero) or a FIFO would be read
// without end or waited on. `size` is its size in bytes.
std::FILE* openRegular(const std::string& path, std::uint64_t& size) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    throw illum::InputError(path + ": cannot open (" + std::strerror(errno) + ")");
  if (!S_ISREG(st.st_mode)) throw illum::InputError(path + ": cannot open (not a regular file)");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw illum::InputError(path + ": cannot open (" + std::strerror(errno) + ")");
  size = static_cast<std::uint64_t>(st.st_size);
  return f;
}

// The pixel values of an ASCII PNM (P1 to P3), one at a time, lines counted for messages.
class AsciiPixels {
 public:
  AsciiPixels(std::FILE* f, const std::string& path, const illum::PnmHeader& h)
      : f_(f), path_(path), max_(h.maxValue), line_(h.dataLine), bits_(h.kind == '1') {}

  // The next value; false at the end of the file. A value above the maximum, or anything
  // but digits, blanks and comments, is an error.
  bool next(uchar& v) {
    int c = get();
    while (c == '#' || std::isspace(c)) {
      if (c == '#')
        while (c != EOF && c != '\n') c = get();
      c = get();
    }
    if (c == EOF) return false;
    if (bits_) {  // one digit a pixel, spaces optional; 0 / 1 kept as they are (libg3x)
      if (c != '0' && c != '1') fail("expected 0 or 1, got " + shown(c));
      v = static_cast<uchar>(c - '0');
      return true;
    }
    if (!std::isdigit(c))
      fail("expected a pixel value (0 to " + std::to_string(max_) + "), got " + shown(c));
    const int at = line_;
    long value = 0;
    for (; c != EOF && std::isdigit(c); c = get())
      value = value > 1000000 ? value : 10 * value + (c - '0');
    if (c != EOF && c != '#' && !std::isspace(c))
      fail("expected a pixel value (0 to " + std::to_string(max_) + "), got " + shown(c));
    if (c == '#') std::ungetc(c, f_);  // the comment is skipped by the next call
    if (value > max_)
      throw illum::InputError(path_ + ":" + std::to_string(at) + ": value " +
                              std::to_string(value) + " is above the maximum value " +
                              std::to_string(max_));
    v = static_cast<uchar>(value);
    return true;
  }

 private:
  int get() {
    const int c = std::fgetc(f_);
    if (c == '\n') ++line_;
    return c;
  }
  static std::string shown(int c) {
    if (std::isprint(c)) return std::string("'") + static_cast<char>(c) + "'";
    char hex[16];
    std::snprintf(hex, sizeof hex, "byte 0x%02X", c & 0xff);
    return hex;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw illum::InputError(path_ + ":" + std::to_string(line_) + ": " + what);
  }

  std::FILE* f_;
  const std::string& path_;
  int max_;
  int line_;
  bool bits_;
};

// The pixels of a PNM file after its header, `layer` bytes a pixel, rows top first; P4's bits
// as 0 / 255 (1, black, is 255 in libg3x). Throws InputError for truncated or bad data.
std::vector<uchar> readPixels(std::FILE* f, const std::string& path, const illum::PnmHeader& h,
                              int layer) {
  std::vector<uchar> px(static_cast<std::size_t>(h.width) * h.height * layer);
  std::size_t got = 0;
  if (h.kind == '1' || h.kind == '2' || h.kind == '3') {
    AsciiPixels values(f, path, h);
    while (got < px.size() && values.next(px[got])) ++got;
  } else if (h.kind == '4') {
    std::vector<uchar> row((h.width + 7) / 8);
    for (int y = 0; y < h.height && std::fread(row.data(), 1, row.size(), f) == row.size(); ++y)
      for (int x = 0; x < h.width; ++x) px[got++] = (row[x / 8] >> (7 - x % 8)) & 1 ? 255 : 0;
  } else {
    got = std::fread(px.data(), 1, px.size(), f);
  }
  if (got < px.size())
    throw illum::InputError(path + ": truncated: " + std::to_string(got) + " of the " +
                            std::to_string(px.size()) + " values of its " +
                            std::to_string(h.width) + " x " + std::to_string(h.height) + " pixels");
  return px;
}

// g3x_PnmRead's work; throws InputError.
bool readPnm(G3Xpnm** img, const std::string& path, bool mpegSetup) {
  std::uint64_t size = 0;
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(openRegular(path, size), std::fclose);
  std::FILE* f = file.get();
  const illum::PnmHeader h = illum::readPnmHeader(f, path);
  if (h.maxValue > 255)
    throw illum::InputError(path + ": a 16-bit PNM (maximum value " + std::to_string(h.maxValue) +
                            "): g3x_PnmRead reads 8 bits at most, g3x_ImageRead reads it");
  // The pixels the header declares must be there before they are allocated.
  const long offset = std::ftell(f);
  const std::uint64_t rest = offset < 0 ? 0 : size - static_cast<std::uint64_t>(offset);
  if (rest < illum::pnmMinDataBytes(h))
    throw illum::InputError(path + ": truncated: its " + std::to_string(h.width) + " x " +
                            std::to_string(h.height) + " pixels take at least " +
                            std::to_string(illum::pnmMinDataBytes(h)) + " bytes, the file has " +
                            std::to_string(rest) + " after the header");
  const int layer = (h.kind == '3' || h.kind == '6') ? 3 : 1;
  const std::vector<uchar> px = readPixels(f, path, h, layer);
  int cw = h.width, ch = h.height;
  if (mpegSetup && (cw % 16 || ch % 16)) {
    cw = cw / 16 * 16;
    ch = ch / 16 * 16;
    if (cw == 0 || ch == 0)
      throw illum::InputError(path + ": " + std::to_string(h.width) + " x " +
                              std::to_string(h.height) +
                              " pixels, too small to crop to multiples of 16 (G3X_MPEG_SETUP)");
    message(path + ": cropped to " + std::to_string(cw) + "x" + std::to_string(ch) +
            " (multiples of 16, G3X_MPEG_SETUP)");
  }
  if (!g3x_PnmAlloc(img, cw, ch, layer, h.maxValue + 1)) return false;
  (*img)->mode = h.kind;
  for (int y = 0; y < ch; ++y)
    std::memcpy((*img)->map + static_cast<std::size_t>(y) * cw * layer,
                &px[static_cast<std::size_t>(y) * h.width * layer],
                static_cast<std::size_t>(cw) * layer);
  return true;
}

}  // namespace

extern "C" {

bool g3x_PnmFree(G3Xpnm** img) {
  if (!img || !*img) return false;
  if (!isKept(*img)) {
    std::free((*img)->map);
    std::free(*img);
  }
  *img = nullptr;
  return true;
}

bool g3x_PnmAlloc(G3Xpnm** img, int width, int height, int layer, int depth) {
  if (!img || width <= 0 || height <= 0 || layer <= 0 || depth <= 0) {
    message("g3x_PnmAlloc: the sizes must be positive");
    return false;
  }
  const std::size_t n = static_cast<std::size_t>(width) * height * layer;
  G3Xpnm* p = *img;
  if (p && p->map && static_cast<std::size_t>(p->width) * p->height * p->layer >= n && !isKept(p)) {
    std::memset(p->map, 0, n);
  } else {
    if (p) g3x_PnmFree(img);
    p = static_cast<G3Xpnm*>(std::calloc(1, sizeof(G3Xpnm)));
    if (!p || !(p->map = static_cast<uchar*>(std::calloc(n, 1)))) {
      std::free(p);
      message("g3x_PnmAlloc: out of memory");
      return false;
    }
  }
  p->width = width;
  p->height = height;
  p->layer = layer;
  p->depth = depth;
  p->end = p->map + n;
  *img = p;
  return true;
}

bool g3x_PnmRead(G3Xpnm** img, const char* filename, bool MPEG_SETUP) {
  if (!img || !filename) return false;
  try {
    return readPnm(img, filename, MPEG_SETUP);
  } catch (const illum::InputError& e) {
    message(e.what());
  } catch (const std::bad_alloc&) {
    message(std::string(filename) + ": out of memory");
  }
  return false;
}

bool g3x_ImageRead(G3Xpnm** img, const char* filename, bool MPEG_SETUP, bool RELOAD) {
  if (!img || !filename) return false;
  if (!RELOAD) {
    const auto k = kept().find(filename);
    if (k != kept().end()) {
      *img = k->second;
      return true;
    }
  }
  illum::Image8 im;
  try {
    im = illum::readImageFile(filename);
  } catch (const illum::InputError& e) {
    message(e.what());
    return false;
  } catch (const std::bad_alloc&) {
    message(std::string(filename) + ": out of memory");
    return false;
  }
  G3Xpnm* fresh = nullptr;  // a new image, so that a kept one is never overwritten
  int w = im.width, h = im.height;
  if (MPEG_SETUP && (w % 16 || h % 16)) {
    w = w / 16 * 16;
    h = h / 16 * 16;
    if (w == 0 || h == 0) {
      message(std::string(filename) + ": " + std::to_string(im.width) + " x " +
              std::to_string(im.height) +
              " pixels, too small to crop to multiples of 16 (G3X_MPEG_SETUP)");
      return false;
    }
  }
  if (!g3x_PnmAlloc(&fresh, w, h, 3, 256)) return false;
  fresh->mode = '6';
  for (int y = 0; y < h; ++y)  // bottom row first (libg3x: pnmflip -tb), for glTexImage2D
    std::memcpy(fresh->map + static_cast<std::size_t>(h - 1 - y) * w * 3, im.at(0, y),
                static_cast<std::size_t>(w) * 3);
  if (*img && !isKept(*img)) g3x_PnmFree(img);
  *img = fresh;
  if (!RELOAD) kept()[filename] = fresh;
  return true;
}

bool g3x_PnmWrite(G3Xpnm* img, const char* filename, char mode, char* comment) {
  if (!img || !img->map || !filename) {
    message(std::string("g3x_PnmWrite: nothing to write to ") + (filename ? filename : "(null)"));
    return false;
  }
  if (mode < '1' || mode > '6') {
    message(std::string("g3x_PnmWrite: mode must be '1' to '6', got '") + mode + "'");
    return false;
  }
  const int layer = (mode == '3' || mode == '6') ? 3 : 1;
  if (img->layer != layer) {
    message(std::string("g3x_PnmWrite: a ") + std::to_string(img->layer) +
            "-layer image cannot be written as P" + mode);
    return false;
  }
  // The whole file in memory, then written atomically (it appears whole or not at all).
  std::string out;
  auto put = [&out](const char* format, auto... args) {
    char buf[512];
    std::snprintf(buf, sizeof buf, format, args...);
    out += buf;
  };
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  put("P%c\n# %s - %s\n", mode, filename, date);
  if (comment && *comment) put("# %s\n", comment);
  put("%d %d\n", img->width, img->height);
  if (mode != '1' && mode != '4') put("%d\n", img->depth - 1);
  const std::size_t n = static_cast<std::size_t>(img->width) * img->height * layer;
  if (mode == '4') {  // rows of bits: a non-zero byte is a 1
    std::vector<char> row((img->width + 7) / 8);
    for (int y = 0; y < img->height; ++y) {
      std::fill(row.begin(), row.end(), 0);
      for (int x = 0; x < img->width; ++x)
        if (img->map[static_cast<std::size_t>(y) * img->width + x])
          row[x / 8] |= static_cast<char>(1 << (7 - x % 8));
      out.append(row.data(), row.size());
    }
  } else if (mode == '5' || mode == '6') {
    out.append(reinterpret_cast<const char*>(img->map), n);
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const unsigned v = mode == '1' ? (img->map[i] ? 1u : 0u) : img->map[i];  // P1 holds bits
      put("%u%c", v, (i + 1) % 16 ? ' ' : '\n');
    }
    out += '\n';
  }
  try {
    illum::writeFileAtomically(filename, out);
  } catch (const illum::InputError& e) {
    message(e.what());
    return false;
  }
  return true;
}

}  // extern "C"
