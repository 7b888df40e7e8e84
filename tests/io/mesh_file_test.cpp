// Mesh files through assimp: small OBJ / PLY / STL / OFF files written here load with the
// right triangle counts, broken ones give InputError, and every model of Debian's
// assimp-testmodels package either loads as a valid mesh or gives InputError.

#include "illum/io/mesh_file.h"

#include <assimp/postprocess.h>
#include <gtest/gtest.h>

#include <sys/stat.h>
#include "scratch_files.h"

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "gl/mesh_topology.h"
#include "illum/error.h"
#include "illum/primitives.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

std::string tmpPath(const std::string& name) { return test::scratchPath("mesh_file", name); }
std::string writeFile(const std::string& name, const std::string& bytes) {
  return test::writeScratch("mesh_file", name, bytes);
}

// The mesh is consistent: unit normals per vertex, indices in range.
void expectWellFormed(const Mesh& m) {
  EXPECT_NO_THROW(m.validate("mesh"));
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (const glm::vec3& n : m.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-4f);
}

// Whether a message starts with `path: ` or `path:LINE: `.
bool startsWithPlace(const std::string& msg, const std::string& path) {
  if (msg.rfind(path + ":", 0) != 0) return false;
  std::size_t i = path.size() + 1;
  while (i < msg.size() && std::isdigit(static_cast<unsigned char>(msg[i]))) ++i;
  return msg.compare(i, 1, i == path.size() + 1 ? " " : ":") == 0;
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
  EXPECT_EQ(errorOf(garbage), garbage + ": the PLY header has no \"end_header\" line");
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
  // 1e999 overflows a float: the importer would read it as infinity.
  const std::string path = writeFile("inf.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(errorOf(path),
            path + ":2: vertex coordinate \"1e999\" is beyond the float range (3.4e38)");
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
      EXPECT_TRUE(startsWithPlace(msg, file.string())) << msg;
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
      const glm::vec3 a = sphere.positions[v.x], b = sphere.positions[v.y],
                      c = sphere.positions[v.z];
      if (glm::length(glm::cross(b - a, c - a)) < 1e-9f) continue;  // the poles' degenerate ones
      s += "facet normal 0 0 0\nouter loop\n";
      for (const glm::vec3& p : {a, b, c})
        s += "vertex " + std::to_string(p.x) + " " + std::to_string(p.y) + " " +
             std::to_string(p.z) + "\n";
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

// Wrong data in a mesh file is refused with `file:line: reason` (the element's number in binary
// files) instead of being clamped, dropped or misread by the importer.
namespace illum {
namespace {

// The exact message for a file written with `bytes`.
std::string errorFor(const std::string& name, const std::string& bytes) {
  return errorOf(writeFile(name, bytes));
}

const char kTetVertices[] = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";

TEST(MeshFileData, OffIndicesOutOfRangeOrNegative) {
  const std::string big = tmpPath("big_index.off"), neg = tmpPath("neg_index.off");
  EXPECT_EQ(errorFor("big_index.off",
                     std::string("OFF\n4 2 0\n") + kTetVertices + "3 0 1 2\n3 0 1 1000000000\n"),
            big + ":8: face index 1000000000 is out of range: the file has 4 vertices (0 to 3)");
  EXPECT_EQ(errorFor("neg_index.off", std::string("OFF\n4 1 0\n") + kTetVertices + "3 0 1 -5\n"),
            neg + ":7: face index -5 is negative");
  EXPECT_EQ(errorFor("word_index.off", std::string("OFF\n4 1 0\n") + kTetVertices + "3 0 1 x\n"),
            tmpPath("word_index.off") + ":7: face index \"x\" is not an integer");
}

TEST(MeshFileData, OffNonFiniteCoordinates) {
  EXPECT_EQ(errorFor("nan.off", "OFF\n3 1 0\n0 0 0\nnan 1 0\n0 1 0\n3 0 1 2\n"),
            tmpPath("nan.off") + ":4: vertex coordinate \"nan\" is not finite");
  EXPECT_EQ(errorFor("inf.off", "OFF\n3 1 0\n0 0 0\n1 -inf 0\n0 1 0\n3 0 1 2\n"),
            tmpPath("inf.off") + ":4: vertex coordinate \"-inf\" is not finite");
  EXPECT_EQ(
      errorFor("e39.off", "OFF\n3 1 0\n0 0 0\n1 0 1e39\n0 1 0\n3 0 1 2\n"),
      tmpPath("e39.off") + ":4: vertex coordinate \"1e39\" is beyond the float range (3.4e38)");
  EXPECT_EQ(errorFor("w0.off", "4OFF\n3 1 0\n0 0 0 1\n1 0 0 0\n0 1 0 1\n3 0 1 2\n"),
            tmpPath("w0.off") + ":4: a vertex has w = 0");
}

TEST(MeshFileData, OffCountsMustMatchTheData) {
  EXPECT_EQ(errorFor("few_vertices.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n"),
            tmpPath("few_vertices.off") +
                ":4: the file ends after 2 of the 4 vertices its header declares (line 2)");
  EXPECT_EQ(errorFor("few_faces.off", std::string("OFF\n4 3 0\n") + kTetVertices + "3 0 1 2\n"),
            tmpPath("few_faces.off") +
                ":7: the file ends after 1 of the 3 faces its header declares (line 2)");
  // Without the edge count, assimp would take the first coordinate for it and shift the rest.
  EXPECT_EQ(errorFor("no_edges.off", std::string("OFF\n4 1\n") + kTetVertices + "3 0 1 2\n"),
            tmpPath("no_edges.off") +
                ":3: expected the end of the line after the counts (vertices faces edges), got "
                "\"0\"");
  EXPECT_EQ(errorFor("short_face.off", std::string("OFF\n4 1 0\n") + kTetVertices + "3 0 1\n"),
            tmpPath("short_face.off") + ":7: a face of 3 vertices lists 2 indices");
  EXPECT_EQ(errorFor("empty_face.off", std::string("OFF\n4 1 0\n") + kTetVertices + "0\n"),
            tmpPath("empty_face.off") +
                ":7: a face must start with its number of vertices (1 to 9), got \"0\"");
  std::string ten = "OFF\n10 1 0\n";
  for (int i = 0; i < 10; ++i) ten += std::to_string(i) + " 0 0\n";
  EXPECT_EQ(errorFor("ten.off", ten + "10 0 1 2 3 4 5 6 7 8 9\n"),
            tmpPath("ten.off") + ":13: a face of 10 vertices: at most 9 are supported");
  EXPECT_EQ(errorFor("comment.off", "OFF\n3 1 0\n0 0 0\n# the second\n1 0 0\n0 1 0\n3 0 1 2\n"),
            tmpPath("comment.off") +
                ":4: a comment line among the vertices (comments are read only in the header)");
  EXPECT_EQ(errorFor("short_vertex.off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n"),
            tmpPath("short_vertex.off") + ":4: a vertex has 2 numbers, the header asks for 3");
}

TEST(MeshFileData, AbsurdCountsFailAtOnce) {
  const auto start = std::chrono::steady_clock::now();
  const std::string path = tmpPath("two_billion.off");
  EXPECT_EQ(errorFor("two_billion.off", "OFF\n2000000000 1 0\n0 0 0\n3 0 0 0\n"),
            path +
                ": the header declares 2000000000 vertices, more than the file's 33 bytes can "
                "hold");
  EXPECT_EQ(
      errorFor("count_word.off", "OFF\nmany 1 0\n0 0 0\n"),
      tmpPath("count_word.off") + ":2: the vertex count must be a whole number, got \"many\"");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

TEST(MeshFileData, ObjNonFiniteCoordinates) {
  const std::string tri = "v 1 0 0\nv 0 1 0\nf 1 2 3\n";
  EXPECT_EQ(errorFor("nan.obj", "v nan 1 0\n" + tri),
            tmpPath("nan.obj") + ":1: vertex coordinate \"nan\" is not finite");
  EXPECT_EQ(errorFor("inf.obj", "v 0 0 0\nv 1 -inf 0\nv 0 1 0\nf 1 2 3\n"),
            tmpPath("inf.obj") + ":2: vertex coordinate \"-inf\" is not finite");
  EXPECT_EQ(
      errorFor("e39.obj", "v 1e39 1 0\n" + tri),
      tmpPath("e39.obj") + ":1: vertex coordinate \"1e39\" is beyond the float range (3.4e38)");
  EXPECT_EQ(errorFor("word.obj", "v abc 1 0\n" + tri),
            tmpPath("word.obj") + ":1: vertex coordinate \"abc\" is not a number");
  EXPECT_EQ(errorFor("w0.obj", "v 0 0 0 0\n" + tri), tmpPath("w0.obj") + ":1: a vertex has w = 0");
  EXPECT_EQ(errorFor("nan_uv.obj", "v 0 0 0\n" + tri + "vt nan 0\n"),
            tmpPath("nan_uv.obj") + ":5: texture coordinate \"nan\" is not finite");
}

TEST(MeshFileData, ObjIndicesOutOfRange) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_EQ(errorFor("big.obj", v + "f 1 2 7\n"),
            tmpPath("big.obj") + ":4: a face refers to vertex 7, but the file has 3 vertices");
  EXPECT_EQ(errorFor("huge.obj", v + "f 1 2 99999999999999999999\n"),
            tmpPath("huge.obj") +
                ":4: a face refers to vertex 4611686018427387904, but the file has 3 vertices");
  EXPECT_EQ(errorFor("back.obj", v + "f -1 -2 -4\n"),
            tmpPath("back.obj") + ":4: a face refers to vertex -4, but 3 vertices come before it");
  EXPECT_EQ(errorFor("zero.obj", v + "f 0 1 2\n"),
            tmpPath("zero.obj") + ":4: a face refers to vertex 0 (OBJ numbers them from 1)");
  EXPECT_EQ(errorFor("uv.obj", v + "vt 0 0\nf 1/1 2/1 3/2\n"),
            tmpPath("uv.obj") +
                ":5: a face refers to texture coordinate 2, but the file has 1 texture coordinate");
  EXPECT_EQ(errorFor("normal.obj", v + "vn 0 0 1\nf 1//1 2//1 3//-2\n"),
            tmpPath("normal.obj") + ":5: a face refers to normal -2, but 1 normal come before it");
  EXPECT_EQ(errorFor("line.obj", v + "f 1 2 3\nl 1 9\n"),
            tmpPath("line.obj") + ":5: a line refers to vertex 9, but the file has 3 vertices");
  EXPECT_EQ(errorFor("word_index.obj", v + "f 1 2 x\n"),
            tmpPath("word_index.obj") + ":4: a face has \"x\" where an index was expected");
}

TEST(MeshFileData, ObjWrongCounts) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  // assimp would skip this vertex and shift every later index.
  EXPECT_EQ(
      errorFor("two.obj", "v 9 9\n" + v + "f 1 2 3\n"),
      tmpPath("two.obj") + ":1: a vertex has 3 coordinates (4 with w, 6 with a colour), got 2");
  EXPECT_EQ(errorFor("face2.obj", v + "f 1 2\n"),
            tmpPath("face2.obj") + ":4: a face of 2 vertices (a face needs 3 or more)");
  EXPECT_EQ(errorFor("vt1.obj", v + "vt 0.5\nf 1 2 3\n"),
            tmpPath("vt1.obj") + ":4: a texture coordinate has 2 or 3 numbers, got 1");
}

// Valid files the checks must not refuse: what assimp reads as the OBJ and OFF formats allow.
TEST(MeshFileData, ValidVariantsStillLoad) {
  // Forward and relative references, comments, a continued line, a byte order mark, numbers
  // as assimp reads them ("3.1+e2" is 3.1, 1e-400 is 0), w, colours, normals that are NaN
  // (replaced by computed ones).
  const Mesh obj = loadMesh(writeFile("variants.obj",
                                      "\xEF\xBB\xBF# comment\n"
                                      "f 1 2 3\n"
                                      "v 0 0 0 # origin\n"
                                      "v 1 0 \\\n0\n"
                                      "v +0 3.1+e2 1e-400 1\n"
                                      "v 0 0 1 0.5 0.5 0.5\n"
                                      "vn nan 0 1\n"
                                      "  v indented lines are skipped by assimp\n"
                                      "f -4 -3 -1\n"));
  EXPECT_EQ(obj.triangleCount(), 2u);
  expectWellFormed(obj);
  // The header on one line, without "OFF", blank lines, trailing comments, CRLF.
  EXPECT_EQ(loadMesh(writeFile("oneline.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"))
                .triangleCount(),
            1u);
  EXPECT_EQ(loadMesh(writeFile("headerless.off",
                               "# no header\n3 1 0\n\n0 0 0 # a\r\n1 0 0\r\n0 1 0\n\n3 0 1 2\n"))
                .triangleCount(),
            1u);
  const Mesh coff = loadMesh(writeFile("colour.off",
                                       "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
                                       "0 1 0 0 0 255 255\n3 0 1 2 128 128 128\n"));
  EXPECT_EQ(coff.triangleCount(), 1u);
}

std::string plyHeader(const std::string& format, int vertices, int faces) {
  return "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

TEST(MeshFileData, AsciiPly) {
  const std::string h = plyHeader("ascii", 3, 1);  // 9 lines
  EXPECT_EQ(errorFor("nan.ply", h + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"),
            tmpPath("nan.ply") + ":11: vertex 1 has \"y\" = \"nan\", which is not finite");
  EXPECT_EQ(
      errorFor("e39.ply", h + "0 0 0\n1 0 -1e39\n0 1 0\n3 0 1 2\n"),
      tmpPath("e39.ply") + ":11: vertex 1 has \"z\" = \"-1e39\", beyond the float range (3.4e38)");
  EXPECT_EQ(errorFor("index.ply", h + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
            tmpPath("index.ply") +
                ":13: face 0 refers to vertex 3, but the file has 3 vertices (0 to 2)");
  EXPECT_EQ(errorFor("negative.ply", h + "0 0 0\n1 0 0\n0 1 0\n3 0 -5 1\n"),
            tmpPath("negative.ply") +
                ":13: face 0 refers to vertex -5, but the file has 3 vertices (0 to 2)");
  // A face of no vertices aborts assimp's triangulation (SIGABRT): refused before.
  EXPECT_EQ(
      errorFor("empty_face.ply", plyHeader("ascii", 3, 2) + "0 0 0\n1 0 0\n0 1 0\n0\n3 0 1 2\n"),
      tmpPath("empty_face.ply") + ":13: face 0 has no vertices");
  // assimp reads one element a line; one split over two lines also aborted it.
  EXPECT_EQ(errorFor("split.ply", h + "0 0\n0\n1 0 0\n0 1 0\n3 0 1 2\n"),
            tmpPath("split.ply") + ":10: vertex 0 ends before its \"z\" (the line holds 2 values)");
  EXPECT_EQ(
      errorFor("joined.ply", h + "0 0 0 1 0 0 0 1 0 3 0 1 2\n"),
      tmpPath("joined.ply") + ":10: vertex 0 has 13 values on its line, but the header declares 3");
  EXPECT_EQ(errorFor("few.ply", h + "0 0 0\n1 0 0\n"),
            tmpPath("few.ply") +
                ":11: the file ends after 2 of the 3 \"vertex\" elements its header declares");
  EXPECT_EQ(
      errorFor("short_face.ply", h + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n"),
      tmpPath("short_face.ply") +
          ":13: face 0 ends before its 3 values of \"vertex_indices\" (the line holds 3 values)");
  // An empty line (in a CRLF file, even one) aborted assimp too.
  EXPECT_EQ(
      errorFor("blank.ply", h + "0 0 0\r\n\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n"),
      tmpPath("blank.ply") + ":11: an empty line where vertex 1 was expected (one element a line)");
  EXPECT_EQ(
      loadMesh(writeFile("crlf.ply", h + "0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n")).triangleCount(),
      1u);
}

// A binary little-endian PLY of 3 vertices and the faces given (count, then indices).
std::string binaryPly(const float (&v)[9], const std::vector<std::vector<std::int32_t>>& faces,
                      std::size_t cut = 0) {
  std::string bytes = plyHeader("binary_little_endian", 3, static_cast<int>(faces.size()));
  bytes.append(reinterpret_cast<const char*>(v), sizeof v);
  for (const auto& f : faces) {
    bytes += static_cast<char>(f.size());
    bytes.append(reinterpret_cast<const char*>(f.data()), f.size() * 4);
  }
  return bytes.substr(0, bytes.size() - cut);
}

TEST(MeshFileData, BinaryPly) {
  const float ok[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  float nan[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  nan[7] = std::nanf("");
  EXPECT_EQ(errorFor("nan_binary.ply", binaryPly(nan, {{0, 1, 2}})),
            tmpPath("nan_binary.ply") + ": vertex 2 has a non-finite \"y\"");
  EXPECT_EQ(errorFor("index_binary.ply", binaryPly(ok, {{0, 1, 2}, {0, 1, 7}})),
            tmpPath("index_binary.ply") +
                ": face 1 refers to vertex 7, but the file has 3 vertices (0 to 2)");
  EXPECT_EQ(errorFor("negative_binary.ply", binaryPly(ok, {{0, -5, 2}})),
            tmpPath("negative_binary.ply") +
                ": face 0 refers to vertex -5, but the file has 3 vertices (0 to 2)");
  EXPECT_EQ(errorFor("empty_face_binary.ply", binaryPly(ok, {{}, {0, 1, 2}})),
            tmpPath("empty_face_binary.ply") + ": face 0 has no vertices");
  EXPECT_EQ(errorFor("cut_binary.ply", binaryPly(ok, {{0, 1, 2}, {0, 2, 1}}, 3)),
            tmpPath("cut_binary.ply") + ": the file ends in face 1 of the 2 its header declares");
}

TEST(MeshFileData, Stl) {
  const std::string facet = " facet normal 0 0 1\n  outer loop\n";
  EXPECT_EQ(errorFor("nan.stl", "solid s\n" + facet +
                                    "   vertex 0 0 0\n   vertex 1 nan 0\n   vertex 0 1 0\n"
                                    "  endloop\n endfacet\nendsolid s\n"),
            tmpPath("nan.stl") + ":5: vertex coordinate \"nan\" is not finite");
  EXPECT_EQ(errorFor("four.stl", "solid s\n" + facet +
                                     "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\n"
                                     "endloop\nendfacet\nendsolid s\n"),
            tmpPath("four.stl") + ":7: a facet has more than 3 vertices");
  EXPECT_EQ(errorFor("two.stl", "solid s\n" + facet +
                                    "vertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid s\n"),
            tmpPath("two.stl") + ":7: a facet has 2 vertices, not 3");
  // Binary: 80 bytes, the count, 50 bytes a triangle.
  const auto binary = [](std::uint32_t count, int triangles, float value) {
    std::string bytes(80, ' ');
    bytes.append(reinterpret_cast<const char*>(&count), 4);
    for (int t = 0; t < triangles; ++t) {
      const float facet[12] = {0, 0, 1, 0, 0, 0, 1, value, 0, 0, 1, 0};
      bytes.append(reinterpret_cast<const char*>(facet), sizeof facet);
      bytes.append(2, '\0');
    }
    return bytes;
  };
  EXPECT_EQ(errorFor("inf_binary.stl", binary(2, 2, std::numeric_limits<float>::infinity())),
            tmpPath("inf_binary.stl") + ": triangle 0 has a non-finite vertex coordinate");
  EXPECT_EQ(
      errorFor("short_binary.stl", binary(3, 2, 0.0f)),
      tmpPath("short_binary.stl") +
          ": a binary STL header declares 3 triangles (234 bytes), but the file has 184 bytes");
}

TEST(MeshFileData, GlbHeaderAgainstTheFileSize) {
  const auto glb = [](std::uint32_t length, std::uint32_t chunk) {
    std::string bytes = "glTF";
    const std::uint32_t version = 2;
    bytes.append(reinterpret_cast<const char*>(&version), 4);
    bytes.append(reinterpret_cast<const char*>(&length), 4);
    bytes.append(reinterpret_cast<const char*>(&chunk), 4);
    bytes += "JSON{}  ";
    return bytes;
  };
  EXPECT_EQ(errorFor("long.glb", glb(1000, 4)),
            tmpPath("long.glb") + ": the glb header declares 1000 bytes, but the file has 24");
  EXPECT_EQ(errorFor("chunk.glb", glb(24, 100)),
            tmpPath("chunk.glb") +
                ": glb chunk 0 declares 100 bytes, beyond the end of the file (24 bytes)");
}

TEST(MeshFileData, OnlyRegularFilesAreRead) {
  EXPECT_EQ(errorOf("/dev/zero"), "/dev/zero: cannot read file: not a regular file");
  const std::string fifo = tmpPath("fifo.obj");
  fs::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(errorOf(fifo),
            fifo + ": cannot read file: not a regular file");  // no wait for a writer
  fs::remove(fifo);
}

TEST(MeshFileData, MessagesStayOneLine) {
  // Control characters and long words are quoted, escaped and cut.
  const std::string msg = errorFor("control.obj", "v 0 \x1b[2J\r\x01" + std::string(100, 'x') +
                                                      " 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(msg, tmpPath("control.obj") + ":1: vertex coordinate \"\\x1B[2J\" is not a number");
  const std::string cut = errorFor("long.obj", "v 0 " + std::string(100, 'y') + " 0\n");
  EXPECT_EQ(cut, tmpPath("long.obj") + ":1: vertex coordinate \"" + std::string(40, 'y') +
                     "...\" is not a number");
}

}  // namespace
}  // namespace illum

namespace illum {
namespace {

// assimp's own checks (ai_assert) abort the process in Debian's build; mesh_file.cpp turns
// them into errors. A PLY face of no vertex fails one in assimp's triangulation: loadMesh
// refuses such a file first, and assimp called directly reports it instead of aborting.
TEST(MeshFileData, AssimpAssertionsAreErrorsNotAborts) {
  const std::string path =
      writeFile("assert.ply", plyHeader("ascii", 3, 2) + "0 0 0\n1 0 0\n0 1 0\n0\n3 0 1 2\n");
  EXPECT_EQ(errorOf(path), path + ":13: face 0 has no vertices");
  Assimp::Importer importer;
  EXPECT_EQ(importer.ReadFile(path, aiProcess_Triangulate), nullptr);
  EXPECT_NE(std::string(importer.GetErrorString())
                .find("assimp failed its internal check \"numOut != pMesh->mNumFaces\""),
            std::string::npos)
      << importer.GetErrorString();
}

}  // namespace
}  // namespace illum
