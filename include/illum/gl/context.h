#pragma once
// Where an OpenGL 3.3 core context comes from: a headless EGL context (the EGL device
// platform on a GPU, Mesa's surfaceless platform and llvmpipe without one) or, in the
// viewer, a GLFW window. The renderer only assumes a current context.

#include <memory>
#include <string>

#include "illum/error.h"

namespace illum::gl {

/// An OpenGL problem that stops rendering (no display, no context, a shader that does not
/// compile); what() is one line.
class GlError : public Error {
 public:
  explicit GlError(const std::string& m) : Error(m) {}
};

/// An OpenGL context that can be made current on the calling thread.
class Context {
 public:
  virtual ~Context() = default;
  /// Makes the context current on this thread.
  virtual void makeCurrent() = 0;
  /// "EGL device (NVIDIA ...)" or "EGL surfaceless (llvmpipe ...)", with GL_RENDERER.
  virtual std::string description() const = 0;
};

/// Which OpenGL profile a context offers.
enum class Profile {
  Core,           ///< OpenGL 3.3 core (the renderer's)
  Compatibility,  ///< a compatibility profile where OpenGL 1.x calls work (legacy drawing)
};

/// A headless OpenGL context through EGL, already current. Tries the EGL device platform
/// (a real GPU) first, then Mesa's surfaceless platform; ILLUM_EGL_PLATFORM=device or
/// =surfaceless forces one. Throws GlError saying what is missing.
std::unique_ptr<Context> createHeadlessContext(Profile profile = Profile::Core);

/// For programs that draw frame after frame (the viewer, libg3x programs, the benchmarks,
/// a program-API program drawing big meshes): keeps the memory freed at the end of a frame in the
/// process (glibc's trim threshold raised to 512 MiB) instead of handing it back to the system. A
/// software rasteriser (llvmpipe) allocates and frees its per-frame memory every frame, and
/// faulting it in again doubled the frame time of a million-triangle mesh on this project's machine
/// (docs/performance.md). Process-wide, so it is the application's choice: the renderer
/// libraries (core, io, cpu, gl) never call it; applications do (the viewer, gl_bench), and
/// so do the window layer's loops that run a program's frames for it (the program API,
/// libg3x's g3x_MainStart, for C programs that cannot call it). Nothing happens outside glibc.
void keepFrameMemory();

}  // namespace illum::gl
