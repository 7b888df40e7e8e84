// Snapshots of the drawing area, named as libg3x names them (<name>-YYMMDD-HHMM.NN.<ext>):
// Ctrl+p / Ctrl+j, g3x_AutoSnap_png/jpg, g3x_Snapshot.

#include <epoxy/gl.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "illum/error.h"
#include "illum/gl/framebuffer.h"
#include "illum/io/snapshot.h"
#include "runtime.h"

namespace illum::g3x {

bool snapshot(const char* ext, const std::string& name, int w, int h) {
  try {
    Image8 img = gl::readPixels8(state().width, state().height);
    if (w > 0 && h > 0 && (w < img.width || h < img.height)) {  // the bottom-left w x h
      Image8 crop;
      crop.width = std::min(w, img.width);
      crop.height = std::min(h, img.height);
      crop.rgb.resize(static_cast<std::size_t>(crop.width) * crop.height * 3);
      for (int y = 0; y < crop.height; ++y)
        std::memcpy(
            &crop.rgb[static_cast<std::size_t>(y) * crop.width * 3],
            &img.rgb[(static_cast<std::size_t>(img.height - crop.height + y) * img.width) * 3],
            static_cast<std::size_t>(crop.width) * 3);
      img = std::move(crop);
    }
    const std::string file = saveSnapshot(img, name, ext);
    std::fprintf(stderr, "[g3x] snapshot %s\n", file.c_str());
    return true;
  } catch (const InputError& e) {
    warn(e.what());
    return false;
  }
}

}  // namespace illum::g3x

extern "C" {

void g3x_AutoSnap_png(void) { illum::g3x::snapshot("png", illum::g3x::state().name, 0, 0); }
void g3x_AutoSnap_jpg(void) { illum::g3x::snapshot("jpg", illum::g3x::state().name, 0, 0); }

bool g3x_Snapshot(const char* format, const char* basename, int w, int h) {
  const std::string f = format ? format : "";
  if (f != "png" && f != "jpg" && f != "jpeg") {
    illum::g3x::warn("g3x_Snapshot: format \"" + f + "\" is not supported (png or jpg)");
    return false;
  }
  const std::string name = basename && *basename ? basename : illum::g3x::state().name;
  return illum::g3x::snapshot(f == "png" ? "png" : "jpg", name, w, h);
}

}  // extern "C"
