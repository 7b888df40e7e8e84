#pragma once
// What the libg3x layer's window, headless run and C API share (docs/g3x.md "Running"): the
// defaults, libg3x's GL state and frame, the snapshot, the help, the controls' strip, and the
// two ways to run a program.

#include <string>

#include "state.h"

namespace illum::g3x {

/// libg3x's g3x_InitWindow defaults: the camera, the perspective and the light.
void defaults(G3xState& s);
/// Runs the program's exit function, once: at the end of a run, from g3x_Quit, or (as libg3x
/// 6e, which registers it with atexit) when the program calls exit() itself.
void runExit();

/// libg3x's GL state at start-up (g3x_window.c, MainStart).
void initialState();
/// One frame of libg3x's g3x_DrawDisplay into the bound framebuffer's drawing area.
void drawFrame();

/// Writes the bottom-left w x h of the drawing area (all of it when w or h is 0) as
/// <name>-YYMMDD-HHMM.NN.<ext> (libg3x's names); false, with a message, if it cannot.
bool snapshot(const char* ext, const std::string& name, int w, int h);

/// The `?` key: the keys (from the table, illum/window/actions.h), the camera, the light, the
/// controls' and key actions' info, on stdout.
void printHelp();
/// libg3x's info panel over the drawing area (the ? key, F12).
void drawHelp();
/// The controls as Dear ImGui widgets in a strip at the right of the drawing area.
void drawControls(int windowWidth, int windowHeight);

/// G3X_SNAPSHOT=out.png [G3X_FRAMES=N]: the program headless; returns the exit code.
int runHeadless(const char* out);
/// The program in a window; returns the exit code.
int runWindow();

}  // namespace illum::g3x
