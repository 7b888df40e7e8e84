// Fuzz harness: mesh files. The first byte picks the format (its value modulo 6: .obj, .ply,
// .off, .stl, .gltf, .glb), the rest is written to a file of that extension and loaded with
// illum::loadMesh (our header checks of OFF and PLY, then assimp, then the merge, the normal
// repair and Mesh::validate). A mesh that loads (up to 100,000 triangles) is then rendered at
// 8x8 by the CPU renderer, as a scene's mesh object would be: whatever coordinates a file
// holds, once accepted, must render.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.h"
#include "illum/cpu/render.h"
#include "illum/io/mesh_file.h"
#include "illum/mesh.h"
#include "illum/scene.h"

namespace {
const char* const kExtensions[] = {".obj", ".ply", ".off", ".stl", ".gltf", ".glb"};
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > (1u << 20)) return 0;
  const std::string path =
      illum_fuzz::writeScratch(std::string("mesh") + kExtensions[data[0] % 6], data + 1, size - 1);
  illum_fuzz::expectingInputErrors([&] {
    illum::Mesh mesh = illum::loadMesh(path);
    glm::vec3 lo, hi;
    mesh.bounds(lo, hi);
    if (mesh.triangleCount() > 100000) return;
    illum::Scene scene;
    scene.objects.push_back(illum::Object::meshObject(std::move(mesh), illum::Material()));
    (void)illum::render(scene, illum::RenderOptions(8, 8));
  });
  return 0;
}
