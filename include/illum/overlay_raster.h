#pragma once
// Drawing unlit overlays into a CPU-rendered image the way OpenGL rasterises GL_LINES and
// GL_POINTS (one fragment per column or row along the major axis; square points), with a
// depth test against the surfaces' eye-space depth. Overlays are clipped to the view first
// (in double), so that any finite coordinates draw in a time bounded by the image's size.

#include <vector>

#include "illum/camera.h"
#include "illum/image.h"
#include "illum/overlay.h"

namespace illum {

/// `depth[j*W+i]` is the eye-space depth of pixel (i,j)'s surface (infinity for none). When
/// the renderer works in bands, `img` and `depth` hold rows [y0, y0 + img.height) of a picture
/// `pictureHeight` rows high (default: img is the whole picture).
void rasterizeOverlay(Image& img, const std::vector<float>& depth, const Camera& camera,
                      const OverlayGeometry& overlay, int pictureHeight = -1, int y0 = 0);

}  // namespace illum
