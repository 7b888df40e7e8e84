#pragma once
// Loading mesh files (OBJ, PLY, STL, OFF, and the other formats assimp reads).

#include <string>

#include "illum/mesh.h"

namespace illum {

/// Loads every mesh of the file, merged into one, triangulated, with smooth normals
/// generated where the file has none. Reads regular files only, and checks the data first
/// (docs/scene-format.md): indices out of range, non-finite coordinates and counts that do not
/// match the data are refused. Throws InputError on failure: `path:line: reason` for wrong data
/// in a text format (OBJ, OFF, ASCII PLY and STL), `path: reason` otherwise.
Mesh loadMesh(const std::string& path);

}  // namespace illum
