// The controls (scrollbars, switches, buttons, popups) as Dear ImGui widgets in a strip at the
// right of the drawing area, bound to the program's variables by pointer (docs/g3x.md,
// "Controls").

#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "runtime.h"

namespace illum::g3x {

void drawControls(int windowWidth, int windowHeight) {
  G3xState& s = state();
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(s.width), 0.0f));
  ImGui::SetNextWindowSize(
      ImVec2(static_cast<float>(windowWidth - s.width), static_cast<float>(windowHeight)));
  ImGui::Begin("controls", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  for (std::size_t i = 0; i < s.controls.size(); ++i) {
    Control& c = s.controls[i];
    ImGui::PushID(static_cast<int>(i));
    if (c.coloured)
      ImGui::PushStyleColor(ImGuiCol_SliderGrab, ImVec4(c.colour.r, c.colour.g, c.colour.b, 1.0f));
    switch (c.kind) {
      case Control::Kind::ScrollH:
      case Control::Kind::ScrollV: {
        // libg3x's scrollbar: a cursor t in [0, 1], value = min + t^mf (max − min); the
        // slider moves the cursor and shows the value.
        const double v = c.d ? *c.d : static_cast<double>(*c.i);
        double t = (v - c.min) / (c.max - c.min);
        t = t < 0 ? 0 : t > 1 ? 1 : t;
        float cursor = static_cast<float>(std::pow(t, 1.0 / c.mf));
        char shown[64];
        if (c.d)
          std::snprintf(shown, sizeof shown, "%.3f", v);
        else
          std::snprintf(shown, sizeof shown, "%d", *c.i);
        for (char* p = shown; *p; ++p)
          if (*p == '%') *p = ' ';  // the text is an ImGui format: no conversions in it
        if (ImGui::SliderFloat(c.name.c_str(), &cursor, 0.0f, 1.0f, shown)) {
          const double value =
              c.min + std::pow(static_cast<double>(cursor), c.mf) * (c.max - c.min);
          if (c.d)
            *c.d = value;
          else
            *c.i = static_cast<int>(std::lround(value));
        }
      } break;
      case Control::Kind::Switch:
        if (ImGui::Checkbox(c.name.c_str(), c.flag)) s.pressedSwitch = c.id;
        break;
      case Control::Kind::Button:
        if (ImGui::Button(c.name.c_str())) s.pressedButton = c.id;
        break;
      case Control::Kind::PopUp:
        if (ImGui::Button(c.name.c_str())) {
          s.pressedPopUp = c.id;
          c.action();
        }
        break;
    }
    if (c.coloured) ImGui::PopStyleColor();
    if (!c.info.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", c.info.c_str());
    ImGui::PopID();
  }
  ImGui::TextDisabled("%s", s.courseModel ? "course model (Ctrl+m)" : "OpenGL's model (Ctrl+m)");
  ImGui::End();
}

}  // namespace illum::g3x
