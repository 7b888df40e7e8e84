#pragma once
// The JSON scene format (docs/scene-format.md), keeping the keys of SPEC §8.

#include <string>

#include "illum/scene.h"

namespace illum {

/// Loads a scene file. Mesh paths are relative to the file's folder. Throws InputError
/// with `file:line:column: message` for malformed JSON, wrong types, unknown keys,
/// out-of-range values and missing or unreadable mesh files.
Scene loadScene(const std::string& path);
/// Parses a scene from JSON text; `name` is used in messages, `baseDir` for mesh paths.
Scene parseScene(const std::string& text, const std::string& name = "<scene>",
                 const std::string& baseDir = ".");

}  // namespace illum
