#pragma once
// The JSON scene format (docs/scene-format.md), keeping the keys of model.md §8. Reading a
// scene from disk, with its mesh and image files: illum/io/scene_files.h.

#include <functional>
#include <string>

#include "illum/mesh.h"
#include "illum/scene.h"
#include "illum/texture.h"

namespace illum {

/// Where the mesh and image files a scene names come from. Each function gets the path
/// resolved against the scene's folder and throws InputError `path: reason` on failure; an
/// empty function makes a scene that names such a file an InputError at that key.
/// illum::fileAssets() (illum/io/scene_files.h) reads them from disk.
struct SceneAssets {
  std::function<Mesh(const std::string& path)> mesh;      ///< a mesh file ("mesh": {"file"})
  std::function<Texture(const std::string& path)> image;  ///< an image texture
};

/// Parses a scene from JSON text; `name` is used in messages, `baseDir` for the paths of
/// mesh and image files, `assets` to read them. Throws InputError `name:line:column: message`
/// for malformed JSON, wrong types, unknown keys, out-of-range values and unreadable files.
Scene parseScene(const std::string& text, const std::string& name = "<scene>",
                 const std::string& baseDir = ".", const SceneAssets& assets = {});

}  // namespace illum
