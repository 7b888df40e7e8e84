// The viewer's main loop: the scene drawn by the OpenGL renderer into an offscreen
// framebuffer (the 3D view, W x H), shown in a GLFW window beside Dear ImGui panels.

#include "viewer.h"

#include <epoxy/gl.h>
// GLFW after epoxy.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

#include "illum/error.h"
#include "illum/gl/renderer.h"
#include "illum/window/window.h"
#include "illum/interaction.h"
#include "illum/scene_file.h"
#include "illum/transform.h"
#include "illum/io/image_file.h"
#include "illum/io/scene_files.h"
#include "illum/io/snapshot.h"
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

ViewState* stateOf(GLFWwindow* w) { return static_cast<ViewState*>(glfwGetWindowUserPointer(w)); }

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

struct Pending {  // actions requested by keys, done in the frame loop with the GL state at hand
  bool png = false, jpg = false, fullscreen = false;
} gPending;

void onKey(GLFWwindow* w, int key, int, int action, int mods) {
  ViewState& s = *stateOf(w);
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  if (ImGui::GetIO().WantCaptureKeyboard) return;
  const bool ctrl = mods & GLFW_MOD_CONTROL;
  if (key == GLFW_KEY_ESCAPE || (ctrl && key == GLFW_KEY_Q)) glfwSetWindowShouldClose(w, GLFW_TRUE);
  else if (ctrl && key == GLFW_KEY_F) gPending.fullscreen = true;
  else if (ctrl && key == GLFW_KEY_R) s.showAxes = !s.showAxes;
  else if (ctrl && key == GLFW_KEY_W) {
    // libg3x: bkg = 1 − bkg (black <-> white).
    const float lum = (s.scene.background.r + s.scene.background.g + s.scene.background.b) / 3.0f;
    s.scene.background = glm::vec3(lum < 0.5f ? 1.0f : 0.0f);
  } else if (ctrl && key == GLFW_KEY_P) gPending.png = true;
  else if (ctrl && key == GLFW_KEY_J) gPending.jpg = true;
  else if (key == GLFW_KEY_TAB && action == GLFW_PRESS) s.draw.wireframe = !s.draw.wireframe;
  else if (key == GLFW_KEY_SPACE && action == GLFW_PRESS) s.animate = !s.animate;
}

void onChar(GLFWwindow* w, unsigned int c) {
  ViewState& s = *stateOf(w);
  if (ImGui::GetIO().WantCaptureKeyboard) return;
  switch (c) {
    case '?': s.showHelp = !s.showHelp; break;
    case 'x': moveLight(s, glm::vec3(-kLightStep, 0, 0)); break;
    case 'X': moveLight(s, glm::vec3(kLightStep, 0, 0)); break;
    case 'y': moveLight(s, glm::vec3(0, -kLightStep, 0)); break;
    case 'Y': moveLight(s, glm::vec3(0, kLightStep, 0)); break;
    case 'z': moveLight(s, glm::vec3(0, 0, -kLightStep)); break;
    case 'Z': moveLight(s, glm::vec3(0, 0, kLightStep)); break;
    case 'l': s.mouseMovesLight = !s.mouseMovesLight; break;
    default: break;
  }
}

void onMouseButton(GLFWwindow* w, int button, int action, int) {
  ViewState& s = *stateOf(w);
  double x = s.pointerX, y = s.pointerY;
  if (!s.pointerKnown) glfwGetCursorPos(w, &x, &y);
  if (action == GLFW_PRESS && (ImGui::GetIO().WantCaptureMouse || x >= s.viewWidth || y >= s.viewHeight)) return;
  const bool down = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_LEFT) {
    if (!down && s.leftDown && !s.dragged) probeAt(s, x, y);
    s.leftDown = down;
  } else if (button == GLFW_MOUSE_BUTTON_MIDDLE) {
    s.middleDown = down;
  } else if (button == GLFW_MOUSE_BUTTON_RIGHT && down) {
    s.mouseMovesLight = !s.mouseMovesLight;  // libg3x's right-click menu: mouse -> cam | light
    s.status = s.mouseMovesLight ? "mouse moves the light" : "mouse moves the camera";
  }
  if (down) {
    s.pressX = s.lastX = x;
    s.pressY = s.lastY = y;
    s.dragged = false;
  }
}

void onCursor(GLFWwindow* w, double x, double y) {
  ViewState& s = *stateOf(w);
  s.pointerX = x;
  s.pointerY = y;
  s.pointerKnown = true;
  if (s.leftDown || s.middleDown) mouseDrag(s, x, y);
}

void onScroll(GLFWwindow* w, double, double dy) {
  ViewState& s = *stateOf(w);
  double x, y;
  glfwGetCursorPos(w, &x, &y);
  if (ImGui::GetIO().WantCaptureMouse || x >= s.viewWidth) return;
  mouseWheel(s, dy);
}

// Adds to the panel's status what the OpenGL picture leaves out of the scene (gl::glOmissions).
void addOmissionNotes(ViewState& s) {
  for (const std::string& note : gl::glOmissions(s.scene)) s.status += (s.status.empty() ? "note: " : "\nnote: ") + note;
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
          addArrow(ov, glm::vec3(o.worldFromObject * glm::vec4(n, 1.0f)), length * glm::normalize(nm * n), color);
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
    for (const PointLight& L : s.scene.lights) addPoint(ov, L.position, glm::vec3(1.0f, 1.0f, 0.3f));
  if (s.probe.active && !s.scene.lights.empty()) {
    const PickedPoint& p = s.probe.point;
    const PointLight& L = s.scene.lights[static_cast<std::size_t>(s.selectedLight)];
    const glm::vec3 w = glm::normalize(L.position - p.position);
    const glm::vec3 wr = 2.0f * glm::dot(p.normal, w) * p.normal - w;
    const glm::vec3 toEye = glm::normalize(s.scene.camera.position - p.position);
    const float k = 0.12f * s.dist;  // unit vectors, drawn at a size readable from the camera
    addArrow(ov, p.position, k * p.normal, glm::vec3(0.2f, 1.0f, 0.2f));  // N
    addArrow(ov, p.position, k * w, glm::vec3(1.0f, 1.0f, 0.2f));         // w
    addArrow(ov, p.position, k * wr, glm::vec3(1.0f, 0.3f, 1.0f));        // w_r
    addArrow(ov, p.position, k * toEye, glm::vec3(0.2f, 1.0f, 1.0f));     // −u
    addLine(ov, p.position, L.position, glm::vec3(0.6f, 0.6f, 0.2f));
  }
}

// The state at exit, for scripts and tests: {"camera": {...}, "lights": [...], ...}.
void printState(const ViewState& s) {
  const Camera& c = s.scene.camera;
  std::printf("{\"camera\": {\"theta\": %.6f, \"phi\": %.6f, \"dist\": %.6f, "
              "\"position\": [%.6f, %.6f, %.6f], \"target\": [%.6f, %.6f, %.6f]},\n",
              s.theta, s.phi, s.dist, c.position.x, c.position.y, c.position.z, c.target.x,
              c.target.y, c.target.z);
  std::printf(" \"lights\": [");
  for (std::size_t i = 0; i < s.scene.lights.size(); ++i) {
    const glm::vec3 p = s.scene.lights[i].position;
    std::printf("%s[%.6f, %.6f, %.6f]", i ? ", " : "", p.x, p.y, p.z);
  }
  std::printf("],\n \"wireframe\": %s, \"axes\": %s, \"help\": %s, \"animate\": %s, "
              "\"mouse_moves_light\": %s, \"probe\": %s,\n \"background\": [%.3f, %.3f, %.3f]}\n",
              s.draw.wireframe ? "true" : "false", s.showAxes ? "true" : "false",
              s.showHelp ? "true" : "false", s.animate ? "true" : "false",
              s.mouseMovesLight ? "true" : "false", s.probe.active ? "true" : "false",
              s.scene.background.r, s.scene.background.g, s.scene.background.b);
  std::fflush(stdout);
}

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
    gl::Overlay overlay;
    overlay.lines.reserve(64);
    overlay.points.reserve(16);

    glfwSetWindowUserPointer(window.handle(), &s);
    glfwSetKeyCallback(window.handle(), onKey);
    glfwSetCharCallback(window.handle(), onChar);
    glfwSetMouseButtonCallback(window.handle(), onMouseButton);
    glfwSetCursorPosCallback(window.handle(), onCursor);
    glfwSetScrollCallback(window.handle(), onScroll);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the user's folder
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window.handle(), true);  // chains to the callbacks above
    ImGui_ImplOpenGL3_Init("#version 330 core");

    auto last = std::chrono::steady_clock::now();
    int frame = 0;
    int rc = 0;
    while (!window.shouldClose()) {
      glfwPollEvents();
      const auto now = std::chrono::steady_clock::now();
      const float dt = std::chrono::duration<float>(now - last).count();
      last = now;
      reloadIfChanged(s, fileCamera);
      if (s.animate && !s.scene.lights.empty()) {
        glm::vec3& p = s.scene.lights[static_cast<std::size_t>(s.selectedLight)].position;
        const float a = s.lightSpin * dt, c = std::cos(a), sn = std::sin(a);
        p = glm::vec3(c * p.x - sn * p.y, sn * p.x + c * p.y, p.z);
      }
      s.frameMs = s.frameMs > 0 ? 0.9f * s.frameMs + 0.1f * 1000.0f * dt : 1000.0f * dt;
      if (s.geometryChanged) {
        renderer.setScene(s.scene);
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
      if (gPending.fullscreen) {
        window.toggleFullscreen();
        gPending.fullscreen = false;
      }
      fb.bind();
      renderer.draw(s.scene, s.draw);
      s.culledMeshes = renderer.culledDraws();
      s.submittedTriangles = renderer.submittedTriangles();
      buildOverlay(s, overlay);
      renderer.drawOverlay(s.scene, overlay, s.draw);
      if (gPending.png) snapshot(s, fb, "png");
      if (gPending.jpg) snapshot(s, fb, "jpg");
      gPending.png = gPending.jpg = false;
      ++frame;
      if (o.frames > 0 && frame >= o.frames) {
        if (!o.screenshot.empty()) {
          try {
            writePng(to8bit(fb.read()), o.screenshot);
          } catch (const InputError& e) {
            std::fprintf(stderr, "illum: %s\n", e.what());
            rc = 1;
          }
        }
        break;
      }

      int fbW = 0, fbH = 0;
      window.showTopLeft(fb, o.height, glm::vec3(0.12f, 0.12f, 0.14f), fbW, fbH);
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      if (s.showPanels) drawPanels(s, fbW, fbH);
      if (s.showHelp) drawHelp(s);
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      window.swapBuffers();
    }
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
