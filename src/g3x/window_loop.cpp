// A libg3x program in a window: a GLFW window with a compatibility-profile context (OpenGL
// 1.x calls work) on the window layer's loop, libg3x's keys and mouse from its table (column
// kG3x, illum/window/actions.h) and what libg3x adds: the program's key actions, GLUT's
// special keys, the control parameters, clicks and the passive-move action (docs/g3x.md;
// shared/LIBG3X.md §2, §3), and the controls' strip.

#include <epoxy/gl.h>
// GLFW after epoxy.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "illum/interaction.h"
#include "illum/window/loop.h"
#include "illum/window/window.h"
#include "runtime.h"

namespace illum::g3x {
namespace {

constexpr int kPanelWidth = 240;

// GLFW's special keys as GLUT's codes (GLUT_KEY_*), 0 for the others.
int glutKey(int key) {
  if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12) return GLUT_KEY_F1 + (key - GLFW_KEY_F1);
  switch (key) {
    case GLFW_KEY_LEFT:
      return GLUT_KEY_LEFT;
    case GLFW_KEY_UP:
      return GLUT_KEY_UP;
    case GLFW_KEY_RIGHT:
      return GLUT_KEY_RIGHT;
    case GLFW_KEY_DOWN:
      return GLUT_KEY_DOWN;
    case GLFW_KEY_PAGE_UP:
      return GLUT_KEY_PAGE_UP;
    case GLFW_KEY_PAGE_DOWN:
      return GLUT_KEY_PAGE_DOWN;
    case GLFW_KEY_HOME:
      return GLUT_KEY_HOME;
    case GLFW_KEY_END:
      return GLUT_KEY_END;
    case GLFW_KEY_INSERT:
      return GLUT_KEY_INSERT;
    default:
      return 0;
  }
}

class G3xWindow : public window::Frontend {
 public:
  bool panel = false;  ///< the controls' strip is shown (ctrl() made controls)

  unsigned frontEnd() const override { return window::kG3x; }
  bool keyboardCaptured() const override { return ImGui::GetIO().WantCaptureKeyboard; }
  bool mouseCaptured(double x, double) const override {
    return ImGui::GetIO().WantCaptureMouse || x >= state().width;
  }

  void onAction(window::Action a, const window::Event& e) override {
    using window::Action;
    G3xState& s = state();
    G3Xpoint& p = s.light.pos;
    switch (a) {
      case Action::Help:
        s.help = !s.help;
        printHelp();
        break;
      case Action::Axes:
        s.axes = !s.axes;
        break;
      case Action::Background:
        s.bkg = window::toggledBackground(glm::vec3(static_cast<float>(s.bkg))).r;
        break;
      case Action::SnapshotPng:
        snapshot_ = "png";
        break;
      case Action::SnapshotJpg:
        snapshot_ = "jpg";
        break;
      case Action::LightXMinus:
        p.x -= s.light.dx;
        break;
      case Action::LightXPlus:
        p.x += s.light.dx;
        break;
      case Action::LightYMinus:
        p.y -= s.light.dy;
        break;
      case Action::LightYPlus:
        p.y += s.light.dy;
        break;
      case Action::LightZMinus:
        p.z -= s.light.dz;
        break;
      case Action::LightZPlus:
        p.z += s.light.dz;
        break;
      case Action::Animate:
        if (s.anim) s.running = !s.running;
        break;
      case Action::Wireframe:
        s.fill = !s.fill;
        break;
      case Action::MouseMode:
        s.mouseMovesLight = !s.mouseMovesLight;
        break;
      case Action::CourseModel:
        s.courseModel = !s.courseModel;
        break;
      case Action::Orbit:
        if (s.mouseMovesLight) {
          PointLight l;
          l.position = glm::vec3(p.x, p.y, p.z);
          orbitLight(l, e.dx, e.dy);
          g3x_SetLightCartesian(G3Xpoint{l.position.x, l.position.y, l.position.z});
        } else {
          // 6e: θ = θ0 − speed·dx, φ = φ0 + speed·dy about the target (speed 0.005).
          g3x_SetCameraSpheric3(s.cam.theta - s.mouseSpeed * e.dx, s.cam.phi + s.mouseSpeed * e.dy,
                                s.cam.dist);
        }
        break;
      case Action::Pan: {
        Camera c = s.camera();
        panCamera(c, e.dx, e.dy, s.height);
        *s.cam.pos = G3Xpoint{c.position.x, c.position.y, c.position.z};
        *s.cam.tar = G3Xpoint{c.target.x, c.target.y, c.target.z};
        break;
      }
      case Action::Zoom:
        if (s.mouseMovesLight) {
          const double k = std::pow(kWheelZoomFactor, e.steps);
          g3x_SetLightPosition(p.x * k, p.y * k, p.z * k);
        } else {
          g3x_SetCameraDist(s.cam.dist * std::pow(kWheelZoomFactor, e.steps));  // 6e: ×/÷ 1.05
        }
        break;
      default:
        break;
    }
  }

  // GLUT's special keys: the arrows and page keys for the control parameters (6d), the rest to
  // the program's special-key actions. Held keys do not repeat (GLFW presses only), as before.
  void onOtherKey(int key, int mods, bool repeat) override {
    if (repeat || (mods & GLFW_MOD_CONTROL)) return;
    G3xState& s = state();
    const int glut = glutKey(key);
    if (glut >= GLUT_KEY_LEFT && glut <= GLUT_KEY_PAGE_DOWN && !s.parameters.empty()) {
      g3x_ChangeControlParameter(glut);
      return;
    }
    if (!glut) return;
    for (const SpecialKey& k : s.specialKeys)
      if (k.key == glut) {
        k.action();
        return;
      }
  }

  // The program's key actions (g3x_SetKeyAction); libg3x's message for the others.
  void onOtherChar(unsigned c) override {
    for (const KeyAction& k : state().keys)
      if (static_cast<unsigned>(static_cast<unsigned char>(k.key)) == c) {
        k.action();
        return;
      }
    std::fprintf(stderr, "KEY '%c' (%u) : nothing attached\n", c < 128 ? static_cast<char>(c) : '?',
                 c);
  }

  // g3x_GetClic: the last left press in the drawing area, in pixels from the bottom left.
  void onPress(int button, double x, double y) override {
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    G3xState& s = state();
    s.clicPos = G3Xpoint{x, s.height - y, 0.0};
    s.clic = true;
  }

  // g3x_GetMousePosition, and the passive-move action (g3x_SetMouseMoveAction).
  void onMove(double x, double y, bool dragging) override {
    G3xState& s = state();
    s.mousePos = G3Xpoint{x, s.height - y, 0.0};
    if (!dragging && s.mouseMoveAction && x < s.width) s.mouseMoveAction(s.mousePos);
  }

  bool frame(gl::Window& window) override {
    G3xState& s = state();
    if (s.quit) return false;
    if (s.running && s.anim)
      for (int k = 0; k < std::max(1, s.refreshFreq); ++k) s.anim();
    int fbW = 0, fbH = 0;
    glfwGetFramebufferSize(window.handle(), &fbW, &fbH);
    glViewport(0, 0, fbW, fbH);
    glClearColor(0.75f, 0.80f, 0.85f, 1.0f);  // libg3x's panel colour
    glClear(GL_COLOR_BUFFER_BIT);
    drawFrame();
    if (!snapshot_.empty()) {  // Ctrl+p / Ctrl+j: the drawing as drawn, before the overlays
      snapshot(snapshot_.c_str(), s.name, 0, 0);
      snapshot_.clear();
    }
    if (s.help) drawHelp();
    if (panel) {
      ImGui_ImplOpenGL2_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      drawControls(fbW, fbH);
      ImGui::Render();
      glViewport(0, 0, fbW, fbH);
      ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
    }
    return true;
  }

 private:
  std::string snapshot_;  // "png" or "jpg": asked by a key, taken in the next frame
};

}  // namespace

int runWindow() {
  G3xState& s = state();
  try {
    gl::Window window(s.name, s.width, s.height, gl::Profile::Compatibility,
                      "run headless with G3X_SNAPSHOT=out.png");
    s.looping = true;  // from here a g3x_Quit() ends the loop (init and ctrl included)
    G3xWindow front;
    window::Loop loop(window, front);
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui_ImplGlfw_InitForOpenGL(window.handle(), true);  // chains to the loop's callbacks
    ImGui_ImplOpenGL2_Init();
    initialState();
    if (s.init) s.init();
    if (s.ctrl) s.ctrl();
    // As libg3x, the controls' strip appears once ctrl() has created controls.
    front.panel = !s.controls.empty();
    if (front.panel) glfwSetWindowSize(window.handle(), s.width + kPanelWidth, s.height);
    loop.run();
    s.looping = false;
    runExit();
    ImGui_ImplOpenGL2_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    return 0;
  } catch (const std::exception& e) {
    s.looping = false;
    warn(e.what());
    return 1;
  }
}

}  // namespace illum::g3x
