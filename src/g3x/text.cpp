// g3x_Print: text over the drawing area, rasterised with illum's text module (stb_truetype,
// DejaVu Sans) and drawn with glWindowPos + glDrawPixels, blended by its coverage.

#include <epoxy/gl.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <vector>

#include "illum/text.h"
#include "state.h"

namespace {
int gFontSize = 12;
}

extern "C" {

void g3x_SelectFont(int size) { gFontSize = size > 4 ? size : 12; }

void g3x_Print(int x, int y, G3Xcolor col, char pos, const char* format, ...) {
  if (!format) return;
  char text[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  if (!illum::fontAvailable()) return;  // warned once by the text module
  const float size = static_cast<float>(gFontSize);
  const int w = static_cast<int>(std::ceil(illum::textWidth(text, size))) + 4;
  const int h = static_cast<int>(std::ceil(size * 1.4f));
  const int descent = static_cast<int>(std::ceil(size * 0.3f));
  // Coverage: white text on black, row 0 at the top.
  illum::Image mask(w, h);
  illum::drawText(mask, text, 1.0f, static_cast<float>(h - descent), size, glm::vec3(1.0f), 0);
  std::vector<GLubyte> rgba(static_cast<std::size_t>(w) * h * 4);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const float a = mask.at(i, h - 1 - j).x;  // GL's first row is the bottom one
      GLubyte* p = &rgba[(static_cast<std::size_t>(j) * w + i) * 4];
      p[0] = static_cast<GLubyte>(std::lround(255.0f * col.r));
      p[1] = static_cast<GLubyte>(std::lround(255.0f * col.g));
      p[2] = static_cast<GLubyte>(std::lround(255.0f * col.b));
      p[3] = static_cast<GLubyte>(std::lround(255.0f * (a < 0 ? 0 : a > 1 ? 1 : a)));
    }
  int x0 = x;
  if (pos == 'c') x0 -= w / 2;
  if (pos == 'r') x0 -= w;
  glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_CURRENT_BIT);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_TEXTURE_2D);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  GLint program = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  glUseProgram(0);  // the course model's shader, if bound, must not shade the text
  glWindowPos2i(x0 < 0 ? 0 : x0, y - descent < 0 ? 0 : y - descent);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glUseProgram(static_cast<GLuint>(program));
  glPopAttrib();
}

}  // extern "C"
