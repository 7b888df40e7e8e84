// libg3x's PNM images (include/g3x/g3x_pnm.h): our own reader and writer of the Netpbm formats
// P1-P6 (netpbm.sourceforge.net/doc/pnm.html), and any other format through illum's image
// reader (stb_image).
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <string>
#include <vector>

#include "g3x/g3x_pnm.h"
#include "illum/error.h"
#include "illum/image.h"

namespace {

void message(const std::string& what) { std::fprintf(stderr, "[g3x] %s\n", what.c_str()); }

// The images g3x_ImageRead keeps for reuse (RELOAD false), by file name; freed at exit.
struct Kept : std::map<std::string, G3Xpnm*> {
  ~Kept() {
    for (auto& k : *this) {
      std::free(k.second->map);
      std::free(k.second);
    }
  }
};
Kept& kept() {
  static Kept images;
  return images;
}

bool isKept(const G3Xpnm* img) {
  for (const auto& k : kept())
    if (k.second == img) return true;
  return false;
}

// The next header number of a PNM file, comments (# to the end of the line) skipped.
bool number(std::FILE* f, long& v) {
  int c = std::fgetc(f);
  while (c != EOF) {
    if (c == '#') {
      while (c != EOF && c != '\n') c = std::fgetc(f);
    } else if (!std::isspace(c)) {
      break;
    }
    c = std::fgetc(f);
  }
  if (c == EOF || !std::isdigit(c)) return false;
  v = 0;
  while (c != EOF && std::isdigit(c)) {
    v = 10 * v + (c - '0');
    if (v > 1 << 28) return false;
    c = std::fgetc(f);
  }
  return true;  // the single whitespace after the number is consumed, as the format says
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
  std::FILE* f = std::fopen(filename, "rb");
  if (!f) {
    message(std::string(filename) + ": cannot open (" + std::strerror(errno) + ")");
    return false;
  }
  char magic[2] = {0, 0};
  long w = 0, h = 0, maxval = 1;
  bool ok = std::fread(magic, 1, 2, f) == 2 && magic[0] == 'P' && magic[1] >= '1' && magic[1] <= '6';
  const char mode = magic[1];
  ok = ok && number(f, w) && number(f, h) && w > 0 && h > 0;
  if (ok && mode != '1' && mode != '4') ok = number(f, maxval) && maxval >= 1 && maxval <= 255;
  if (!ok) {
    std::fclose(f);
    message(std::string(filename) + ": not a PNM image of 8 bits or less (P1 to P6, maximum value up to 255)");
    return false;
  }
  const int layer = (mode == '3' || mode == '6') ? 3 : 1;
  std::vector<uchar> px(static_cast<std::size_t>(w) * h * layer);
  std::size_t got = 0;
  if (mode == '1') {  // one digit a pixel, spaces optional; 0 / 1 kept as they are (libg3x)
    int c;
    while (got < px.size() && (c = std::fgetc(f)) != EOF) {
      if (c == '#')
        while (c != EOF && c != '\n') c = std::fgetc(f);
      else if (c == '0' || c == '1')
        px[got++] = static_cast<uchar>(c - '0');
    }
  } else if (mode == '2' || mode == '3') {
    long v;
    while (got < px.size() && number(f, v)) px[got++] = static_cast<uchar>(v);
  } else if (mode == '4') {  // rows of bits, each row padded to a byte; 1 (black) -> 255 as libg3x
    std::vector<uchar> row((w + 7) / 8);
    for (long y = 0; y < h && std::fread(row.data(), 1, row.size(), f) == row.size(); ++y)
      for (long x = 0; x < w; ++x) px[got++] = (row[x / 8] >> (7 - x % 8)) & 1 ? 255 : 0;
  } else {
    got = std::fread(px.data(), 1, px.size(), f);
  }
  std::fclose(f);
  if (got < px.size())
    message(std::string(filename) + ": truncated data, " + std::to_string(got) + " of " + std::to_string(px.size()) +
            " values read (the rest are 0)");
  long cw = w, ch = h;
  if (MPEG_SETUP && (w % 16 || h % 16)) {
    cw = w / 16 * 16;
    ch = h / 16 * 16;
    message(std::string(filename) + ": cropped to " + std::to_string(cw) + "x" + std::to_string(ch) +
            " (multiples of 16, G3X_MPEG_SETUP)");
    if (cw == 0 || ch == 0) return false;
  }
  if (!g3x_PnmAlloc(img, static_cast<int>(cw), static_cast<int>(ch), layer, static_cast<int>(maxval + 1))) return false;
  (*img)->mode = mode;
  for (long y = 0; y < ch; ++y)
    std::memcpy((*img)->map + static_cast<std::size_t>(y) * cw * layer, &px[static_cast<std::size_t>(y) * w * layer],
                static_cast<std::size_t>(cw) * layer);
  return true;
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
    im = illum::readImage8(filename);
  } catch (const illum::InputError& e) {
    message(e.what());
    return false;
  }
  G3Xpnm* fresh = nullptr;  // a new image, so that a kept one is never overwritten
  int w = im.width, h = im.height;
  if (MPEG_SETUP && (w % 16 || h % 16)) {
    w = w / 16 * 16;
    h = h / 16 * 16;
    if (w == 0 || h == 0) return false;
  }
  if (!g3x_PnmAlloc(&fresh, w, h, 3, 256)) return false;
  fresh->mode = '6';
  for (int y = 0; y < h; ++y)  // bottom row first (libg3x: pnmflip -tb), for glTexImage2D
    std::memcpy(fresh->map + static_cast<std::size_t>(h - 1 - y) * w * 3, im.at(0, y), static_cast<std::size_t>(w) * 3);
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
    message(std::string("g3x_PnmWrite: a ") + std::to_string(img->layer) + "-layer image cannot be written as P" + mode);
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
        if (img->map[static_cast<std::size_t>(y) * img->width + x]) row[x / 8] |= static_cast<char>(1 << (7 - x % 8));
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
