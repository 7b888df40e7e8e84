// Text (stb_truetype with the DejaVu Sans font of Debian's fonts-dejavu-core) and simple
// anti-aliased vector drawing, for labelled figures and plots.

#include "illum/io/text.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <mutex>
#include <vector>

#include <stb_truetype.h>

#include "illum/log.h"

namespace illum {
namespace {

struct Font {
  std::vector<unsigned char> data;
  stbtt_fontinfo info{};
  bool ok = false;
};

const Font& font() {
  static Font f;
  static std::once_flag once;
  std::call_once(once, [] {
    const char* dirs[] = {ILLUM_FONT_DIR, "/usr/share/fonts/truetype/dejavu"};
    for (const char* d : dirs) {
      std::ifstream in(std::string(d) + "/DejaVuSans.ttf", std::ios::binary);
      if (!in) continue;
      f.data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      f.ok = stbtt_InitFont(&f.info, f.data.data(), stbtt_GetFontOffsetForIndex(f.data.data(), 0));
      if (f.ok) break;
    }
    if (!f.ok)
      logMessage(LogLevel::Warning,
                 "font DejaVuSans.ttf not found (package fonts-dejavu-core); labels are left out");
  });
  return f;
}

// Decodes one UTF-8 code point starting at s[i]; advances i.
int nextCodepoint(const std::string& s, std::size_t& i) {
  const unsigned char c = static_cast<unsigned char>(s[i++]);
  if (c < 0x80) return c;
  int n = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : 1;
  int cp = c & (0x3F >> n);
  while (n-- > 0 && i < s.size()) cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
  return cp;
}

void blend(Image& img, int x, int y, glm::vec3 color, float a) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height || a <= 0.0f) return;
  glm::vec3& p = img.at(x, y);
  p = p * (1.0f - a) + color * a;
}

}  // namespace

bool fontAvailable() { return font().ok; }

float textWidth(const std::string& text, float pixelHeight) {
  const Font& f = font();
  if (!f.ok) return 0.0f;
  const float scale = stbtt_ScaleForPixelHeight(&f.info, pixelHeight);
  float w = 0.0f;
  for (std::size_t i = 0; i < text.size();) {
    int advance = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(&f.info, nextCodepoint(text, i), &advance, &lsb);
    w += advance * scale;
  }
  return w;
}

void drawText(Image& img, const std::string& text, float x, float y, float pixelHeight,
              glm::vec3 color, int align) {
  const Font& f = font();
  if (!f.ok) return;
  const float scale = stbtt_ScaleForPixelHeight(&f.info, pixelHeight);
  if (align == 1) x -= 0.5f * textWidth(text, pixelHeight);
  if (align == 2) x -= textWidth(text, pixelHeight);
  float pen = x;
  for (std::size_t i = 0; i < text.size();) {
    const int cp = nextCodepoint(text, i);
    int advance = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(&f.info, cp, &advance, &lsb);
    int w = 0, h = 0, xo = 0, yo = 0;
    const float shift = pen - std::floor(pen);
    unsigned char* bmp =
        stbtt_GetCodepointBitmapSubpixel(&f.info, scale, scale, shift, 0.0f, cp, &w, &h, &xo, &yo);
    const int bx = static_cast<int>(std::floor(pen)) + xo;
    const int by = static_cast<int>(std::lround(y)) + yo;
    for (int j = 0; j < h; ++j)
      for (int k = 0; k < w; ++k) blend(img, bx + k, by + j, color, bmp[j * w + k] / 255.0f);
    stbtt_FreeBitmap(bmp, nullptr);
    pen += advance * scale;
  }
}

void drawLine(Image& img, float x0, float y0, float x1, float y1, float width, glm::vec3 color) {
  // Coverage of each pixel centre by a capsule of the given width around the segment,
  // with a one-pixel linear ramp at the edge.
  const float r = 0.5f * width;
  const int xa = static_cast<int>(std::floor(std::min(x0, x1) - r - 1));
  const int xb = static_cast<int>(std::ceil(std::max(x0, x1) + r + 1));
  const int ya = static_cast<int>(std::floor(std::min(y0, y1) - r - 1));
  const int yb = static_cast<int>(std::ceil(std::max(y0, y1) + r + 1));
  const float dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  for (int y = std::max(ya, 0); y <= std::min(yb, img.height - 1); ++y)
    for (int x = std::max(xa, 0); x <= std::min(xb, img.width - 1); ++x) {
      const float px = x + 0.5f - x0, py = y + 0.5f - y0;
      const float t = len2 > 0.0f ? std::clamp((px * dx + py * dy) / len2, 0.0f, 1.0f) : 0.0f;
      const float ex = px - t * dx, ey = py - t * dy;
      const float d = std::sqrt(ex * ex + ey * ey);
      blend(img, x, y, color, std::clamp(r + 0.5f - d, 0.0f, 1.0f));
    }
}

void fillRect(Image& img, int x0, int y0, int x1, int y1, glm::vec3 color) {
  for (int y = std::max(y0, 0); y < std::min(y1, img.height); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, img.width); ++x) img.at(x, y) = color;
}

}  // namespace illum
