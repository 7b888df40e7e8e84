#pragma once
// The CPU reference renderer: one ray per pixel centre through Embree 3, exact spheres and
// smooth-shaded meshes, shaded with the scene's model; with the scene's "raytrace" settings
// and materials, a Whitted ray tracer (shadows, mirrors, refraction, supersampling). Tiles
// are spread over all cores.

#include <functional>
#include <string>

#include "illum/image.h"
#include "illum/render_options.h"
#include "illum/scene.h"

namespace illum {

/// Renders the scene into a linear float image. With one sample per pixel (the default: a
/// ray through the pixel centre) a pixel is the shaded value itself, unclamped (lights may add
/// up beyond 1). With several (RenderOptions::samples or raytrace.samples > 1) a pixel is the
/// mean of its samples, each clamped to [0,1] per channel first, so it lies in [0,1]: a
/// sample brighter than white counts as white, as on screen. Overlays are drawn over either.
/// Throws InputError (the size, the samples) and Interrupted (RenderOptions::cancelled).
Image render(const Scene& scene, const RenderOptions& options = {});

/// Renders the scene top to bottom in bands of `bandRows` rows and hands each band (the
/// picture's full width, rows y0 .. y0 + band.height - 1) to `sink` as soon as it is done, so
/// that memory holds one band, not the picture; the pixels are those of render(). The sink may
/// keep (move) the band.
void renderBands(const Scene& scene, const RenderOptions& options, int bandRows,
                 const std::function<void(Image& band, int y0)>& sink);

/// Renders the scene into a PNG file as the rows are done, in bands of about 4 million pixels
/// (memory of one band); `srgb` as in to8bit. The file appears complete or not at all
/// (illum/io/output_file.h). Throws InputError (the scene, or the file cannot be written) and
/// Interrupted.
void renderPng(const Scene& scene, const RenderOptions& options, const std::string& path,
               bool srgb = false);

}  // namespace illum
