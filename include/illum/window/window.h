#pragma once
// A GLFW window with an OpenGL 3.3 core context (the viewer's context; see context.h for
// the headless one).

#include <memory>
#include <string>

#include "illum/gl/context.h"

#include <glm/vec3.hpp>

struct GLFWwindow;

namespace illum::gl {

class Framebuffer;

/// A window and its current OpenGL 3.3 core context.
class Window : public Context {
 public:
  /// Opens a width x height window (client area) with an OpenGL 3.3 core context, or with
  /// GLFW's default context for Profile::Compatibility (OpenGL 1.x calls work: the libg3x
  /// layer). Throws GlError in one line when there is no display or no suitable OpenGL,
  /// ending with `headless`: how to make pictures without a window.
  Window(const std::string& title, int width, int height, Profile profile = Profile::Core,
         const std::string& headless =
             "for pictures without a window use `illum render --renderer gl`");
  ~Window() override;
  void makeCurrent() override;
  std::string description() const override;
  /// The GLFW handle, for input callbacks and the UI toolkit.
  GLFWwindow* handle() const { return window_; }
  /// True once the user asked to close the window.
  bool shouldClose() const;
  void swapBuffers();
  /// Clears the window's framebuffer with `clear` and copies `fb` (a view `height` pixels
  /// high) to its top-left corner; the window's framebuffer stays bound and its size is
  /// returned, for the UI drawn next.
  void showTopLeft(const Framebuffer& fb, int height, glm::vec3 clear, int& fbWidth, int& fbHeight);
  /// Switches between windowed and full-screen on the primary monitor.
  void toggleFullscreen();

 private:
  GLFWwindow* window_ = nullptr;
  int windowedX_ = 0, windowedY_ = 0, windowedW_ = 0, windowedH_ = 0;
};

}  // namespace illum::gl
