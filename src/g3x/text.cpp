// Text over the drawing area: 6d's g3x_Print / g3x_SelectFont / g3x_Write and 6e's
// g3x_SetFontAttributes / g3x_StaticPrint / g3x_StaticTextBox. Rasterised with illum's text
// module (stb_truetype, DejaVu Sans) into an RGBA block, drawn with glWindowPos + glDrawPixels
// blended by its coverage, unlit, over the picture.

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <string>
#include <vector>

#include "illum/io/text.h"
#include "state.h"

namespace {

struct Box {
  int margin = 0, border = 0;
  G3Xcolor background{0, 0, 0, 0};
};

float clamp01(float v) { return v < 0 ? 0 : v > 1 ? 1 : v; }

// Draws `text` with its baseline at window pixel (x, y) ((0,0) = bottom left), aligned by
// pos; bold repeats it 1 (or 2) pixels to the right; an optional box behind it.
void drawString(const std::string& text, int x, int y, G3Xcolor col, char pos, int sizePx,
                int repeats, const Box* box) {
  if (!illum::fontAvailable()) return;  // warned once by the text module
  const float size = static_cast<float>(sizePx);
  const int textW = static_cast<int>(std::ceil(illum::textWidth(text, size))) + repeats;
  const int ascent = static_cast<int>(std::ceil(size * 1.1f));
  const int descent = static_cast<int>(std::ceil(size * 0.3f));
  const int pad = box ? box->margin + box->border : 0;
  const int w = textW + 2 * pad + 2, h = ascent + descent + 2 * pad;
  int x0 = x;
  if (pos == 'c') x0 -= textW / 2;
  if (pos == 'r') x0 -= textW + 4;
  x0 -= pad;
  const int y0 = y - descent - pad;  // the block's bottom row, in window pixels
  // Coverage of the glyphs: white text on black, row 0 at the top.
  illum::Image mask(w, h);
  for (int k = 0; k < repeats; ++k)
    illum::drawText(mask, text, static_cast<float>(pad + 1 + k), static_cast<float>(pad + ascent),
                    size, glm::vec3(1.0f), 0);
  std::vector<GLubyte> rgba(static_cast<std::size_t>(w) * h * 4);
  auto put = [](GLubyte* p, float r, float g, float b, float a) {
    p[0] = static_cast<GLubyte>(std::lround(255.0f * clamp01(r)));
    p[1] = static_cast<GLubyte>(std::lround(255.0f * clamp01(g)));
    p[2] = static_cast<GLubyte>(std::lround(255.0f * clamp01(b)));
    p[3] = static_cast<GLubyte>(std::lround(255.0f * clamp01(a)));
  };
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      GLubyte* p = &rgba[(static_cast<std::size_t>(j) * w + i) * 4];  // GL's row 0 is the bottom
      const float a = clamp01(mask.at(i, h - 1 - j).x);
      if (!box) {
        put(p, col.r, col.g, col.b, a);
        continue;
      }
      const bool border =
          i < box->border || j < box->border || i >= w - box->border || j >= h - box->border;
      const G3Xcolor& bg = border ? col : box->background;
      // The text over an opaque background: the box hides what is behind it.
      put(p, bg.r + a * (col.r - bg.r), bg.g + a * (col.g - bg.g), bg.b + a * (col.b - bg.b), 1.0f);
    }
  // Clip what falls left of or below the window (glWindowPos needs a valid position).
  const int skipX = std::max(0, -x0), skipY = std::max(0, -y0);
  if (skipX >= w || skipY >= h) return;
  glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_CURRENT_BIT);
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_TEXTURE_2D);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  GLint program = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  glUseProgram(0);  // the course model's shader, if bound, must not shade the text
  glWindowPos2i(x0 + skipX, y0 + skipY);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, w);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, skipX);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, skipY);
  glDrawPixels(w - skipX, h - skipY, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glUseProgram(static_cast<GLuint>(program));
  glPopClientAttrib();
  glPopAttrib();
}

std::string vformat(const char* format, va_list args) {
  char text[1024];
  std::vsnprintf(text, sizeof text, format, args);
  return text;
}

int repeatsOf(char style) { return style == 'B' ? 3 : style == 'b' ? 2 : 1; }

}  // namespace

namespace illum::g3x {

void drawOverlayText(int x, int y, const G3Xcolor& col, int sizePx, bool bold,
                     const std::string& text) {
  drawString(text, x, y, col, 'l', sizePx, bold ? 2 : 1, nullptr);
}

}  // namespace illum::g3x

extern "C" {

void g3x_SelectFont(int size) { illum::g3x::state().fontSize = size > 4 ? size : 12; }

void g3x_Print(int x, int y, G3Xcolor col, char pos, const char* format, ...) {
  if (!format) return;
  va_list args;
  va_start(args, format);
  const std::string text = vformat(format, args);
  va_end(args);
  drawString(text, x, y, col, pos, illum::g3x::state().fontSize, 1, nullptr);
}

void g3x_Write(const char* msg, int x, int y, G3Xcolor col) {
  if (msg) drawString(msg, x, y, col, 'l', 10, 1, nullptr);
}

void g3x_SetFontAttributes(char size, char style, char pos) {
  illum::g3x::TextAttributes& a = illum::g3x::state().text;
  if (pos == 'l' || pos == 'c' || pos == 'r') a.pos = pos;
  if (style == 'n' || style == 'b' || style == 'B') a.style = style;
  switch (size) {
    case 's':
      a.size = 10, a.vOffset = 3;
      break;
    case 'm':
      a.size = 12, a.vOffset = 4;
      break;
    case 'l':
      a.size = 18, a.vOffset = 6;
      break;
    case 'L':
      a.size = 24, a.vOffset = 8;
      break;
    default:
      break;  // 0 (or anything else) keeps the current size, as libg3x
  }
}

void g3x_StaticPrint(int x, int y, G3Xcolor col, const char* format, ...) {
  if (!format) return;
  va_list args;
  va_start(args, format);
  const std::string text = vformat(format, args);
  va_end(args);
  const illum::g3x::TextAttributes& a = illum::g3x::state().text;
  drawString(text, x, y - a.vOffset, col, a.pos, a.size, repeatsOf(a.style), nullptr);
}

void g3x_StaticTextBox(int x, int y, int margin, G3Xcolor txtcol, G3Xcolor bkgcol, int borderw,
                       const char* format, ...) {
  if (!format) return;
  va_list args;
  va_start(args, format);
  const std::string text = vformat(format, args);
  va_end(args);
  Box box;
  box.margin = std::max(0, margin);
  box.border = std::max(0, borderw);
  box.background = bkgcol;
  const illum::g3x::TextAttributes& a = illum::g3x::state().text;
  drawString(text, x, y - a.vOffset, txtcol, a.pos, a.size, repeatsOf(a.style), &box);
}

}  // extern "C"
