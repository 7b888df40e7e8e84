// Prints, for each file named on the command line, what the web page's readers make of it: an
// OBJ mesh through illum::web::readObjMesh, anything else as an image through
// illum::loadImageTexture; a digest of the result's bytes, or the message. tests/web/
// assets_wasm.sh runs it natively and compiled to WebAssembly: the same output means the same
// meshes and images, bit for bit, on the page as here.

#include <cstdint>
#include <cstdio>
#include <string>

#include "illum/error.h"
#include "illum/io/image_file.h"
#include "obj_reader.h"

namespace {

// FNV-1a, 64 bits.
struct Digest {
  std::uint64_t h = 1469598103934665603ull;
  template <class T>
  void add(const std::vector<T>& v) {
    const auto* b = reinterpret_cast<const unsigned char*>(v.data());
    for (std::size_t i = 0; i < v.size() * sizeof(T); ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
};

bool isObj(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return ext == ".obj";
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string path = argv[i];
    try {
      Digest d;
      if (isObj(path)) {
        const illum::Mesh m = illum::web::readObjMesh(path);
        d.add(m.positions);
        d.add(m.normals);
        d.add(m.uvs);
        d.add(m.triangles);
        std::printf("%s: mesh of %zu vertices, %zu triangles, %016llx\n", path.c_str(),
                    m.positions.size(), m.triangles.size(), static_cast<unsigned long long>(d.h));
      } else {
        const illum::Texture t = illum::loadImageTexture(path);
        d.add(t.image->pixels);
        std::printf("%s: image of %d x %d, %016llx\n", path.c_str(), t.image->width,
                    t.image->height, static_cast<unsigned long long>(d.h));
      }
    } catch (const illum::InputError& e) {
      std::printf("%s\n", e.what());
    }
  }
  return 0;
}
