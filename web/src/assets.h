#pragma once
// The files a scene names, on the web page: its mesh and image files, read from the module's
// in-memory file system (emscripten's MEMFS), where site/illum-assets.js writes the files it
// fetched or the user opened. The messages are the desktop's (illum::fileAssets).

#include <string>
#include <vector>

#include "illum/scene_file.h"

namespace illum::web {

/// Mesh files through readObjMesh (OBJ only; any other format is refused, naming the formats
/// the page reads), images through illum::loadImageTexture, as illum::fileAssets() does.
SceneAssets pageAssets();

/// The files that parsing `text` (`name` in messages, as parseScene) would read under
/// `baseDir`, resolved as the scene reader resolves them, each once, in the order it reads
/// them: mesh and image files, then for each OBJ file already in the file system the material
/// files (.mtl) assimp would open. A scene with an error gives the files named before it.
std::vector<std::string> assetPaths(const std::string& text, const std::string& name,
                                    const std::string& baseDir);

}  // namespace illum::web

extern "C" {
/// assetPaths for the page: the paths separated by '\n' (none: ""), in storage that lasts
/// until the next call. `baseDir` null or "" is ".".
const char* illum_asset_paths(const char* name, const char* text, const char* baseDir);
}
