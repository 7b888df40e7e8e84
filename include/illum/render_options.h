#pragma once
// What a picture is and how it is made, for every renderer (CPU and OpenGL).

#include <functional>
#include <optional>

#include "illum/model.h"

namespace illum {

/// What to render and how.
struct RenderOptions {
  int width = 800;                   ///< image width in pixels (default 800)
  int height = 600;                  ///< image height in pixels (default 600)
  std::optional<Model> model;        ///< overrides the scene's model when set
  int components = AllComponents;    ///< component mask (default all three)
  std::optional<int> samples;        ///< samples per pixel; overrides raytrace.samples when set
  bool progress = false;             ///< progress bar on stderr (a terminal only; default off)
  /// Polled by workers; when it returns true rendering stops and throws Interrupted.
  std::function<bool()> cancelled;

  RenderOptions() = default;
  /// Options for a width x height image, everything else by default.
  RenderOptions(int w, int h) : width(w), height(h) {}
};

}  // namespace illum
