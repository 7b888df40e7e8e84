// The program API: libg3x-style callbacks over the OpenGL renderer, in a GLFW window with
// libg3x's mouse and keys, or headless (ILLUM_SNAPSHOT / ILLUM_FRAMES).

#include "illum/window/program.h"

#include <epoxy/gl.h>
// GLFW after epoxy.
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>

#include "illum/error.h"
#include "illum/gl/context.h"
#include "illum/window/window.h"
#include "illum/interaction.h"
#include "illum/primitives.h"
#include "illum/transform.h"
#include "illum/io/image_file.h"
#include "illum/io/snapshot.h"

namespace illum {

// --- Draw --------------------------------------------------------------------------------

void Draw::popMatrix() {
  if (stack_.empty()) {
    std::fprintf(stderr, "illum: popMatrix without pushMatrix (ignored)\n");
    return;
  }
  current_ = stack_.back();
  stack_.pop_back();
}

void Draw::translate(glm::vec3 t) { current_ = current_ * translation(t); }
void Draw::rotate(float degrees, glm::vec3 axis) { current_ = current_ * rotation(degrees, axis); }
void Draw::scale(glm::vec3 s) { current_ = current_ * scaling(s); }

void Draw::sphere(glm::vec3 center, float radius) {
  renderer_->drawSphere(material_, current_ * translation(center) * scaling(glm::vec3(radius)));
}

enum PrimitiveKind { kCube, kCylinder, kCone, kTorus, kPlane, kUserMesh };

// Draws a generated primitive or a user mesh, uploading it the first time it is seen.
void Draw::drawCached(int kind, float a, float b, const Mesh* source) {
  const std::size_t size = source ? source->triangles.size() : 0;
  for (const Cached& c : cache_)
    if (c.kind == kind && c.a == a && c.b == b && c.resolution == resolution_ && c.source == source &&
        c.size == size) {
      renderer_->drawMesh(c.handle, material_, current_);
      return;
    }
  Mesh m;
  switch (kind) {
    case kCube: m = makeCube(a, std::max(1, resolution_ / 32)); break;
    case kCylinder: m = makeCylinder(a, b, resolution_); break;
    case kCone: m = makeCone(a, b, resolution_); break;
    case kTorus: m = makeTorus(a, b, resolution_); break;
    case kPlane: m = makePlane(a, 1); break;
    default: break;
  }
  const gl::Renderer::MeshHandle h = renderer_->uploadMesh(source ? *source : m);
  cache_.push_back(Cached{kind, a, b, resolution_, source, size, h});
  renderer_->drawMesh(h, material_, current_);
}

void Draw::cube(float size) { drawCached(kCube, size, 0.0f, nullptr); }
void Draw::cylinder(float radius, float height) { drawCached(kCylinder, radius, height, nullptr); }
void Draw::cone(float radius, float height) { drawCached(kCone, radius, height, nullptr); }
void Draw::torus(float major, float minor) { drawCached(kTorus, major, minor, nullptr); }
void Draw::plane(float size) { drawCached(kPlane, size, 0.0f, nullptr); }
void Draw::mesh(const Mesh& m) { drawCached(kUserMesh, 0.0f, 0.0f, &m); }

static glm::vec3 apply(const glm::mat4& M, glm::vec3 p) { return glm::vec3(M * glm::vec4(p, 1.0f)); }

void Draw::line(glm::vec3 a, glm::vec3 b, glm::vec3 color) {
  addLine(overlay_, apply(current_, a), apply(current_, b), color);
}
void Draw::arrow(glm::vec3 origin, glm::vec3 vector, glm::vec3 color) {
  const glm::vec3 o = apply(current_, origin);
  addArrow(overlay_, o, apply(current_, origin + vector) - o, color);
}
void Draw::point(glm::vec3 p, glm::vec3 color) { addPoint(overlay_, apply(current_, p), color); }
void Draw::axes(float length) { addAxes(overlay_, apply(current_, glm::vec3(0.0f)), length); }

// --- Program -----------------------------------------------------------------------------

Program::Program(std::string name, int width, int height)
    : name_(std::move(name)), width_(width), height_(height) {
  options_.width = width;
  options_.height = height;
}

Program::~Program() = default;

void Program::frame() {
  drawer_.renderer_ = renderer_.get();
  drawer_.current_ = glm::mat4(1.0f);
  drawer_.stack_.clear();
  drawer_.overlay_.lines.clear();
  drawer_.overlay_.points.clear();
  renderer_->beginFrame(frame_, options_);
  if (draw_) draw_(drawer_);
  renderer_->endFrame();
  renderer_->drawOverlay(frame_, drawer_.overlay_, options_);
}

// Releases the GPU objects while the context still exists; returns rc.
int Program::finish(int rc) {
  drawer_.cache_.clear();
  renderer_.reset();
  return rc;
}

int Program::fail(const char* what) {
  std::fprintf(stderr, "illum: %s: %s\n", name_.c_str(), what);
  return finish(1);
}

int Program::run() {
  if (width_ <= 0 || height_ <= 0) {
    std::fprintf(stderr, "illum: %s: the window size must be positive, got %dx%d\n", name_.c_str(), width_, height_);
    return 1;
  }
  const char* snap = std::getenv("ILLUM_SNAPSHOT");
  if (snap && *snap) {
    const char* f = std::getenv("ILLUM_FRAMES");
    const int frames = f && *f ? std::atoi(f) : 1;
    if (frames <= 0) {
      std::fprintf(stderr, "illum: ILLUM_FRAMES must be a positive integer, got \"%s\"\n", f);
      return 1;
    }
    return runHeadless(snap, frames);
  }
  return runWindow();
}

int Program::runHeadless(const std::string& out, int frames) {
  try {
    auto context = gl::createHeadlessContext();
    if (frames > 1) gl::keepFrameMemory();
    renderer_ = std::make_unique<gl::Renderer>();
    gl::Framebuffer fb(width_, height_);
    fb.bind();
    if (init_) init_();
    for (int i = 0; i < frames; ++i) {  // N times anim + draw
      if (anim_) anim_();
      fb.bind();
      frame();
    }
    writePng(to8bit(fb.read()), out);
    if (exit_) exit_();
    return finish(0);
  } catch (const gl::GlError& e) {
    return fail(e.what());
  } catch (const InputError& e) {
    return fail(e.what());
  }
}

namespace {

// Window-mode state reached from the GLFW callbacks.
struct WindowState {
  Program* program;
  Scene* frame;
  gl::DrawOptions* options;
  Orbit orbit;
  bool left = false, middle = false, lightMode = false, animate = false, axes = false;
  bool png = false, jpg = false, fullscreen = false;
  double lastX = 0, lastY = 0;
  bool pointerKnown = false;  // lastX/lastY come from a motion event
  int height = 0;
};

WindowState* stateOf(GLFWwindow* w) { return static_cast<WindowState*>(glfwGetWindowUserPointer(w)); }

void printHelp(const WindowState& s) {
  const Camera& c = s.frame->camera;
  std::printf(
      "keys: ESC/Ctrl+q quit, ? help, Ctrl+f full screen, Ctrl+r axes, Ctrl+w background,\n"
      "      Ctrl+p/Ctrl+j PNG/JPEG snapshot, x/X y/Y z/Z move the light, SPACE animation,\n"
      "      TAB wireframe; mouse: left drag orbit, wheel zoom, middle drag pan,\n"
      "      right click: the mouse moves the camera / the light\n"
      "camera (%.3f, %.3f, %.3f) theta %.3f phi %.3f dist %.3f\n",
      c.position.x, c.position.y, c.position.z, s.orbit.theta, s.orbit.phi, s.orbit.dist);
  for (std::size_t i = 0; i < s.frame->lights.size(); ++i) {
    const glm::vec3 p = s.frame->lights[i].position;
    std::printf("light %zu (%.3f, %.3f, %.3f)\n", i, p.x, p.y, p.z);
  }
  std::fflush(stdout);
}

}  // namespace

int Program::runWindow() {
  try {
    gl::Window window(name_, width_, height_);
    gl::keepFrameMemory();
    renderer_ = std::make_unique<gl::Renderer>();
    gl::Framebuffer fb(width_, height_);
    WindowState s{this, &frame_, &options_, Orbit::of(frame_.camera)};
    s.height = height_;
    glfwSetWindowUserPointer(window.handle(), &s);
    glfwSetKeyCallback(window.handle(), [](GLFWwindow* w, int key, int, int action, int mods) {
      WindowState& s = *stateOf(w);
      if (action != GLFW_PRESS) return;
      const bool ctrl = mods & GLFW_MOD_CONTROL;
      if (key == GLFW_KEY_ESCAPE || (ctrl && key == GLFW_KEY_Q)) glfwSetWindowShouldClose(w, GLFW_TRUE);
      else if (ctrl && key == GLFW_KEY_F) s.fullscreen = true;
      else if (ctrl && key == GLFW_KEY_R) s.axes = !s.axes;
      else if (ctrl && key == GLFW_KEY_W) {
        const glm::vec3 b = s.frame->background;
        s.frame->background = glm::vec3((b.r + b.g + b.b) / 3.0f < 0.5f ? 1.0f : 0.0f);
      } else if (ctrl && key == GLFW_KEY_P) s.png = true;
      else if (ctrl && key == GLFW_KEY_J) s.jpg = true;
      else if (key == GLFW_KEY_TAB) s.options->wireframe = !s.options->wireframe;
      else if (key == GLFW_KEY_SPACE) s.animate = !s.animate;
    });
    glfwSetCharCallback(window.handle(), [](GLFWwindow* w, unsigned int c) {
      WindowState& s = *stateOf(w);
      glm::vec3 d(0.0f);
      switch (c) {
        case '?': printHelp(s); return;
        case 'x': d.x = -kLightKeyStep; break;
        case 'X': d.x = kLightKeyStep; break;
        case 'y': d.y = -kLightKeyStep; break;
        case 'Y': d.y = kLightKeyStep; break;
        case 'z': d.z = -kLightKeyStep; break;
        case 'Z': d.z = kLightKeyStep; break;
        default: return;
      }
      if (!s.frame->lights.empty()) s.frame->lights[0].position += d;
    });
    glfwSetMouseButtonCallback(window.handle(), [](GLFWwindow* w, int button, int action, int) {
      WindowState& s = *stateOf(w);
      // The drag starts where the motion events left the pointer (lastX/lastY, kept by the
      // cursor callback); querying the pointer here would skip moves a loaded machine has
      // not handled yet.
      if (!s.pointerKnown) glfwGetCursorPos(w, &s.lastX, &s.lastY);
      if (button == GLFW_MOUSE_BUTTON_LEFT) s.left = action == GLFW_PRESS;
      if (button == GLFW_MOUSE_BUTTON_MIDDLE) s.middle = action == GLFW_PRESS;
      if (button == GLFW_MOUSE_BUTTON_RIGHT && action == GLFW_PRESS) s.lightMode = !s.lightMode;
    });
    glfwSetCursorPosCallback(window.handle(), [](GLFWwindow* w, double x, double y) {
      WindowState& s = *stateOf(w);
      const float dx = static_cast<float>(x - s.lastX), dy = static_cast<float>(y - s.lastY);
      s.lastX = x;
      s.lastY = y;
      s.pointerKnown = true;
      if (s.left && s.lightMode && !s.frame->lights.empty()) {
        orbitLight(s.frame->lights[0], dx, dy);
      } else if (s.left) {
        s.orbit.drag(dx, dy);
        s.orbit.apply(s.frame->camera);
      } else if (s.middle) {
        panCamera(s.frame->camera, dx, dy, s.height);
      }
    });
    glfwSetScrollCallback(window.handle(), [](GLFWwindow* w, double, double dy) {
      WindowState& s = *stateOf(w);
      if (s.lightMode && !s.frame->lights.empty()) {
        wheelLight(s.frame->lights[0], dy);
      } else {
        s.orbit.wheel(dy);
        s.orbit.apply(s.frame->camera);
      }
    });

    fb.bind();
    if (init_) init_();
    s.orbit = Orbit::of(frame_.camera);  // init may have moved the camera
    while (!window.shouldClose()) {
      glfwPollEvents();
      if (s.animate && anim_) anim_();
      if (s.fullscreen) window.toggleFullscreen(), s.fullscreen = false;
      fb.bind();
      frame();
      if (s.axes) {
        OverlayGeometry axes;
        addAxes(axes, frame_.camera.target, 1.0f);
        renderer_->drawOverlay(frame_, axes, options_);
      }
      if (s.png || s.jpg) {
        try {
          const std::string file = saveSnapshot(to8bit(fb.read()), name_, s.png ? "png" : "jpg");
          std::fprintf(stderr, "%s: wrote %s\n", name_.c_str(), file.c_str());
        } catch (const InputError& e) {
          std::fprintf(stderr, "illum: %s\n", e.what());
        }
        s.png = s.jpg = false;
      }
      int fbW = 0, fbH = 0;
      window.showTopLeft(fb, height_, glm::vec3(0.0f), fbW, fbH);
      window.swapBuffers();
    }
    if (exit_) exit_();
    return finish(0);
  } catch (const gl::GlError& e) {
    return fail(e.what());
  } catch (const InputError& e) {
    return fail(e.what());
  }
}

}  // namespace illum
