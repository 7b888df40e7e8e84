#pragma once
// libg3x's mouse and keys (docs/model.md §6, docs/libg3x.md §3).

#include "view_state.h"

namespace illum::viewer {

/// Left drag by (dx, dy) pixels: orbit the camera (or the light) by 0.005 rad per pixel.
void orbitDrag(ViewState& s, float dx, float dy);
/// Middle drag by (dx, dy) pixels: pan the camera and its target across the view.
void panDrag(ViewState& s, float dx, float dy);
/// Wheel: dist ×1.05 per step up, ÷1.05 per step down (libg3x 6e), camera or light.
void mouseWheel(ViewState& s, double steps);
/// A left click without drag: probe the surface point under (x, y).
void probeAt(ViewState& s, double x, double y);
/// The shading context the view is drawn with (model, components, ambient, viewer).
ShadingContext probeContext(const ViewState& s);
/// Moves the selected light by `delta` along the world axes (x/X, y/Y, z/Z: ∓/± 0.125).
void moveLight(ViewState& s, glm::vec3 delta);

}  // namespace illum::viewer
