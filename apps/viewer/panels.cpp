#include "panels.h"

#include <imgui.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <string>

#include "illum/shading/shading.h"
#include "illum/window/actions.h"

namespace illum::viewer {
namespace {

void vec3Text(const char* label, glm::vec3 v) {
  ImGui::Text("%s (%.3f, %.3f, %.3f)", label, v.x, v.y, v.z);
}

void scenePanel(ViewState& s) {
  ImGui::Text("%s", s.scenePath.c_str());
  ImGui::TextDisabled("%.1f ms a frame (%.0f fps)", s.frameMs,
                      s.frameMs > 0 ? 1000.0f / s.frameMs : 0.0f);
  ImGui::TextDisabled("%zu triangles in %d mesh%s, %d drawn as solids", s.triangles, s.meshes,
                      s.meshes == 1 ? "" : "es", s.culledMeshes);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("closed meshes seen from outside: their back faces are culled (same pixels)");
  if (s.submittedTriangles < s.triangles) {
    ImGui::TextDisabled("%zu triangles handed to OpenGL", s.submittedTriangles);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "on a software rasteriser, large meshes are culled on the CPU first: the triangles "
          "off screen, between pixel centres or facing away give no pixel (same pixels)");
  }
  if (!s.loadError.empty())
    ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "reload failed: %s", s.loadError.c_str());
  if (!s.status.empty()) ImGui::TextWrapped("%s", s.status.c_str());
  int model = static_cast<int>(s.draw.model.value_or(s.scene.model));
  const char* models[] = {"course", "opengl", "phong", "blinn-phong"};
  if (ImGui::Combo("model", &model, models, 4)) s.draw.model = static_cast<Model>(model);
  bool a = s.draw.components & Ambient, d = s.draw.components & Diffuse,
       sp = s.draw.components & Specular;
  ImGui::Checkbox("ambient", &a);
  ImGui::SameLine();
  ImGui::Checkbox("diffuse", &d);
  ImGui::SameLine();
  ImGui::Checkbox("specular", &sp);
  s.draw.components = (a ? Ambient : 0) | (d ? Diffuse : 0) | (sp ? Specular : 0);
  int shading = s.draw.shading == gl::Shading::PerPixel ? 0 : 1;
  ImGui::RadioButton("per pixel", &shading, 0);
  ImGui::SameLine();
  ImGui::RadioButton("per vertex (Gouraud)", &shading, 1);
  s.draw.shading = shading == 0 ? gl::Shading::PerPixel : gl::Shading::PerVertex;
  ImGui::Checkbox("wireframe (TAB)", &s.draw.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("axes (Ctrl+r)", &s.showAxes);
  ImGui::SameLine();
  ImGui::Checkbox("normals", &s.showNormals);
  ImGui::Checkbox("mouse moves the light", &s.mouseMovesLight);
  ImGui::ColorEdit3("background", &s.scene.background.x);
}

void objectsPanel(ViewState& s) {
  if (s.scene.objects.empty()) {
    ImGui::TextDisabled("no objects");
    return;
  }
  s.selectedObject = std::min(s.selectedObject, static_cast<int>(s.scene.objects.size()) - 1);
  if (ImGui::BeginCombo("object", s.scene.objects[s.selectedObject].name.c_str())) {
    for (int i = 0; i < static_cast<int>(s.scene.objects.size()); ++i) {
      ImGui::PushID(i);
      const std::string label = std::to_string(i) + ": " + s.scene.objects[i].name;
      if (ImGui::Selectable(label.c_str(), i == s.selectedObject)) s.selectedObject = i;
      ImGui::PopID();
    }
    ImGui::EndCombo();
  }
  Material& m = s.scene.objects[s.selectedObject].material;
  ImGui::ColorEdit3("color", &m.color.x);
  ImGui::SliderFloat("ambi", &m.ambi, 0.0f, 1.0f);
  ImGui::SliderFloat("diff", &m.diff, 0.0f, 1.0f);
  ImGui::SliderFloat("spec", &m.spec, 0.0f, 1.0f);
  ImGui::SliderFloat("shine", &m.shine, 0.0f, 1.0f);
  ImGui::SliderFloat("alpha", &m.alpha, 0.0f, 1.0f);
  // The live falloff of this material's highlight, (−u·w_r)^(1/(1−shine)) over 0..90°.
  float curve[91];
  for (int deg = 0; deg <= 90; ++deg)
    curve[deg] =
        glsl::illum_course_highlight(std::cos(glm::radians(static_cast<float>(deg))), m.shine);
  const std::string label =
      "exponent " + (m.shine < 1.0f
                         ? std::to_string(glsl::illum_course_exponent(m.shine)).substr(0, 6)
                         : std::string("inf"));
  ImGui::PlotLines("falloff\n0..90 deg", curve, 91, 0, label.c_str(), 0.0f, 1.0f, ImVec2(0, 80));
}

void lightsPanel(ViewState& s) {
  for (int i = 0; i < static_cast<int>(s.scene.lights.size()); ++i) {
    ImGui::PushID(i);
    PointLight& L = s.scene.lights[i];
    if (ImGui::RadioButton(("light " + std::to_string(i)).c_str(), s.selectedLight == i))
      s.selectedLight = i;
    ImGui::DragFloat3("position", &L.position.x, 0.05f);
    float dist = glm::length(L.position);
    float theta = std::atan2(L.position.y, L.position.x);
    float phi = dist > 0.0f ? std::asin(glm::clamp(L.position.z / dist, -1.0f, 1.0f)) : 0.0f;
    bool changed = ImGui::SliderAngle("theta", &theta, -180.0f, 180.0f);
    changed |= ImGui::SliderAngle("phi", &phi, -90.0f, 90.0f);
    changed |= ImGui::DragFloat("dist", &dist, 0.05f, 0.0f, 1000.0f);
    if (changed)
      L.position = dist * glm::vec3(std::cos(theta) * std::cos(phi),
                                    std::sin(theta) * std::cos(phi), std::sin(phi));
    ImGui::ColorEdit3("ambient", &L.ambient.x);
    ImGui::ColorEdit3("diffuse", &L.diffuse.x);
    ImGui::ColorEdit3("specular", &L.specular.x);
    ImGui::Separator();
    ImGui::PopID();
  }
}

void cameraPanel(ViewState& s) {
  bool changed = ImGui::DragFloat("theta", &s.theta, 0.005f);
  changed |= ImGui::DragFloat("phi", &s.phi, 0.005f);
  changed |= ImGui::DragFloat("dist", &s.dist, 0.02f, 0.01f, 1000.0f);
  if (changed) s.applyCamera();
  if (ImGui::DragFloat3("target", &s.scene.camera.target.x, 0.02f)) s.applyCamera();
  vec3Text("position", s.scene.camera.position);
  ImGui::SliderFloat("fovy", &s.scene.camera.fovy, 5.0f, 120.0f);
  ImGui::DragFloat("near", &s.scene.camera.near, 0.01f, 0.001f, s.scene.camera.far);
  ImGui::DragFloat("far", &s.scene.camera.far, 0.5f, s.scene.camera.near, 10000.0f);
}

void probePanel(ViewState& s) {
  if (!s.probe.active) {
    ImGui::TextDisabled("click a surface point (left click without dragging)");
    return;
  }
  const Probe& p = s.probe;
  ImGui::Text("object %zu: %s", p.point.object, s.scene.objects[p.point.object].name.c_str());
  vec3Text("P", p.point.position);
  vec3Text("N (green)", p.point.normal);
  ImGui::TextDisabled("w yellow, w_r magenta, -u cyan");
  vec3Text("ambient ", p.ambient);
  vec3Text("diffuse ", p.diffuse);
  vec3Text("specular", p.specular);
  vec3Text("sum     ", glsl::illum_clamp_color(p.ambient + p.diffuse + p.specular));
}

}  // namespace

void drawPanels(ViewState& s, int windowWidth, int windowHeight) {
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(s.viewWidth), 0.0f));
  ImGui::SetNextWindowSize(
      ImVec2(static_cast<float>(windowWidth - s.viewWidth), static_cast<float>(windowHeight)));
  ImGui::Begin("illum", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) scenePanel(s);
  if (ImGui::CollapsingHeader("Material", ImGuiTreeNodeFlags_DefaultOpen)) objectsPanel(s);
  if (ImGui::CollapsingHeader("Lights")) lightsPanel(s);
  if (ImGui::CollapsingHeader("Camera")) cameraPanel(s);
  if (ImGui::CollapsingHeader("Probe", ImGuiTreeNodeFlags_DefaultOpen)) probePanel(s);
  ImGui::TextDisabled("? for help");
  ImGui::End();
}

void drawHelp(ViewState& s) {
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.8f);
  ImGui::Begin("help", &s.showHelp, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove);
  static const std::string keys = window::helpText(window::kViewer);     // from the table
  ImGui::TextUnformatted(keys.c_str(), keys.c_str() + keys.size() - 1);  // without the last \n
  ImGui::Separator();
  const Camera& c = s.scene.camera;
  ImGui::Text("camera (%.3f, %.3f, %.3f)  theta %.3f phi %.3f dist %.3f", c.position.x,
              c.position.y, c.position.z, s.theta, s.phi, s.dist);
  for (std::size_t i = 0; i < s.scene.lights.size(); ++i) {
    const glm::vec3 p = s.scene.lights[i].position;
    const float d = glm::length(p);
    ImGui::Text("light %zu (%.3f, %.3f, %.3f)  theta %.3f phi %.3f dist %.3f", i, p.x, p.y, p.z,
                std::atan2(p.y, p.x), d > 0 ? std::asin(glm::clamp(p.z / d, -1.0f, 1.0f)) : 0.0f,
                d);
  }
  ImGui::End();
}

}  // namespace illum::viewer
