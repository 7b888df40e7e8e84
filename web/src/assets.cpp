// The files a scene names, on the web page (assets.h).

#include "assets.h"

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "illum/error.h"
#include "illum/io/image_file.h"
#include "io/input_file.h"
#include "obj_reader.h"

#ifdef __EMSCRIPTEN__
#include <emscripten/emscripten.h>
#else
#define EMSCRIPTEN_KEEPALIVE
#endif

namespace illum::web {
namespace {

// The file's extension in lower case, with its dot (".obj"), or "" (as loadMesh takes it).
std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// A mesh file: OBJ as the desktop reads it; the other formats, once the file is known to be
// readable (the desktop's first message), with what to do about them.
Mesh pageMesh(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".obj") return readObjMesh(path);
  std::uint64_t size = 0;
  std::fclose(openRegularFile(path, "cannot read file", size));
  const std::string file = std::filesystem::path(path).filename().string();
  const std::string stem = std::filesystem::path(path).stem().string();
  throw InputError(
      path + ": the web page reads OBJ mesh files only (" +
      (ext.empty() ? std::string("this file has no extension") : "the illum command reads " + ext) +
      "); convert it to OBJ, e.g. with \"assimp export " + file + " " + stem +
      ".obj\" (Debian package assimp-utils)");
}

}  // namespace

SceneAssets pageAssets() {
  SceneAssets assets;
  assets.mesh = [](const std::string& path) { return pageMesh(path); };
  assets.image = [](const std::string& path) { return loadImageTexture(path); };
  return assets;
}

std::vector<std::string> assetPaths(const std::string& text, const std::string& name,
                                    const std::string& baseDir) {
  std::vector<std::string> paths;
  const auto add = [&paths](const std::string& path) {
    for (const std::string& p : paths)
      if (p == path) return;
    paths.push_back(path);
  };
  // Placeholders the scene reader accepts: a unit triangle, a white pixel. (A scene whose
  // transform makes the triangle too large or too small for the reader's limits stops there:
  // the files it names after that object are not listed.)
  SceneAssets recording;
  recording.mesh = [&add](const std::string& path) {
    add(path);
    if (lowerExtension(path) == ".obj")
      for (const std::string& mtl : objMaterialFiles(path)) add(mtl);
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.normals.assign(3, {0, 0, 1});
    m.triangles = {{0, 1, 2}};
    return m;
  };
  recording.image = [&add](const std::string& path) {
    add(path);
    Texture t;
    t.kind = Texture::Kind::Image;
    t.image = std::make_shared<Image>(1, 1, glm::vec3(1.0f));
    t.path = path;
    return t;
  };
  try {
    parseScene(text, name, baseDir.empty() ? "." : baseDir, recording);
  } catch (const std::exception&) {
    // The real load reports it, once the files named before it are there.
  }
  return paths;
}

}  // namespace illum::web

extern "C" {

EMSCRIPTEN_KEEPALIVE const char* illum_asset_paths(const char* name, const char* text,
                                                   const char* baseDir) {
  static std::string out;
  out.clear();
  for (const std::string& p : illum::web::assetPaths(text ? text : "", name ? name : "<scene>",
                                                     baseDir && *baseDir ? baseDir : ".")) {
    if (!out.empty()) out += '\n';
    out += p;
  }
  return out.c_str();
}

}  // extern "C"
