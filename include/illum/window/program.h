#pragma once
// The program API, in the spirit of libg3x: a program sets init / draw / anim / exit
// callbacks; inside draw it sets a material and draws primitives, meshes and lines.
//
//   illum::Program p("first", 640, 480);
//   p.setDraw([](illum::Draw& d) {
//     d.material({1, 0, 0}, 0.1f, 0.5f, 0.5f, 0.8f);
//     d.sphere({0, 0, 0}, 1.0f);
//   });
//   return p.run();
//
// run() opens a window with libg3x's mouse and keys, or, when ILLUM_SNAPSHOT=out.png is set
// (with ILLUM_FRAMES=N, default 1), draws N frames headless and writes the picture.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "illum/gl/renderer.h"
#include "illum/scene.h"

namespace illum {

/// What a draw callback draws with: the current material and transform, libg3x-style.
class Draw {
 public:
  /// Sets the material of what follows (as g3x_Material).
  void material(const Material& m) { material_ = m; }
  void material(glm::vec3 color, float ambi, float diff, float spec, float shine,
                float alpha = 0.0f) {
    material_ = Material(color, ambi, diff, spec, shine, alpha);
  }
  /// Transform stack (as glPushMatrix / glTranslate / glRotate / glScale).
  void pushMatrix() { stack_.push_back(current_); }
  void popMatrix();
  void translate(glm::vec3 t);
  void rotate(float degrees, glm::vec3 axis);
  void scale(glm::vec3 s);
  void scale(float s) { scale(glm::vec3(s)); }
  /// Resolution of the generated primitives that follow (default 32).
  void resolution(int r) { resolution_ = r; }
  /// Per-pixel or per-vertex (Gouraud) evaluation for what follows (default: the program's).
  void shading(gl::Shading s) { renderer_->setShading(s); }

  /// An exact sphere (per pixel) of that centre and radius, under the current transform.
  void sphere(glm::vec3 center, float radius);
  void sphere(float radius = 1.0f) { sphere(glm::vec3(0.0f), radius); }
  /// The generated primitives of illum/primitives.h, centred on the current origin.
  void cube(float size = 1.0f);
  void cylinder(float radius = 1.0f, float height = 2.0f);
  void cone(float radius = 1.0f, float height = 2.0f);
  void torus(float major = 1.0f, float minor = 0.25f);
  void plane(float size = 10.0f);
  /// A mesh of the program's (uploaded on first use; keep it alive and unchanged).
  void mesh(const Mesh& mesh);
  /// Unlit overlays in a flat colour, drawn over the lit surfaces.
  void line(glm::vec3 a, glm::vec3 b, glm::vec3 color = glm::vec3(1.0f));
  void arrow(glm::vec3 origin, glm::vec3 vector, glm::vec3 color = glm::vec3(1.0f));
  void point(glm::vec3 p, glm::vec3 color = glm::vec3(1.0f));
  void axes(float length = 1.0f);

 private:
  friend class Program;
  struct Cached {
    int kind;
    float a, b;
    int resolution;
    const void* source;
    std::size_t size;
    gl::Renderer::MeshHandle handle;
  };
  void drawCached(int kind, float a, float b, const Mesh* source);

  gl::Renderer* renderer_ = nullptr;
  Material material_;
  glm::mat4 current_{1.0f};
  std::vector<glm::mat4> stack_;
  int resolution_ = 32;
  std::vector<Cached> cache_;
  OverlayGeometry overlay_;
};

/// A program: a window (or a headless picture), callbacks, camera, lights and model.
class Program {
 public:
  /// A program named `name` (window title, snapshot names) drawing width x height pixels.
  Program(std::string name, int width, int height);
  ~Program();

  void setInit(std::function<void()> f) { init_ = std::move(f); }
  void setDraw(std::function<void(Draw&)> f) { draw_ = std::move(f); }
  /// The animation step; it runs between frames once SPACE starts it (paused at start, as
  /// in libg3x). Headless runs call it before every frame.
  void setAnim(std::function<void()> f) { anim_ = std::move(f); }
  void setExit(std::function<void()> f) { exit_ = std::move(f); }

  /// The camera (default: model.md §4's), lights (one white light at (5,5,5)), model, background.
  Camera& camera() { return frame_.camera; }
  std::vector<PointLight>& lights() { return frame_.lights; }
  void setModel(Model m) { frame_.model = m; }
  void setBackground(glm::vec3 c) { frame_.background = c; }
  /// How frames are drawn (per pixel by default; per vertex for Gouraud).
  gl::DrawOptions& options() { return options_; }

  /// Runs the program; returns the exit code (0, or 1 with a message on stderr).
  int run();

 private:
  friend class ProgramWindow;  // its window front end (src/window/program.cpp)
  int runWindow();
  int runHeadless(const std::string& out, int frames);
  int finish(int rc);
  int fail(const char* what);
  void frame();

  std::string name_;
  int width_, height_;
  std::function<void()> init_, anim_, exit_;
  std::function<void(Draw&)> draw_;
  Scene frame_;
  gl::DrawOptions options_;
  std::unique_ptr<gl::Renderer> renderer_;
  Draw drawer_;
};

}  // namespace illum
