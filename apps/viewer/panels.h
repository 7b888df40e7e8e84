#pragma once
// The viewer's Dear ImGui panels: scene, objects' materials with the falloff plot, lights,
// camera, probe, and the `?` help overlay.

#include "view_state.h"

namespace illum::viewer {

/// Draws the panels in the region x >= viewWidth of the window.
void drawPanels(ViewState& s, int windowWidth, int windowHeight);
/// The `?` overlay: keys, camera and light coordinates.
void drawHelp(ViewState& s);

}  // namespace illum::viewer
