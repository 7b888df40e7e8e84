#pragma once
// The subcommands of `illum`; each returns the process exit code (README.md, "Exit codes"):
// 0 success, 1 bad input or a failure of the system (any illum::Error, out of memory), 2 bad
// usage, 3 internal error (an exception that is not an illum::Error: a bug), 130 interrupted.

#include <optional>
#include <string>

#include "illum/cpu/render.h"

namespace illum::app {

/// Options shared by the commands that render pictures.
struct ImageArgs {
  std::string output;
  int width = 800;
  int height = 600;
  bool widthSet = false, heightSet = false;
  std::string model;  ///< empty: the scene's own
  std::string components = "all";
  bool srgb = false;
  bool quiet = false;
  std::string renderer = "cpu";       ///< cpu (alias rt) or gl
  std::string shading = "per-pixel";  ///< gl only: per-pixel or per-vertex
  int spp = 0;                        ///< samples per pixel; 0: the scene's
  long long maxInputMiB = 256;        ///< largest scene file read (MiB)
  long long maxMemoryMiB = 4096;      ///< memory a picture may take (MiB)
};

/// SIGINT, SIGTERM and SIGHUP remove unfinished outputs and exit with 130 at once, whatever
/// the process is doing; SIGXFSZ is ignored (a write beyond RLIMIT_FSIZE fails with EFBIG).
void installSignalHandlers();

int render(const std::string& scenePath, const ImageArgs& args);
int figure(const std::string& name, const ImageArgs& args);
int decompose(const std::string& scenePath, const ImageArgs& args);

}  // namespace illum::app
