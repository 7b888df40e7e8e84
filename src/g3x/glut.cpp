// The GLUT calls course programs make besides the shapes (libg3x's g3x.h includes
// <GL/glut.h>): glutGet, the redisplay and window no-ops, and the bitmap fonts. A font's
// glyphs are DejaVu Sans (illum's text module) at the font's pixel size, thresholded at 50 %
// coverage into 1-bit bitmaps drawn with glBitmap, as GLUT draws its own: at the current
// raster position, in the current raster colour, moving the raster position by the advance.

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "illum/io/text.h"
#include "state.h"

extern "C" {
// The fonts are these symbols' addresses (freeglut's ABI on Linux); their values are unused.
void* glutBitmap9By15 = nullptr;
void* glutBitmap8By13 = nullptr;
void* glutBitmapTimesRoman10 = nullptr;
void* glutBitmapTimesRoman24 = nullptr;
void* glutBitmapHelvetica10 = nullptr;
void* glutBitmapHelvetica12 = nullptr;
void* glutBitmapHelvetica18 = nullptr;
}

namespace {

using illum::g3x::GlutFonts;
using Glyph = illum::g3x::GlutGlyph;

struct Font {
  void* id;
  float size;  // DejaVu Sans pixel height
  int height;  // freeglut's line height (glutBitmapHeight, the '\n' step)
  int index;   // its glyphs: GlutFonts::glyphs[index], in the state
};

const std::array<Font, GlutFonts::kFonts> kFonts{{{&glutBitmap8By13, 13.0f, 14, 0},
                                                  {&glutBitmap9By15, 15.0f, 16, 1},
                                                  {&glutBitmapTimesRoman10, 10.0f, 14, 2},
                                                  {&glutBitmapTimesRoman24, 24.0f, 29, 3},
                                                  {&glutBitmapHelvetica10, 10.0f, 14, 4},
                                                  {&glutBitmapHelvetica12, 12.0f, 16, 5},
                                                  {&glutBitmapHelvetica18, 18.0f, 23, 6}}};

const Font* fontOf(void* id) {
  for (const Font& f : kFonts)
    if (f.id == id) return &f;
  return nullptr;
}

// ISO 8859-1 is Unicode's first 256 code points; the text module reads UTF-8.
std::string utf8(int c) {
  if (c < 0x80) return std::string(1, static_cast<char>(c));
  return {static_cast<char>(0xC0 | (c >> 6)), static_cast<char>(0x80 | (c & 0x3F))};
}

const Glyph& glyph(const Font& f, int c) {
  Glyph& g = illum::g3x::state()
                 .glutFonts.glyphs[static_cast<std::size_t>(f.index)][static_cast<std::size_t>(c)];
  if (g.ready) return g;
  g.ready = true;
  // Control characters have no glyph (nor width); without the font, every glyph is blank.
  if (c < 32 || (c >= 127 && c < 160) || !illum::fontAvailable()) return g;
  const std::string s = utf8(c);
  g.advance = static_cast<int>(std::lround(illum::textWidth(s, f.size)));
  // Rasterise with room all round, the pen at (pen, baseline), then crop to the pixels
  // covered at least half.
  const int room = static_cast<int>(std::ceil(f.size)) + 2;
  const int w = g.advance + 2 * room, h = 2 * room;
  const int pen = room, baseline = room;
  illum::Image mask(w, h);
  illum::drawText(mask, s, static_cast<float>(pen), static_cast<float>(baseline), f.size,
                  glm::vec3(1.0f), 0);
  int x0 = w, x1 = -1, y0 = h, y1 = -1;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (mask.at(x, y).x >= 0.5f) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
  if (x1 < 0) return g;  // a blank (the space)
  g.width = x1 - x0 + 1;
  g.height = y1 - y0 + 1;
  // Image row `baseline` is the first one under the baseline; bitmap row 0 is image row y1.
  g.xorig = static_cast<float>(pen - x0);
  g.yorig = static_cast<float>(y1 + 1 - baseline);
  const int stride = (g.width + 7) / 8;
  g.bits.assign(static_cast<std::size_t>(stride) * g.height, 0);
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i)
      if (mask.at(x0 + i, y1 - j).x >= 0.5f)
        g.bits[static_cast<std::size_t>(j) * stride + i / 8] |=
            static_cast<GLubyte>(0x80 >> (i % 8));
  return g;
}

// The text pass: GLUT's unpack state for the bitmaps (saved and restored). With the course
// model's program bound, the raster position it computed is kept, and the glyphs are drawn by
// fixed-function OpenGL in the current colour, as without it.
class TextPass {
 public:
  TextPass() {
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
    if (program_) {
      GLint valid = 0;
      glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
      GLfloat p[4] = {0, 0, 0, 0};
      glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
      glUseProgram(0);
      if (valid) glWindowPos3f(p[0], p[1], p[2]);
    }
  }
  ~TextPass() {
    if (program_) glUseProgram(static_cast<GLuint>(program_));
    glPopClientAttrib();
  }
  TextPass(const TextPass&) = delete;
  TextPass& operator=(const TextPass&) = delete;

 private:
  GLint program_ = 0;
};

void draw(const Glyph& g) {
  glBitmap(g.width, g.height, g.xorig, g.yorig, static_cast<float>(g.advance), 0.0f,
           g.bits.empty() ? nullptr : g.bits.data());
}

// GLUT_ELAPSED_TIME's origin: set by glutInit, or taken at the first glutGet without it.
std::chrono::steady_clock::time_point& start() {
  illum::g3x::GlutClock& c = illum::g3x::state().glutClock;
  if (!c.set) c.start = std::chrono::steady_clock::now(), c.set = true;
  return c.start;
}

}  // namespace

extern "C" {

void glutInit(int* pargc, char** argv) {
  (void)pargc;
  (void)argv;
  start() = std::chrono::steady_clock::now();  // freeglut counts the elapsed time from here
}
void glutPostRedisplay(void) {}
void glutPostWindowRedisplay(int window) { (void)window; }
void glutSwapBuffers(void) {}
int glutGetWindow(void) { return 1; }
void glutSetWindow(int window) { (void)window; }
int glutGetModifiers(void) { return 0; }

int glutGet(GLenum query) {
  switch (query) {
    case GLUT_ELAPSED_TIME:
      return static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                  std::chrono::steady_clock::now() - start())
                                  .count());
    case GLUT_WINDOW_WIDTH:
    case GLUT_SCREEN_WIDTH:
      return g3x_GetPixWidth();
    case GLUT_WINDOW_HEIGHT:
    case GLUT_SCREEN_HEIGHT:
      return g3x_GetPixHeight();
    default:
      return 0;
  }
}

void glutBitmapCharacter(void* font, int character) {
  const Font* f = fontOf(font);
  if (!f || character < 1 || character > 255) return;
  TextPass pass;
  draw(glyph(*f, character));
}

void glutBitmapString(void* font, const unsigned char* string) {
  const Font* f = fontOf(font);
  if (!f || !string) return;
  TextPass pass;
  float line = 0.0f;  // the advance since the line's start
  for (const unsigned char* c = string; *c; ++c) {
    if (*c == '\n') {  // back to the line's start, one line down
      glBitmap(0, 0, 0.0f, 0.0f, -line, -static_cast<float>(f->height), nullptr);
      line = 0.0f;
      continue;
    }
    const Glyph& g = glyph(*f, *c);
    draw(g);
    line += static_cast<float>(g.advance);
  }
}

int glutBitmapWidth(void* font, int character) {
  const Font* f = fontOf(font);
  if (!f || character < 1 || character > 255) return 0;
  return glyph(*f, character).advance;
}

int glutBitmapLength(void* font, const unsigned char* string) {
  const Font* f = fontOf(font);
  if (!f || !string) return 0;
  int longest = 0, line = 0;
  for (const unsigned char* c = string; *c; ++c) {
    if (*c == '\n') {
      longest = std::max(longest, line);
      line = 0;
    } else {
      line += glyph(*f, *c).advance;
    }
  }
  return std::max(longest, line);
}

int glutBitmapHeight(void* font) {
  const Font* f = fontOf(font);
  return f ? f->height : 0;
}

}  // extern "C"
