// Mesh files through assimp: small OBJ / PLY / STL / OFF files written here load with the
// right triangle counts, broken ones give InputError, and every model of Debian's
// assimp-testmodels package either loads as a valid mesh or gives InputError.

#include "illum/mesh_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "illum/error.h"
#include "illum/mesh_topology.h"
#include "illum/primitives.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

std::string tmpPath(const std::string& name) {
  const fs::path dir = fs::path(ILLUM_TEST_TMP) / "mesh_file";
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string writeFile(const std::string& name, const std::string& bytes) {
  const std::string path = tmpPath(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// The mesh is consistent: unit normals per vertex, indices in range.
void expectWellFormed(const Mesh& m) {
  EXPECT_NO_THROW(m.validate("mesh"));
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (const glm::vec3& n : m.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-4f);
}

std::string errorOf(const std::string& path) {
  try {
    loadMesh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshFile, ObjPolygonsAreTriangulatedAndMerged) {
  const std::string path = writeFile("two.obj",
                                     "o quad\n"
                                     "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                     "f 1 2 3 4\n"
                                     "o tri\n"
                                     "v 0 0 1\nv 1 0 1\nv 0 1 1\n"
                                     "f 5 6 7\n");
  const Mesh m = loadMesh(path);
  EXPECT_EQ(m.triangleCount(), 3u);
  EXPECT_EQ(m.positions.size(), 7u);
  expectWellFormed(m);
  EXPECT_TRUE(m.uvs.empty());
  // Generated smooth normals of the flat quad are +Z (counter-clockwise seen from +Z).
  for (const glm::uvec3& t : m.triangles)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(m.normals[t[k]].z, 1.0f, 1e-4f);
}

TEST(MeshFile, ObjUvsAreKept) {
  const std::string path = writeFile("uv.obj",
                                     "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                     "vt 0 0\nvt 1 0\nvt 0 1\n"
                                     "f 1/1 2/2 3/3\n");
  const Mesh m = loadMesh(path);
  ASSERT_EQ(m.triangleCount(), 1u);
  ASSERT_EQ(m.uvs.size(), m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_FLOAT_EQ(m.uvs[i].x, m.positions[i].x);
    EXPECT_FLOAT_EQ(m.uvs[i].y, m.positions[i].y);
  }
}

TEST(MeshFile, ObjLinesAndPointsAreDropped) {
  const std::string path = writeFile("mixed.obj",
                                     "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\n"
                                     "f 1 2 3\nl 1 4\np 4\n");
  EXPECT_EQ(loadMesh(path).triangleCount(), 1u);
  const std::string lines = writeFile("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\np 1\n");
  EXPECT_EQ(errorOf(lines), lines + ": no triangles in the file (points and lines are ignored)");
}

TEST(MeshFile, PlyAsciiCube) {
  const std::string path =
      writeFile("cube.ply",
                "ply\nformat ascii 1.0\n"
                "element vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
                "element face 6\nproperty list uchar int vertex_indices\nend_header\n"
                "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n");
  const Mesh m = loadMesh(path);
  EXPECT_EQ(m.triangleCount(), 12u);
  expectWellFormed(m);
}

TEST(MeshFile, PlyBinaryTriangle) {
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\n"
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  bytes.append(reinterpret_cast<const char*>(v), sizeof v);
  bytes += static_cast<char>(3);
  const std::int32_t idx[3] = {0, 1, 2};
  bytes.append(reinterpret_cast<const char*>(idx), sizeof idx);
  const Mesh m = loadMesh(writeFile("tri_binary.ply", bytes));
  EXPECT_EQ(m.triangleCount(), 1u);
  expectWellFormed(m);
}

TEST(MeshFile, StlAscii) {
  const std::string path = writeFile("two.stl",
                                     "solid two\n"
                                     " facet normal 0 0 1\n  outer loop\n"
                                     "   vertex 0 0 0\n   vertex 1 0 0\n   vertex 1 1 0\n"
                                     "  endloop\n endfacet\n"
                                     " facet normal 0 0 1\n  outer loop\n"
                                     "   vertex 0 0 0\n   vertex 1 1 0\n   vertex 0 1 0\n"
                                     "  endloop\n endfacet\n"
                                     "endsolid two\n");
  const Mesh m = loadMesh(path);
  EXPECT_EQ(m.triangleCount(), 2u);
  expectWellFormed(m);
}

TEST(MeshFile, StlBinary) {
  std::string bytes(80, ' ');  // header, must not start with "solid"
  const std::uint32_t count = 3;
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  for (std::uint32_t t = 0; t < count; ++t) {
    const float z = static_cast<float>(t);
    const float facet[12] = {0, 0, 1, 0, 0, z, 1, 0, z, 0, 1, z};  // normal, 3 vertices
    bytes.append(reinterpret_cast<const char*>(facet), sizeof facet);
    bytes.append(2, '\0');  // attribute byte count
  }
  const Mesh m = loadMesh(writeFile("three_binary.stl", bytes));
  EXPECT_EQ(m.triangleCount(), 3u);
  expectWellFormed(m);
}

TEST(MeshFile, Off) {
  const std::string tet = writeFile("tet.off",
                                    "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                    "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  const Mesh m = loadMesh(tet);
  EXPECT_EQ(m.triangleCount(), 4u);
  expectWellFormed(m);
  const std::string quad =
      writeFile("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  EXPECT_EQ(loadMesh(quad).triangleCount(), 2u);
}

TEST(MeshFile, Errors) {
  const std::string missing = tmpPath("missing.obj");
  EXPECT_EQ(errorOf(missing), missing + ": cannot read file: No such file or directory");
  const std::string dir = tmpPath("");
  EXPECT_NE(errorOf(dir).find("cannot read file: is a directory"), std::string::npos);
  const std::string empty = writeFile("empty.obj", "");
  EXPECT_EQ(errorOf(empty).rfind(empty + ": ", 0), 0u) << errorOf(empty);
  const std::string garbage = writeFile("garbage.ply", "ply\nthis is not a header\n");
  EXPECT_EQ(errorOf(garbage).rfind(garbage + ": ", 0), 0u) << errorOf(garbage);
  const std::string unknown = writeFile("mesh.xyzzy", "v 0 0 0\n");
  EXPECT_EQ(errorOf(unknown).rfind(unknown + ": ", 0), 0u) << errorOf(unknown);
  // Headers declaring more elements than the file can hold are rejected at once (assimp
  // would first allocate them: minutes for invalid/OutOfMemory.off).
  const std::string hugeOff =
      writeFile("huge.off", "OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(errorOf(hugeOff).find("the header declares 1000000000 faces"), std::string::npos)
      << errorOf(hugeOff);
  const std::string hugePly =
      writeFile("huge.ply",
                "ply\nformat binary_little_endian 1.0\nelement vertex 353535235\n"
                "property float x\nproperty float y\nproperty float z\nend_header\n0000");
  EXPECT_NE(errorOf(hugePly).find("the header declares 353535235 \"vertex\" elements"),
            std::string::npos)
      << errorOf(hugePly);
}

TEST(MeshFile, NonFiniteCoordinatesAreRejected) {
  // 1e999 overflows a float: the importer reads it as infinity.
  const std::string path = writeFile("inf.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string msg = errorOf(path);
  EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
  EXPECT_NE(msg.find("finite"), std::string::npos) << msg;
}

// Every .obj/.ply/.stl/.off model of Debian's assimp-testmodels, including the broken ones
// of invalid/ and the like: a valid mesh or InputError, never a crash or another exception.
TEST(MeshFile, AssimpTestModels) {
  const fs::path root = "/usr/share/assimp/models";
  std::error_code ec;
  if (!fs::is_directory(root, ec)) GTEST_SKIP() << "assimp-testmodels is not installed";
  // The largest of these files is ~2 MB (PLY/pond.0.ply) and all of them load in a few
  // seconds in total; the limit only keeps a future, larger package from slowing the test.
  const std::uintmax_t kMaxBytes = 16u << 20;
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(root, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (ext != ".obj" && ext != ".ply" && ext != ".stl" && ext != ".off") continue;
    if (fs::file_size(it->path(), ec) > kMaxBytes) continue;
    files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  int loaded = 0, rejected = 0;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    try {
      const Mesh m = loadMesh(file.string());
      EXPECT_GT(m.triangleCount(), 0u);
      expectWellFormed(m);
      ++loaded;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(file.string() + ": ", 0), 0u) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      ++rejected;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "unexpected exception: " << e.what();
    } catch (...) {
      ADD_FAILURE() << "unexpected non-standard exception";
    }
  }
  EXPECT_GT(loaded, 10);
  EXPECT_GT(rejected, 0);  // invalid/empty.obj and the like
}

}  // namespace
}  // namespace illum

namespace illum {

TEST(MeshFile, ClosedMeshesFromFilesBoundSolids) {
  // An STL file stores each triangle's corners apart: every edge is a seam, paired by
  // position. A sphere written as STL, and the same with one facet missing.
  const Mesh sphere = makeSphere(1.0f, 24);
  auto stl = [&](std::size_t skip) {
    std::string s = "solid s\n";
    for (std::size_t t = 0; t < sphere.triangles.size(); ++t) {
      if (t == skip) continue;
      const glm::uvec3 v = sphere.triangles[t];
      const glm::vec3 a = sphere.positions[v.x], b = sphere.positions[v.y], c = sphere.positions[v.z];
      if (glm::length(glm::cross(b - a, c - a)) < 1e-9f) continue;  // the poles' degenerate ones
      s += "facet normal 0 0 0\nouter loop\n";
      for (const glm::vec3& p : {a, b, c})
        s += "vertex " + std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
      s += "endloop\nendfacet\n";
    }
    return s + "endsolid s\n";
  };
  EXPECT_TRUE(boundsSolid(loadMesh(writeFile("sphere.stl", stl(~std::size_t(0))))));
  EXPECT_FALSE(boundsSolid(loadMesh(writeFile("holed.stl", stl(100)))));
  // An OBJ cube with shared corners (and per-face normals: assimp may split them).
  const std::string cube =
      "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  EXPECT_TRUE(boundsSolid(loadMesh(writeFile("cube.obj", cube))));
}

}  // namespace illum
