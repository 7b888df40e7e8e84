// The frame onto the canvas (present.h): a float texture target and a full-screen pass that
// rounds as to8bit does.

#include "present.h"

#include <cstdint>
#include <string>
#include <vector>

#include "illum/gl/context.h"

namespace illum::web {
namespace {

const char* kVertex = R"(#version 300 es
// One triangle over the whole viewport.
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

// to8bit (src/core/image.cpp toByte, docs/model.md §7) on the GPU: clamp to [0,1], then the
// nearest of the 256 values, halves away from zero as std::lround rounds; x − floor(x) is
// exact in floats, so no addition rounds. The value k/255 written into the 8-bit canvas is
// stored as k by any rounding of the conversion (it is within 2⁻²⁰ of k/255).
const char* kFragment = R"(#version 300 es
precision highp float;
uniform highp sampler2D uImage;
uniform ivec2 uOffset;
out vec4 fragColor;
float toByte(float v) {
  if (!(v > 0.0)) return 0.0;
  if (v >= 1.0) return 1.0;
  float x = v * 255.0;
  float f = floor(x);
  return (x - f >= 0.5 ? f + 1.0 : f) / 255.0;
}
void main() {
  vec3 c = texelFetch(uImage, ivec2(gl_FragCoord.xy) - uOffset, 0).rgb;
  fragColor = vec4(toByte(c.r), toByte(c.g), toByte(c.b), 1.0);
}
)";

GLuint compile(GLenum stage, const char* text) {
  const GLuint s = glCreateShader(stage);
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw gl::GlError(std::string("the page's conversion pass does not compile: ") + log);
  }
  return s;
}

}  // namespace

Presenter::Presenter() {
  const GLuint v = compile(GL_VERTEX_SHADER, kVertex), f = compile(GL_FRAGMENT_SHADER, kFragment);
  program_ = glCreateProgram();
  glAttachShader(program_, v);
  glAttachShader(program_, f);
  glLinkProgram(program_);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) throw gl::GlError("the page's conversion pass does not link");
  offset_ = glGetUniformLocation(program_, "uOffset");
  glUseProgram(program_);
  glUniform1i(glGetUniformLocation(program_, "uImage"), 0);
  glUseProgram(0);
  glGenVertexArrays(1, &vao_);
}

Presenter::~Presenter() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &colour_);
  glDeleteRenderbuffers(1, &depth_);
  glDeleteProgram(program_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteTextures(1, &bytes_);
  glDeleteFramebuffers(1, &bytesFbo_);
}

void Presenter::bindTarget(int width, int height) {
  if (width != width_ || height != height_) {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteTextures(1, &colour_);
    glDeleteRenderbuffers(1, &depth_);
    glGenTextures(1, &colour_);
    glBindTexture(GL_TEXTURE_2D, colour_);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA32F, width, height);
    // Float textures are not filterable in WebGL2: nearest, and texelFetch in the pass.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw gl::GlError("cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                        " float framebuffer (EXT_color_buffer_float)");
    width_ = width;
    height_ = height;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
}

void Presenter::toCanvas(int x0) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(x0, 0, width_, height_);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glUseProgram(program_);
  glUniform2i(offset_, x0, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, colour_);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glUseProgram(0);
  glEnable(GL_DEPTH_TEST);
}

Image8 Presenter::readBack() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  std::vector<float> rgba(static_cast<std::size_t>(width_) * height_ * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rgba.data());
  Image img(width_, height_);
  for (int y = 0; y < height_; ++y)  // OpenGL's row 0 is the bottom
    for (int x = 0; x < width_; ++x) {
      const float* p = &rgba[(static_cast<std::size_t>(height_ - 1 - y) * width_ + x) * 4];
      img.at(x, y) = glm::vec3(p[0], p[1], p[2]);
    }
  return to8bit(img);
}

void Presenter::bytesToCanvas(const Image8& img, int x0) {
  const std::size_t w = static_cast<std::size_t>(img.width),
                    h = static_cast<std::size_t>(img.height);
  std::vector<std::uint8_t> rgba(w * h * 4);
  for (std::size_t y = 0; y < h; ++y)  // OpenGL's row 0 is the bottom
    for (std::size_t x = 0; x < w; ++x) {
      const std::uint8_t* p = &img.rgb[((h - 1 - y) * w + x) * 3];
      std::uint8_t* q = &rgba[(y * w + x) * 4];
      q[0] = p[0], q[1] = p[1], q[2] = p[2], q[3] = 255;
    }
  if (bytes_ == 0) {
    glGenTextures(1, &bytes_);
    glGenFramebuffers(1, &bytesFbo_);
  }
  glBindTexture(GL_TEXTURE_2D, bytes_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               rgba.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, bytesFbo_);
  glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, bytes_, 0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, img.width, img.height, x0, 0, x0 + img.width, img.height,
                    GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace illum::web
