// Offscreen framebuffers (illum/gl/framebuffer.h): colour (floats or bytes) and depth
// renderbuffers, and their readback. In WebGL2 a float colour buffer, and reading it back as
// floats, need the EXT_color_buffer_float extension, which the web front end enables.

#include "illum/gl/framebuffer.h"

#include "illum/gl/gl_api.h"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "illum/gl/context.h"

namespace illum::gl {

Framebuffer::Framebuffer(int width, int height, ColorFormat format)
    : width_(width), height_(height) {
  glGenFramebuffers(1, &fbo_);
  glGenRenderbuffers(1, &color_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, format == ColorFormat::Float ? GL_RGBA32F : GL_RGBA8,
                        width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw GlError("cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                  " offscreen framebuffer");
}

Framebuffer::~Framebuffer() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &color_);
  glDeleteRenderbuffers(1, &depth_);
}

void Framebuffer::bind() { glBindFramebuffer(GL_FRAMEBUFFER, fbo_); }

Image Framebuffer::read() const {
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
  return img;
}

Image8 Framebuffer::read8() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  return readPixels8(width_, height_);
}

Image8 readPixels8(int width, int height) {
  Image8 img;
  img.width = width;
  img.height = height;
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  std::vector<std::uint8_t> rgb(row * height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
#if defined(__EMSCRIPTEN__)
  // OpenGL ES 3.0 reads 8-bit colour as RGBA only: read that and drop the alpha.
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * height * 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  for (std::size_t i = 0; i < static_cast<std::size_t>(width) * height; ++i)
    for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = rgba[i * 4 + c];
#else
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
#endif
  img.rgb.resize(rgb.size());
  for (int y = 0; y < height; ++y)  // OpenGL's first row is the bottom one
    std::memcpy(&img.rgb[y * row], &rgb[(height - 1 - y) * row], row);
  return img;
}

void Framebuffer::blitToWindow(int x, int y) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, width_, height_, x, y, x + width_, y + height_, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace illum::gl
