#pragma once
// OBJ mesh files for the web page, read without assimp (which does not build for WebAssembly)
// into the same illum::Mesh as the desktop's illum::loadMesh (src/io/mesh_file.cpp): the
// desktop's checks first, with their messages, then assimp 5.2.5's reading of the format and
// the post-processing loadMesh asks of it (Triangulate, SortByPType, GenSmoothNormals,
// JoinIdenticalVertices), then loadMesh's merge. tests/web/obj_parity_test.cpp compares the two.

#include <string>
#include <vector>

#include "illum/mesh.h"

namespace illum::web {

/// Reads the OBJ file `path` as loadMesh does; throws InputError `path: reason` or
/// `path:line: reason` (loadMesh's messages, and assimp's own where assimp refuses the file).
Mesh readObjMesh(const std::string& path);

/// The material files (.mtl) that reading the OBJ file `path` opens, in the order assimp tries
/// them (for each "mtllib": the named file, then the fallback next to the OBJ); empty when
/// `path` cannot be read. They name the materials that decide how assimp splits the file.
std::vector<std::string> objMaterialFiles(const std::string& path);

}  // namespace illum::web
