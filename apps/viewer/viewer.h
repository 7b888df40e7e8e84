#pragma once
// `illum view SCENE.json`: the interactive viewer (GLFW + Dear ImGui) with libg3x's mouse and
// key conventions (docs/model.md §6).

#include <string>

namespace illum::viewer {

/// Options of the viewer.
struct ViewerOptions {
  std::string scenePath;
  int width = 800;          ///< width of the 3D view in pixels (default 800)
  int height = 600;         ///< height of the 3D view in pixels (default 600)
  int frames = 0;           ///< > 0: draw that many frames, then exit (default 0: run until quit)
  std::string screenshot;   ///< with frames: save the 3D view alone there before exiting
  bool panels = true;       ///< show the ImGui panels beside the view (default on)
  bool printState = false;  ///< print the final camera/light/toggle state as JSON on stdout
};

/// Runs the viewer; returns the exit code (0, or 1 with a one-line message on stderr).
int run(const ViewerOptions& options);

}  // namespace illum::viewer
