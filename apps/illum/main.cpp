// illum: the classic illumination models (ambient, Lambert, Phong) as the course defines
// them. `illum --help` lists the commands.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "commands.h"
#include "illum/error.h"
#include "illum/io/output_file.h"
#include "illum/model.h"
#include "viewer/viewer.h"

namespace {

const std::vector<std::string> kCommands = {"render", "figure", "decompose", "view"};

// A CLI11 check with illum's own message (the valid values listed): `parse` throws InputError
// for a bad value (illum::parseComponents, illum::parseModel).
template <class Parse>
CLI::Validator illumCheck(Parse parse, const char* name) {
  return CLI::Validator(
      [parse](std::string& value) {
        try {
          parse(value);
          return std::string();
        } catch (const illum::InputError& e) {
          return std::string(e.what());
        }
      },
      name);
}

// Options shared by the picture-making commands.
void addImageOptions(CLI::App* cmd, illum::app::ImageArgs& a, bool withModel, int w, int h) {
  cmd->add_option("-o,--output", a.output, "output PNG file (- for standard output)")->required();
  cmd->add_option("--width", a.width,
                  "image width in pixels, 1 to 32768 (default " + std::to_string(w) + ")")
      ->check(CLI::Range(1, 32768));
  cmd->add_option("--height", a.height,
                  "image height in pixels, 1 to 32768 (default " + std::to_string(h) + ")")
      ->check(CLI::Range(1, 32768));
  if (withModel) {
    cmd->add_option("--model", a.model,
                    "illumination model: course, opengl, phong, blinn-phong (default: the scene's)")
        ->check(illumCheck(illum::parseModel, "MODEL"));
    cmd->add_option("--components", a.components,
                    "terms to keep, comma-separated: ambient,diffuse,specular (default all)")
        ->check(illumCheck(illum::parseComponents, "LIST"));
    cmd->add_option("--max-input-size", a.maxInputMiB,
                    "largest scene file read, in MiB (default 256)")
        ->check(CLI::Range(1, 1 << 20));
  }
  cmd->add_option("--max-memory", a.maxMemoryMiB,
                  "memory a picture may take, in MiB (default 4096); the CPU renderer streams "
                  "large pictures to the file in bands and needs little")
      ->check(CLI::Range(16, 1 << 24));
  cmd->add_flag("--srgb", a.srgb,
                "encode the output with the sRGB curve (default off: values as computed)");
  cmd->add_flag("-q,--quiet", a.quiet, "no progress bar or messages");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "illum: the classic illumination models (ambient, diffuse, specular) rendered "
      "exactly as the course defines them.\nExit codes: 0 success, 1 bad input or a "
      "failure of the system (no OpenGL, out of memory, a file that cannot be written), "
      "2 bad usage, 3 internal error (a bug in illum), 130 interrupted."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "illum 0.1.0");

  illum::app::ImageArgs renderArgs, figureArgs, decomposeArgs;
  std::string scene, figureName, decomposeScene;

  CLI::App* render =
      app.add_subcommand("render", "render a scene file to a PNG with the CPU renderer");
  render->add_option("scene", scene, "scene file (JSON, see docs/scene-format.md)")->required();
  addImageOptions(render, renderArgs, true, 800, 600);
  render
      ->add_option("--renderer", renderArgs.renderer,
                   "cpu (ray casting, the reference; default) or gl (OpenGL 3.3, headless "
                   "through EGL: a GPU or Mesa's llvmpipe)")
      ->check(CLI::IsMember({"cpu", "rt", "gl"}));
  render
      ->add_option("--spp", renderArgs.spp,
                   "samples per pixel, 1 to 65536, stratified and jittered, deterministic for a "
                   "given raytrace.seed (default: the scene's raytrace.samples, 1: pixel centres)")
      ->check(CLI::Range(1, 65536));
  render
      ->add_option("--shading", renderArgs.shading,
                   "with --renderer gl: per-pixel (default) or per-vertex (Gouraud, as "
                   "fixed-function OpenGL and libg3x)")
      ->check(CLI::IsMember({"per-pixel", "per-vertex"}));

  CLI::App* figure = app.add_subcommand("figure",
                                        "reproduce a figure of the course: shine (the four "
                                        "spheres of shine 0.2, 0.5, 0.8, 0.99) or falloff (the "
                                        "highlight's falloff plotted against the angle)");
  figure->add_option("name", figureName, "shine or falloff")->required();
  addImageOptions(figure, figureArgs, false, 1600, 600);

  CLI::App* decompose = app.add_subcommand(
      "decompose", "show ambient, + diffuse, + specular and their sum side by side");
  decompose->add_option("scene", decomposeScene, "scene file (JSON)")->required();
  addImageOptions(decompose, decomposeArgs, true, 400, 300);

  illum::viewer::ViewerOptions viewArgs;
  CLI::App* view = app.add_subcommand("view",
                                      "open a scene in the interactive viewer (OpenGL, "
                                      "libg3x's mouse and keys; ? in the window lists them)");
  view->add_option("scene", viewArgs.scenePath, "scene file (JSON)")->required();
  view->add_option("--width", viewArgs.width,
                   "width of the 3D view in pixels, 1 to 16384 (default 800)")
      ->check(CLI::Range(1, 16384));
  view->add_option("--height", viewArgs.height,
                   "height of the 3D view in pixels, 1 to 16384 (default 600)")
      ->check(CLI::Range(1, 16384));
  view->add_option("--frames", viewArgs.frames, "draw N frames, then exit (for scripts and tests)")
      ->check(CLI::Range(0, 1 << 30));
  view->add_option("--screenshot", viewArgs.screenshot,
                   "with --frames: save the 3D view alone (W x H, no panels) to this PNG");
  view->add_flag("!--no-panels", viewArgs.panels, "hide the side panels");
  view->add_flag("--print-state", viewArgs.printState,
                 "at exit, print the camera, lights and toggles as JSON (for scripts)");

  // Ctrl-C, SIGTERM and SIGHUP end the process at once at any stage, leaving no output.
  illum::app::installSignalHandlers();
  // An unknown command names itself and lists the known ones (CLI11 would only say that a
  // subcommand is required).
  if (argc < 2) {
    std::fprintf(stderr,
                 "illum: a command is required: render, figure, decompose or view "
                 "(illum --help)\n");
    return 2;
  }
  if (argv[1][0] != '-') {
    bool known = false;
    for (const std::string& c : kCommands) known = known || c == argv[1];
    if (!known) {
      std::fprintf(stderr,
                   "illum: unknown command \"%s\"; expected one of: render, figure, "
                   "decompose, view (illum --help)\n",
                   argv[1]);
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    if (what.empty()) what = "bad usage";
    std::fprintf(stderr, "illum: %s (illum --help lists the options)\n", what.c_str());
    return 2;
  }
  auto mark = [](CLI::App* cmd, illum::app::ImageArgs& a) {
    a.widthSet = cmd->count("--width") > 0;
    a.heightSet = cmd->count("--height") > 0;
  };
  if (render->parsed()) {
    mark(render, renderArgs);
    return illum::app::render(scene, renderArgs);
  }
  if (figure->parsed()) {
    mark(figure, figureArgs);
    return illum::app::figure(figureName, figureArgs);
  }
  if (view->parsed()) {
    if (!viewArgs.screenshot.empty() && illum::sameFile(viewArgs.screenshot, viewArgs.scenePath)) {
      std::fprintf(stderr, "illum: --screenshot %s is the scene file itself; choose another name\n",
                   viewArgs.screenshot.c_str());
      return 2;
    }
    if (!viewArgs.screenshot.empty() && viewArgs.frames == 0) viewArgs.frames = 1;
    return illum::viewer::run(viewArgs);
  }
  mark(decompose, decomposeArgs);
  return illum::app::decompose(decomposeScene, decomposeArgs);
}
