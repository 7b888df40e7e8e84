// The viewer's main loop: the scene drawn by the OpenGL renderer into an offscreen
// framebuffer (the 3D view, W x H), shown in a GLFW window beside Dear ImGui panels.

#include "viewer.h"

#include <epoxy/gl.h>
// GLFW after epoxy.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

#include "illum/error.h"
#include "illum/gl/renderer.h"
#include "illum/interaction.h"
#include "illum/io/image_file.h"
#include "illum/io/scene_files.h"
#include "illum/io/snapshot.h"
#include "illum/scene_file.h"
#include "illum/transform.h"
#include "illum/window/actions.h"
#include "illum/window/loop.h"
#include "illum/window/window.h"
#include "input.h"
#include "panels.h"

namespace illum::viewer {
namespace {

constexpr int kPanelWidth = 380;
constexpr float kLightStep = kLightKeyStep;  // libg3x's x/X y/Y z/Z step

// What tells that a file changed: its modification time, size and inode together (an editor
// that saves twice within the clock's tick, or replaces the file by a rename, still shows).
long long mtimeOf(const std::string& path) {
  struct stat st;
  if (stat(path.c_str(), &st) != 0) return 0;
  const long long t = static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
  return t ^ (static_cast<long long>(st.st_size) * 0x9E3779B97F4A7C15LL) ^
         (static_cast<long long>(st.st_ino) << 32);
}

void snapshot(ViewState& s, const gl::Framebuffer& fb, const std::string& ext) {
  try {
    const std::string name = saveSnapshot(to8bit(fb.read()), s.sceneName, ext);
    s.status = "snapshot " + name;
    std::fprintf(stderr, "illum view: wrote %s\n", name.c_str());
  } catch (const InputError& e) {
    s.status = e.what();
    std::fprintf(stderr, "illum view: %s\n", e.what());
  }
}

// Adds to the panel's status what the OpenGL picture leaves out of the scene (gl::glOmissions).
void addOmissionNotes(ViewState& s) {
  for (const std::string& note : gl::glOmissions(s.scene))
    s.status += (s.status.empty() ? "note: " : "\nnote: ") + note;
}

// Reloads the scene when its file changed on disk (checked twice a second). The user's
// camera stays unless the file's camera itself changed.
void reloadIfChanged(ViewState& s, Camera& fileCamera) {
  const auto now = std::chrono::steady_clock::now();
  if (now - s.lastCheck < std::chrono::milliseconds(500)) return;
  s.lastCheck = now;
  const long long m = mtimeOf(s.scenePath);
  if (m == 0 || m == s.sceneMtime) return;
  s.sceneMtime = m;
  try {
    Scene fresh = loadScene(s.scenePath);
    const bool cameraChanged = fresh.camera.position != fileCamera.position ||
                               fresh.camera.target != fileCamera.target ||
                               fresh.camera.fovy != fileCamera.fovy;
    fileCamera = fresh.camera;
    if (!cameraChanged) fresh.camera = s.scene.camera;
    s.scene = std::move(fresh);
    if (cameraChanged) s.readCamera();
    s.geometryChanged = true;
    s.loadError.clear();
    s.status = "reloaded " + s.scenePath;
    std::fprintf(stderr, "illum view: reloaded %s\n", s.scenePath.c_str());  // for scripts
    addOmissionNotes(s);
  } catch (const InputError& e) {
    s.loadError = e.what();  // keep showing the last good scene
    std::fprintf(stderr, "illum: reload failed, the last good scene stays: %s\n", e.what());
  }
}

// Arrows along the normals: at (at most ~400) vertices of each mesh, and on a 16 x 8 grid
// of each exact sphere.
void addNormals(const Scene& scene, float length, gl::Overlay& ov) {
  const glm::vec3 color(0.3f, 1.0f, 0.5f);
  for (const Object& o : scene.objects) {
    const glm::mat3 nm = normalMatrix(o.worldFromObject);
    if (o.kind == Object::Kind::Sphere) {
      for (int i = 0; i < 16; ++i)
        for (int j = 1; j < 8; ++j) {
          const float t = 6.2831853f * i / 16, p = -1.5707963f + 3.1415926f * j / 8;
          const glm::vec3 n(std::cos(t) * std::cos(p), std::sin(t) * std::cos(p), std::sin(p));
          addArrow(ov, glm::vec3(o.worldFromObject * glm::vec4(n, 1.0f)),
                   length * glm::normalize(nm * n), color);
        }
      continue;
    }
    const Mesh& m = o.mesh;
    if (m.normals.size() != m.positions.size()) continue;
    const std::size_t step = std::max<std::size_t>(1, m.positions.size() / 400);
    for (std::size_t k = 0; k < m.positions.size(); k += step)
      addArrow(ov, glm::vec3(o.worldFromObject * glm::vec4(m.positions[k], 1.0f)),
               length * glm::normalize(nm * m.normals[k]), color);
  }
}

void buildOverlay(const ViewState& s, gl::Overlay& ov) {
  ov.lines.clear();
  ov.points.clear();
  if (s.showAxes) addAxes(ov, glm::vec3(0.0f), 1.0f);
  if (s.showNormals) addNormals(s.scene, 0.04f * s.dist, ov);
  if (s.mouseMovesLight || s.showAxes)
    for (const PointLight& L : s.scene.lights)
      addPoint(ov, L.position, glm::vec3(1.0f, 1.0f, 0.3f));
  if (s.probe.active && !s.scene.lights.empty()) {
    const PickedPoint& p = s.probe.point;
    const PointLight& L = s.scene.lights[static_cast<std::size_t>(s.selectedLight)];
    // The vectors as the model computes them (docs/model.md §1).
    const LightTerms t = lightTerms(probeContext(s), s.scene.objects[p.object].material, p.position,
                                    p.normal, s.scene.camera.position, L);
    const float k = 0.12f * s.dist;  // unit vectors, drawn at a size readable from the camera
    addArrow(ov, p.position, k * t.N, glm::vec3(0.2f, 1.0f, 0.2f));      // N
    addArrow(ov, p.position, k * t.w, glm::vec3(1.0f, 1.0f, 0.2f));      // w
    addArrow(ov, p.position, k * t.wr, glm::vec3(1.0f, 0.3f, 1.0f));     // w_r
    addArrow(ov, p.position, k * t.toEye, glm::vec3(0.2f, 1.0f, 1.0f));  // −u
    addLine(ov, p.position, L.position, glm::vec3(0.6f, 0.6f, 0.2f));
  }
}

// The state at exit, for scripts and tests: {"camera": {...}, "lights": [...], ...}.
void printState(const ViewState& s) {
  const Camera& c = s.scene.camera;
  std::printf(
      "{\"camera\": {\"theta\": %.6f, \"phi\": %.6f, \"dist\": %.6f, "
      "\"position\": [%.6f, %.6f, %.6f], \"target\": [%.6f, %.6f, %.6f]},\n",
      s.theta, s.phi, s.dist, c.position.x, c.position.y, c.position.z, c.target.x, c.target.y,
      c.target.z);
  std::printf(" \"lights\": [");
  for (std::size_t i = 0; i < s.scene.lights.size(); ++i) {
    const glm::vec3 p = s.scene.lights[i].position;
    std::printf("%s[%.6f, %.6f, %.6f]", i ? ", " : "", p.x, p.y, p.z);
  }
  std::printf(
      "],\n \"wireframe\": %s, \"axes\": %s, \"help\": %s, \"animate\": %s, "
      "\"mouse_moves_light\": %s, \"probe\": %s,\n \"background\": [%.3f, %.3f, %.3f]}\n",
      s.draw.wireframe ? "true" : "false", s.showAxes ? "true" : "false",
      s.showHelp ? "true" : "false", s.animate ? "true" : "false",
      s.mouseMovesLight ? "true" : "false", s.probe.active ? "true" : "false", s.scene.background.r,
      s.scene.background.g, s.scene.background.b);
  std::fflush(stdout);
}

// The viewer in its window: the table's keys and mouse (illum/window/actions.h, column
// kViewer) on the view state, and one frame: reload, animation, the 3D view, the panels.
class ViewerWindow : public window::Frontend {
 public:
  ViewerWindow(ViewState& s, const ViewerOptions& o, gl::Renderer& renderer, gl::Framebuffer& fb,
               Camera& fileCamera)
      : s_(s), o_(o), renderer_(renderer), fb_(fb), fileCamera_(fileCamera) {
    overlay_.lines.reserve(64);
    overlay_.points.reserve(16);
  }
  /// 1 when the --screenshot could not be written, else 0.
  int exitCode() const { return rc_; }

  unsigned frontEnd() const override { return window::kViewer; }
  bool keyboardCaptured() const override { return ImGui::GetIO().WantCaptureKeyboard; }
  bool mouseCaptured(double x, double y) const override {
    return ImGui::GetIO().WantCaptureMouse || x >= s_.viewWidth || y >= s_.viewHeight;
  }

  void onAction(window::Action a, const window::Event& e) override {
    using window::Action;
    ViewState& s = s_;
    switch (a) {
      case Action::Help:
        s.showHelp = !s.showHelp;
        break;
      case Action::Axes:
        s.showAxes = !s.showAxes;
        break;
      case Action::Background:
        s.scene.background = window::toggledBackground(s.scene.background);
        break;
      case Action::SnapshotPng:
        s.pendingPng = true;
        break;
      case Action::SnapshotJpg:
        s.pendingJpg = true;
        break;
      case Action::LightXMinus:
        moveLight(s, glm::vec3(-kLightStep, 0, 0));
        break;
      case Action::LightXPlus:
        moveLight(s, glm::vec3(kLightStep, 0, 0));
        break;
      case Action::LightYMinus:
        moveLight(s, glm::vec3(0, -kLightStep, 0));
        break;
      case Action::LightYPlus:
        moveLight(s, glm::vec3(0, kLightStep, 0));
        break;
      case Action::LightZMinus:
        moveLight(s, glm::vec3(0, 0, -kLightStep));
        break;
      case Action::LightZPlus:
        moveLight(s, glm::vec3(0, 0, kLightStep));
        break;
      case Action::Animate:
        s.animate = !s.animate;
        break;
      case Action::Wireframe:
        s.draw.wireframe = !s.draw.wireframe;
        break;
      case Action::MouseMode:  // libg3x's right-click menu: mouse -> cam | light
        s.mouseMovesLight = !s.mouseMovesLight;
        s.status = s.mouseMovesLight ? "mouse moves the light" : "mouse moves the camera";
        break;
      case Action::Orbit:
        orbitDrag(s, e.dx, e.dy);
        break;
      case Action::Pan:
        panDrag(s, e.dx, e.dy);
        break;
      case Action::Zoom:
        mouseWheel(s, e.steps);
        break;
      case Action::Probe:
        probeAt(s, e.x, e.y);
        break;
      default:
        break;
    }
  }

  bool frame(gl::Window& window) override {
    ViewState& s = s_;
    const auto now = std::chrono::steady_clock::now();
    const float dt = std::chrono::duration<float>(now - last_).count();
    last_ = now;
    reloadIfChanged(s, fileCamera_);
    if (s.animate && !s.scene.lights.empty()) {
      glm::vec3& p = s.scene.lights[static_cast<std::size_t>(s.selectedLight)].position;
      const float a = s.lightSpin * dt, c = std::cos(a), sn = std::sin(a);
      p = glm::vec3(c * p.x - sn * p.y, sn * p.x + c * p.y, p.z);
    }
    s.frameMs = s.frameMs > 0 ? 0.9f * s.frameMs + 0.1f * 1000.0f * dt : 1000.0f * dt;
    if (s.geometryChanged) {
      renderer_.setScene(s.scene);
      s.triangles = 0;
      s.meshes = 0;
      for (const Object& obj : s.scene.objects)
        if (obj.kind == Object::Kind::Mesh) {
          s.triangles += obj.mesh.triangleCount();
          ++s.meshes;
        }
      s.picker.reset();
      s.probe.active = false;
      s.geometryChanged = false;
    }
    fb_.bind();
    renderer_.draw(s.scene, s.draw);
    s.culledMeshes = renderer_.culledDraws();
    s.submittedTriangles = renderer_.submittedTriangles();
    buildOverlay(s, overlay_);
    renderer_.drawOverlay(s.scene, overlay_, s.draw);
    if (s.pendingPng) snapshot(s, fb_, "png");
    if (s.pendingJpg) snapshot(s, fb_, "jpg");
    s.pendingPng = s.pendingJpg = false;
    ++frame_;
    if (o_.frames > 0 && frame_ >= o_.frames) {  // --frames N: the last one, then --screenshot
      if (!o_.screenshot.empty()) {
        try {
          writePng(to8bit(fb_.read()), o_.screenshot);
        } catch (const InputError& e) {
          std::fprintf(stderr, "illum: %s\n", e.what());
          rc_ = 1;
        }
      }
      return false;
    }
    int fbW = 0, fbH = 0;
    window.showTopLeft(fb_, o_.height, glm::vec3(0.12f, 0.12f, 0.14f), fbW, fbH);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (s.showPanels) drawPanels(s, fbW, fbH);
    if (s.showHelp) drawHelp(s);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    return true;
  }

 private:
  ViewState& s_;
  const ViewerOptions& o_;
  gl::Renderer& renderer_;
  gl::Framebuffer& fb_;
  Camera& fileCamera_;
  gl::Overlay overlay_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  int frame_ = 0, rc_ = 0;
};

}  // namespace

int run(const ViewerOptions& o) {
  ViewState s;
  s.scenePath = o.scenePath;
  {
    std::string base = o.scenePath.substr(o.scenePath.find_last_of('/') + 1);
    const auto dot = base.find_last_of('.');
    s.sceneName = dot == std::string::npos ? base : base.substr(0, dot);
  }
  Camera fileCamera;
  try {
    s.scene = loadScene(o.scenePath);
    s.sceneMtime = mtimeOf(o.scenePath);
  } catch (const InputError& e) {
    std::fprintf(stderr, "illum: %s\n", e.what());
    return 1;
  }
  fileCamera = s.scene.camera;
  addOmissionNotes(s);
  s.readCamera();
  s.viewWidth = o.width;
  s.viewHeight = o.height;
  s.showPanels = o.panels;
  s.draw.width = o.width;
  s.draw.height = o.height;
  s.lastCheck = std::chrono::steady_clock::now();

  try {
    const int winW = o.width + (o.panels ? kPanelWidth : 0), winH = o.height;
    gl::Window window("illum view - " + s.sceneName, winW, winH);
    gl::keepFrameMemory();
    if (o.frames > 0) glfwSwapInterval(0);
    gl::Renderer renderer;
    gl::Framebuffer fb(o.width, o.height);
    ViewerWindow front(s, o, renderer, fb, fileCamera);
    window::Loop loop(window, front);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the user's folder
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window.handle(), true);  // chains to the loop's callbacks
    ImGui_ImplOpenGL3_Init("#version 330 core");
    loop.run();
    const int rc = front.exitCode();
    if (o.printState) printState(s);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    return rc;
  } catch (const gl::GlError& e) {
    std::fprintf(stderr, "illum view: %s\n", e.what());
    return 1;
  } catch (const InputError& e) {
    std::fprintf(stderr, "illum: %s\n", e.what());
    return 1;
  }
}

}  // namespace illum::viewer
