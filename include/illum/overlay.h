#pragma once
// Unlit overlays: lines, arrows, points and axes in a flat colour over the lit surfaces
// (model.md §4: "switch the light off, draw the lines, switch it back on"). Both renderers draw
// them from the same expanded geometry.

#include <glm/vec3.hpp>
#include <vector>

namespace illum {

/// One overlay of a scene (scene key "overlays").
struct OverlayItem {
  enum class Kind { Line, Arrow, Point, Axes };
  Kind kind = Kind::Line;
  glm::vec3 from{0.0f};   ///< line/arrow start, point position, axes origin
  glm::vec3 to{0.0f};     ///< line end, or arrow tip
  glm::vec3 color{1.0f};  ///< flat colour (axes: x red, y green, z blue)
  float length = 1.0f;    ///< axes length (default 1)
};

/// A vertex of expanded overlay geometry.
struct OverlayVertex {
  glm::vec3 position;
  glm::vec3 color;
};

/// Overlays expanded into segments and points.
struct OverlayGeometry {
  std::vector<OverlayVertex> lines;  ///< two vertices per segment
  std::vector<OverlayVertex> points;
  float pointSize = 6.0f;  ///< points are squares this many pixels wide (default 6)
  bool onTop = false;      ///< ignore the surfaces' depth (default: hidden by them)
};

/// Adds the segment a-b.
void addLine(OverlayGeometry& o, glm::vec3 a, glm::vec3 b, glm::vec3 color);
/// Adds an arrow from `origin` along `vector`: the shaft and a four-line head 15 % long.
void addArrow(OverlayGeometry& o, glm::vec3 origin, glm::vec3 vector, glm::vec3 color);
/// Adds a point.
void addPoint(OverlayGeometry& o, glm::vec3 p, glm::vec3 color);
/// Adds axes at `origin`: x red, y green, z blue arrows, each `length` long.
void addAxes(OverlayGeometry& o, glm::vec3 origin, float length);
/// Expands a scene's overlay items.
OverlayGeometry overlayGeometry(const std::vector<OverlayItem>& items);

}  // namespace illum
