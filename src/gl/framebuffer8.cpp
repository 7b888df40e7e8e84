// The 8-bit drawing area and readback (illum/gl/framebuffer8.h).

#include "illum/gl/framebuffer8.h"

#include <epoxy/gl.h>

#include <cstring>
#include <string>
#include <vector>

#include "illum/gl/context.h"

namespace illum::gl {

Framebuffer8::Framebuffer8(int width, int height) : width_(width), height_(height) {
  glGenFramebuffers(1, &fbo_);
  glGenRenderbuffers(1, &color_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw GlError("cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                  " drawing area");
}

Framebuffer8::~Framebuffer8() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &color_);
  glDeleteRenderbuffers(1, &depth_);
}

void Framebuffer8::bind() { glBindFramebuffer(GL_FRAMEBUFFER, fbo_); }

Image8 Framebuffer8::read() const {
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
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  img.rgb.resize(rgb.size());
  for (int y = 0; y < height; ++y)  // OpenGL's first row is the bottom one
    std::memcpy(&img.rgb[y * row], &rgb[(height - 1 - y) * row], row);
  return img;
}

}  // namespace illum::gl
