#pragma once
// Loading mesh files (OBJ, PLY, STL, OFF, and the other formats assimp reads).

#include <string>

#include "illum/mesh.h"

namespace illum {

/// Loads every mesh of the file, merged into one, triangulated, with smooth normals
/// generated where the file has none. Throws InputError (`path: reason`) on failure.
Mesh loadMesh(const std::string& path);

}  // namespace illum
