// Headless pictures (illum/gl/headless.h): a framebuffer of the picture's size on the
// object's own context, drawn once and read back.

#include "illum/gl/headless.h"

#include "illum/gl/gl_api.h"

#include <string>

#include "illum/error.h"

namespace illum::gl {

HeadlessRenderer::HeadlessRenderer()
    : context_(createHeadlessContext()),
      renderer_(std::make_unique<Renderer>(false)) {}  // one frame a picture: no culling analysis

HeadlessRenderer::~HeadlessRenderer() {
  try {
    context_->makeCurrent();  // the renderer deletes its GL objects in this context
  } catch (const GlError&) {
  }
  renderer_.reset();
  context_.reset();
}

void HeadlessRenderer::makeCurrent() { context_->makeCurrent(); }

std::string HeadlessRenderer::description() {
  context_->makeCurrent();
  return context_->description();
}

Image HeadlessRenderer::render(const Scene& scene, const RenderOptions& options, Shading shading) {
  if (options.width <= 0 || options.height <= 0)
    throw InputError("image size must be positive, got " + std::to_string(options.width) + "x" +
                     std::to_string(options.height));
  context_->makeCurrent();
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (options.width > maxSize || options.height > maxSize)
    throw InputError("the OpenGL renderer draws at most " + std::to_string(maxSize) +
                     " pixels a side");
  renderer_->setScene(scene);
  Framebuffer fb(options.width, options.height);
  fb.bind();
  DrawOptions d;
  d.width = options.width;
  d.height = options.height;
  d.model = options.model;
  d.components = options.components;
  d.shading = shading;
  renderer_->draw(scene, d);
  Image img = fb.read();
  renderer_->setScene(Scene{});  // release the meshes' buffers
  return img;
}

Image renderGl(const Scene& scene, const RenderOptions& options, Shading shading) {
  if (options.width <= 0 || options.height <= 0)  // before a context is made
    throw InputError("image size must be positive, got " + std::to_string(options.width) + "x" +
                     std::to_string(options.height));
  return HeadlessRenderer().render(scene, options, shading);
}

}  // namespace illum::gl
