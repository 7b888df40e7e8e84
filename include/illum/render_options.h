#pragma once
// What a picture is and how it is made, for every renderer (CPU and OpenGL).

#include <functional>
#include <optional>

#include "illum/model.h"

namespace illum {

/// What to render and how.
struct RenderOptions {
  int width = 800;                 ///< image width in pixels (default 800)
  int height = 600;                ///< image height in pixels (default 600)
  std::optional<Model> model;      ///< overrides the scene's model when set
  int components = AllComponents;  ///< component mask (default all three)
  std::optional<int> samples;      ///< samples per pixel; overrides raytrace.samples when set
  bool progress = false;           ///< progress bar on stderr (a terminal only; default off)
  /// Polled by the CPU renderer before each tile of 16x16 pixels, from its worker threads at
  /// once: it must be thread-safe (read a std::atomic, never unguarded state). Once it returns
  /// true the render stops and throws Interrupted. Empty by default (never cancelled); the
  /// OpenGL renderer, which draws a picture in one call, does not poll it.
  std::function<bool()> cancelled;

  RenderOptions() = default;
  /// Options for a width x height image, everything else by default.
  RenderOptions(int w, int h) : width(w), height(h) {}
};

}  // namespace illum
