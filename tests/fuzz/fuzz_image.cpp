// Fuzz harness: image files. The bytes are written to a file and read by every image reader:
// illum::readImage8 (stb_image: PNG, JPEG, BMP, GIF, PNM, ...), illum::loadImageTexture with
// a few samples (bilinear, repeat; boundary uv), and libg3x's readers g3x_ImageRead (with and
// without G3X_MPEG_SETUP) and g3x_PnmRead (our own P1-P6 reader), whose image is written
// back with g3x_PnmWrite in its own mode and read again.
//
// Note: this harness links illum::core and libg3x.so, which holds its own copy of the core
// (its internals are not exported), so both copies are exercised.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.h"
#include "g3x/g3x_pnm.h"
#include "illum/image.h"
#include "illum/io/image_file.h"
#include "illum/texture.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (1u << 20)) return 0;
  const std::string path = illum_fuzz::writeScratch("image", data, size);

  illum_fuzz::expectingInputErrors([&] {
    const illum::Image8 img = illum::readImage8(path);
    (void)img;
  });
  illum_fuzz::expectingInputErrors([&] {
    const illum::Texture t = illum::loadImageTexture(path);
    const glm::vec2 uvs[] = {{0.0f, 0.0f},    {1.0f, 1.0f},    {0.5f, 0.25f},
                             {-0.0f, 1e-45f}, {-1e30f, 3e38f}, {0.999999f, -1e-7f}};
    for (const glm::vec2& uv : uvs) {
      (void)t.sample(uv);
      (void)t.height(uv);
      (void)t.heightGradient(uv);
    }
  });

  G3Xpnm* img = nullptr;
  for (int mpeg = 0; mpeg < 2; ++mpeg)
    if (g3x_ImageRead(&img, path.c_str(), mpeg != 0, G3X_RELOAD)) g3x_PnmFree(&img);
  for (int mpeg = 0; mpeg < 2; ++mpeg) {
    if (!g3x_PnmRead(&img, path.c_str(), mpeg != 0)) continue;
    const std::string copy = illum_fuzz::scratchDir() + "/copy.pnm";
    if (g3x_PnmWrite(img, copy.c_str(), img->mode, nullptr)) {
      G3Xpnm* again = nullptr;
      if (g3x_PnmRead(&again, copy.c_str(), false)) g3x_PnmFree(&again);
    }
    g3x_PnmFree(&img);
  }
  return 0;
}
