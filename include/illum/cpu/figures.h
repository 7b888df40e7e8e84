#pragma once
// The figures of the course, made by illum itself: the shine figure, the decomposition
// into ambient / diffuse / specular, and the plot of the highlight's falloff.

#include "illum/cpu/render.h"
#include "illum/image.h"
#include "illum/scene.h"

namespace illum {

/// The source's figure: four spheres, diff = spec = 0.5, shine = 0.2, 0.5, 0.8, 0.99, lit
/// and seen from (5,5,5), placed side by side across the view.
Scene shineFigureScene();
/// Renders the shine figure with a label under each sphere.
Image shineFigure(const RenderOptions& options);
/// Four panels side by side: ambient alone, diffuse alone, specular alone, and the sum,
/// each labelled; each panel is options.width x options.height.
Image decomposition(const Scene& scene, const RenderOptions& options);
/// Plot of (cos α)^(1/(1-shine)) against α in [0°, 90°] for the four shine values.
Image falloffPlot(int width, int height);

}  // namespace illum
