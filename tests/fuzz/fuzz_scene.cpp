// Fuzz harness: bytes -> illum::parseScene (the JSON reader and the scene builder: primitives,
// transforms, textures and meshes relative to scenes/) -> an 8x8 render with the CPU renderer
// (the Whitted ray tracer and the overlay rasteriser, on Embree and on the portable BVH) and,
// for one input in 16, the decomposition figure. See fuzz_scene_common.h for the work bound.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_scene_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (1u << 20)) return 0;  // the reader's speed on megabytes is not the point here
  const std::string text(reinterpret_cast<const char*>(data), size);
  illum_fuzz::renderCpu(text, illum_fuzz::inputHash(data, size));
  return 0;
}
