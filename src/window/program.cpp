// The program API: libg3x-style callbacks over the OpenGL renderer, in a GLFW window with
// libg3x's mouse and keys, or headless (ILLUM_SNAPSHOT / ILLUM_FRAMES).

#include "illum/window/program.h"

#include <cstdio>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>

#include "illum/error.h"
#include "illum/gl/context.h"
#include "illum/interaction.h"
#include "illum/io/image_file.h"
#include "illum/io/snapshot.h"
#include "illum/log.h"
#include "illum/primitives.h"
#include "illum/transform.h"
#include "illum/window/actions.h"
#include "illum/window/headless_run.h"
#include "illum/window/loop.h"
#include "illum/window/window.h"

namespace illum {

// --- Draw --------------------------------------------------------------------------------

void Draw::popMatrix() {
  if (stack_.empty()) {
    logMessage(LogLevel::Error, "popMatrix without pushMatrix (ignored)");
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
    if (c.kind == kind && c.a == a && c.b == b && c.resolution == resolution_ &&
        c.source == source && c.size == size) {
      renderer_->drawMesh(c.handle, material_, current_);
      return;
    }
  Mesh m;
  switch (kind) {
    case kCube:
      m = makeCube(a, std::max(1, resolution_ / 32));
      break;
    case kCylinder:
      m = makeCylinder(a, b, resolution_);
      break;
    case kCone:
      m = makeCone(a, b, resolution_);
      break;
    case kTorus:
      m = makeTorus(a, b, resolution_);
      break;
    case kPlane:
      m = makePlane(a, 1);
      break;
    default:
      break;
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

static glm::vec3 apply(const glm::mat4& M, glm::vec3 p) {
  return glm::vec3(M * glm::vec4(p, 1.0f));
}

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
  logMessage(LogLevel::Error, name_ + ": " + what);
  return finish(1);
}

int Program::run() {
  if (width_ <= 0 || height_ <= 0) {
    logMessage(LogLevel::Error, name_ + ": the window size must be positive, got " +
                                    std::to_string(width_) + "x" + std::to_string(height_));
    return 1;
  }
  const char* snap = std::getenv("ILLUM_SNAPSHOT");
  if (snap && *snap) {
    int frames = 1;
    try {
      frames = window::headlessFrames("ILLUM_FRAMES", 1, 1);  // default 1
    } catch (const InputError& e) {
      logMessage(LogLevel::Error, e.what());
      return 1;
    }
    return runHeadless(snap, frames);
  }
  return runWindow();
}

int Program::runHeadless(const std::string& out, int frames) {
  try {
    window::HeadlessRun run;
    run.width = width_;
    run.height = height_;
    run.frames = frames;
    run.snapshot = out;
    run.start = [&] {
      if (frames > 1) gl::keepFrameMemory();
      renderer_ = std::make_unique<gl::Renderer>();
      if (init_) init_();
    };
    run.frame = [&](int) {  // N times anim + draw
      if (anim_) anim_();
      frame();
      return true;
    };
    run.finish = [&] {
      if (exit_) exit_();
      finish(0);  // the GPU objects go while the context exists
    };
    window::runHeadless(run);
    return 0;
  } catch (const gl::GlError& e) {
    return fail(e.what());
  } catch (const InputError& e) {
    return fail(e.what());
  }
}

// The program in a window: the table's keys and mouse (illum/window/actions.h, column
// kProgram) on the program's camera and first light, driven by the window loop.
class ProgramWindow : public window::Frontend {
 public:
  ProgramWindow(Program& p, gl::Framebuffer& fb)
      : p_(p), fb_(fb), orbit_(Orbit::of(p.frame_.camera)) {}
  /// Reads the camera's orbit again (after init moved the camera).
  void readCamera() { orbit_ = Orbit::of(p_.frame_.camera); }

  unsigned frontEnd() const override { return window::kProgram; }

  void onAction(window::Action a, const window::Event& e) override {
    using window::Action;
    Scene& f = p_.frame_;
    PointLight* light = f.lights.empty() ? nullptr : &f.lights[0];
    switch (a) {
      case Action::Help:
        printHelp();
        break;
      case Action::Axes:
        axes_ = !axes_;
        break;
      case Action::Background:
        f.background = window::toggledBackground(f.background);
        break;
      case Action::SnapshotPng:
        snapshot_ = "png";
        break;
      case Action::SnapshotJpg:
        snapshot_ = "jpg";
        break;
      case Action::LightXMinus:
        moveLight(glm::vec3(-kLightKeyStep, 0, 0));
        break;
      case Action::LightXPlus:
        moveLight(glm::vec3(kLightKeyStep, 0, 0));
        break;
      case Action::LightYMinus:
        moveLight(glm::vec3(0, -kLightKeyStep, 0));
        break;
      case Action::LightYPlus:
        moveLight(glm::vec3(0, kLightKeyStep, 0));
        break;
      case Action::LightZMinus:
        moveLight(glm::vec3(0, 0, -kLightKeyStep));
        break;
      case Action::LightZPlus:
        moveLight(glm::vec3(0, 0, kLightKeyStep));
        break;
      case Action::Animate:
        animate_ = !animate_;
        break;
      case Action::Wireframe:
        p_.options_.wireframe = !p_.options_.wireframe;
        break;
      case Action::MouseMode:
        lightMode_ = !lightMode_;
        break;
      case Action::Orbit:
        if (lightMode_ && light) {
          orbitLight(*light, e.dx, e.dy);
        } else {
          orbit_.drag(e.dx, e.dy);
          orbit_.apply(f.camera);
        }
        break;
      case Action::Pan:
        panCamera(f.camera, e.dx, e.dy, p_.height_);
        break;
      case Action::Zoom:
        if (lightMode_ && light) {
          wheelLight(*light, e.steps);
        } else {
          orbit_.wheel(e.steps);
          orbit_.apply(f.camera);
        }
        break;
      default:
        break;
    }
  }

  bool frame(gl::Window& window) override {
    if (animate_ && p_.anim_) p_.anim_();
    fb_.bind();
    p_.frame();
    if (axes_) {
      OverlayGeometry axes;
      addAxes(axes, p_.frame_.camera.target, 1.0f);
      p_.renderer_->drawOverlay(p_.frame_, axes, p_.options_);
    }
    if (!snapshot_.empty()) {
      try {
        const std::string file = saveSnapshot(to8bit(fb_.read()), p_.name_, snapshot_);
        std::fprintf(stderr, "%s: wrote %s\n", p_.name_.c_str(), file.c_str());
      } catch (const InputError& e) {
        logMessage(LogLevel::Error, e.what());
      }
      snapshot_.clear();
    }
    int fbW = 0, fbH = 0;
    window.showTopLeft(fb_, p_.height_, glm::vec3(0.0f), fbW, fbH);
    return true;
  }

 private:
  void moveLight(glm::vec3 d) {
    if (!p_.frame_.lights.empty()) p_.frame_.lights[0].position += d;
  }
  // `?`: the keys (generated from the table), the camera and the lights, on stdout.
  void printHelp() const {
    const Camera& c = p_.frame_.camera;
    std::printf("%scamera (%.3f, %.3f, %.3f) theta %.3f phi %.3f dist %.3f\n",
                window::helpText(window::kProgram).c_str(), c.position.x, c.position.y,
                c.position.z, orbit_.theta, orbit_.phi, orbit_.dist);
    for (std::size_t i = 0; i < p_.frame_.lights.size(); ++i) {
      const glm::vec3 q = p_.frame_.lights[i].position;
      std::printf("light %zu (%.3f, %.3f, %.3f)\n", i, q.x, q.y, q.z);
    }
    std::fflush(stdout);
  }

  Program& p_;
  gl::Framebuffer& fb_;
  Orbit orbit_;
  bool lightMode_ = false, animate_ = false, axes_ = false;
  std::string snapshot_;  // "png" or "jpg": asked by a key, written after the next frame
};

int Program::runWindow() {
  try {
    gl::Window window(name_, width_, height_);
    gl::keepFrameMemory();
    renderer_ = std::make_unique<gl::Renderer>();
    gl::Framebuffer fb(width_, height_);
    ProgramWindow front(*this, fb);
    window::Loop loop(window, front);
    fb.bind();
    if (init_) init_();
    front.readCamera();  // init may have moved the camera
    loop.run();
    if (exit_) exit_();
    return finish(0);
  } catch (const gl::GlError& e) {
    return fail(e.what());
  } catch (const InputError& e) {
    return fail(e.what());
  }
}

}  // namespace illum
