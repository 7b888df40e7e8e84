// The viewer's context: a GLFW window with OpenGL 3.3 core.

#include <epoxy/gl.h>
// GLFW after epoxy: epoxy provides the GL declarations.
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <string>

#include "illum/gl/renderer.h"
#include "illum/window/window.h"

namespace illum::gl {
namespace {
std::string gLastError;
void onGlfwError(int, const char* description) { gLastError = description ? description : ""; }
}  // namespace

Window::Window(const std::string& title, int width, int height, Profile profile,
               const std::string& headless) {
  glfwSetErrorCallback(onGlfwError);
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland))
    throw GlError("no display (DISPLAY is not set); " + headless);
  if (!glfwInit())
    throw GlError("cannot open the display \"" + std::string(display ? display : "") +
                  "\": " + gLastError + "; " + headless);
  glfwDefaultWindowHints();  // Compatibility: GLFW's default context, where OpenGL 1.x works
  if (profile == Profile::Core) {
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 0);
  }
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw GlError(std::string("cannot create an OpenGL ") +
                  (profile == Profile::Core ? "3.3 core" : "compatibility") +
                  " window: " + gLastError);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
}

Window::~Window() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

void Window::makeCurrent() { glfwMakeContextCurrent(window_); }

std::string Window::description() const {
  const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string("GLFW window (") + (r ? r : "?") + ")";
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }

void Window::swapBuffers() { glfwSwapBuffers(window_); }

void Window::showTopLeft(const Framebuffer& fb, int height, glm::vec3 clear, int& fbWidth,
                         int& fbHeight) {
  glfwGetFramebufferSize(window_, &fbWidth, &fbHeight);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fbWidth, fbHeight);
  glClearColor(clear.r, clear.g, clear.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  fb.blitToWindow(0, fbHeight - height);
}

void Window::toggleFullscreen() {
  if (glfwGetWindowMonitor(window_)) {
    glfwSetWindowMonitor(window_, nullptr, windowedX_, windowedY_, windowedW_, windowedH_, 0);
    return;
  }
  GLFWmonitor* monitor = glfwGetPrimaryMonitor();
  if (!monitor) return;
  glfwGetWindowPos(window_, &windowedX_, &windowedY_);
  glfwGetWindowSize(window_, &windowedW_, &windowedH_);
  const GLFWvidmode* mode = glfwGetVideoMode(monitor);
  glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
}

}  // namespace illum::gl
