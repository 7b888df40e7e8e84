// Expanding overlays into segments and points.

#include "illum/overlay.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace illum {

void addLine(OverlayGeometry& o, glm::vec3 a, glm::vec3 b, glm::vec3 color) {
  o.lines.push_back({a, color});
  o.lines.push_back({b, color});
}

void addArrow(OverlayGeometry& o, glm::vec3 origin, glm::vec3 vector, glm::vec3 color) {
  const float len = glm::length(vector);
  if (len <= 0.0f) return;
  const glm::vec3 tip = origin + vector, d = vector / len;
  // Two axes across the arrow for its head.
  const glm::vec3 helper = std::abs(d.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  const glm::vec3 a = glm::normalize(glm::cross(d, helper)), b = glm::cross(d, a);
  const float h = 0.15f * len, w = 0.06f * len;
  addLine(o, origin, tip, color);
  for (glm::vec3 side : {a, -a, b, -b}) addLine(o, tip, tip - h * d + w * side, color);
}

void addPoint(OverlayGeometry& o, glm::vec3 p, glm::vec3 color) { o.points.push_back({p, color}); }

void addAxes(OverlayGeometry& o, glm::vec3 origin, float length) {
  addArrow(o, origin, glm::vec3(length, 0, 0), glm::vec3(1.0f, 0.2f, 0.2f));
  addArrow(o, origin, glm::vec3(0, length, 0), glm::vec3(0.2f, 1.0f, 0.2f));
  addArrow(o, origin, glm::vec3(0, 0, length), glm::vec3(0.3f, 0.3f, 1.0f));
}

OverlayGeometry overlayGeometry(const std::vector<OverlayItem>& items) {
  OverlayGeometry g;
  for (const OverlayItem& it : items) {
    switch (it.kind) {
      case OverlayItem::Kind::Line:
        addLine(g, it.from, it.to, it.color);
        break;
      case OverlayItem::Kind::Arrow:
        addArrow(g, it.from, it.to - it.from, it.color);
        break;
      case OverlayItem::Kind::Point:
        addPoint(g, it.from, it.color);
        break;
      case OverlayItem::Kind::Axes:
        addAxes(g, it.from, it.length);
        break;
    }
  }
  return g;
}

}  // namespace illum
