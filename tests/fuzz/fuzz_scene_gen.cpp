// Fuzz harness: bytes -> a valid-looking scene (scene_generator.h: every key, numbers at
// their boundaries) -> illum::parseScene -> an 8x8 render with the CPU renderer, as
// fuzz_scene.cpp. ILLUM_FUZZ_PRINT=1 prints the generated JSON on stderr (to see what an
// input of tests/fuzz/regressions/fuzz_scene_gen/ means).

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_scene_common.h"
#include "scene_generator.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;  // more choices than any scene needs
  const std::string text = illum_fuzz::generateScene(data, size);
  illum_fuzz::renderCpu(text, illum_fuzz::inputHash(data, size));
  return 0;
}
