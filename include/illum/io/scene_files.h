#pragma once
// Scene files on disk: the file (or pipe, or standard input) and the meshes and images it names.

#include <cstddef>
#include <string>

#include "illum/scene.h"
#include "illum/scene_file.h"

namespace illum {

/// The largest scene file read by default (256 MiB); loadScene's `maxBytes` raises it.
constexpr std::size_t kDefaultMaxSceneBytes = std::size_t(256) << 20;

/// Mesh files through loadMesh (illum/io/mesh_file.h), images through loadImageTexture.
SceneAssets fileAssets();

/// Loads a scene file ("-": standard input). Mesh paths are relative to the file's folder.
/// Only regular files, pipes and standard input are read, at most `maxBytes` bytes (default
/// 256 MiB). Throws InputError with `file:line:column: message` for malformed JSON, wrong
/// types, unknown keys, out-of-range values and missing or unreadable mesh files.
Scene loadScene(const std::string& path, std::size_t maxBytes = kDefaultMaxSceneBytes);

/// Reads a whole text input as loadScene does (regular file, pipe or "-", at most
/// `maxBytes`); throws InputError naming the file.
std::string readInputFile(const std::string& path, std::size_t maxBytes = kDefaultMaxSceneBytes);

}  // namespace illum
