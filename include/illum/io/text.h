#pragma once
// Text and line drawing on images, for labelled figures and plots (stb_truetype + DejaVu).

#include <glm/vec3.hpp>
#include <string>

#include "illum/image.h"

namespace illum {

/// Whether a font was found (labels are skipped, with one warning, when not).
bool fontAvailable();
/// Draws UTF-8 text with its baseline-left at (x, y), `pixelHeight` tall, blended over img.
/// align: 0 = left, 1 = centred on x, 2 = right-aligned on x.
void drawText(Image& img, const std::string& text, float x, float y, float pixelHeight,
              glm::vec3 color, int align = 0);
/// Width in pixels of the text at that size.
float textWidth(const std::string& text, float pixelHeight);
/// Anti-aliased line segment of the given width.
void drawLine(Image& img, float x0, float y0, float x1, float y1, float width, glm::vec3 color);
/// Filled axis-aligned rectangle.
void fillRect(Image& img, int x0, int y0, int x1, int y1, glm::vec3 color);

}  // namespace illum
