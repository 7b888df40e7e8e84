#pragma once
// Pictures from the OpenGL renderer without a window: an object that owns a headless EGL
// context (illum/gl/context.h) and a renderer on it, so that no state is kept by the process.

#include <memory>

#include "illum/gl/context.h"
#include "illum/gl/renderer.h"

namespace illum::gl {

/// A headless context and a renderer made on it, for programs that draw pictures one after
/// another (a command line, tests, a fuzzer): the shaders are compiled once. Not thread-safe:
/// one object per thread (objects on several threads may coexist).
class HeadlessRenderer {
 public:
  /// Creates the context (createHeadlessContext) and compiles the shaders; throws GlError
  /// when no context can be made or a shader fails.
  HeadlessRenderer();
  /// Releases the renderer's GL objects, then the context.
  ~HeadlessRenderer();
  HeadlessRenderer(const HeadlessRenderer&) = delete;
  HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

  /// Renders a scene into a linear float image, one frame; makes the context current on
  /// the calling thread. Throws InputError (a size of 0 or beyond the driver's largest
  /// framebuffer, more lights than the renderer draws) and GlError.
  Image render(const Scene& scene, const RenderOptions& options,
               Shading shading = Shading::PerPixel);
  /// Makes the context current on the calling thread (for GL calls of one's own, or a
  /// Renderer of one's own on this context).
  void makeCurrent();
  /// The context's description (see Context::description); makes it current.
  std::string description();

 private:
  std::unique_ptr<Context> context_;
  std::unique_ptr<Renderer> renderer_;
};

/// Renders one picture headless with a HeadlessRenderer made for this call and released
/// after it (a context and the shaders each time); programs that draw several pictures keep
/// a HeadlessRenderer. Throws GlError when no context can be made.
Image renderGl(const Scene& scene, const RenderOptions& options,
               Shading shading = Shading::PerPixel);

}  // namespace illum::gl
