// The web page's OBJ reader (web/src/obj_reader.cpp, no assimp) against the desktop's
// illum::loadMesh (assimp): on the OBJ files of tests/web/data, on those of Debian's
// assimp-testmodels and on files made at random here, both give the same mesh (the same
// vertices in the same order, the same triangles corner for corner) or refuse the file with
// the same message. Tolerances: positions and uvs within 1e-6 of max(1, |value|), normals
// within 1e-6 (both read numbers as assimp's fast_atof does; they have agreed exactly so far).
// Also the page's assets (web/src/assets.cpp): its messages, and the files a scene names.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "assets.h"
#include "gnu_sort.h"
#include "illum/error.h"
#include "illum/io/image_file.h"
#include "illum/io/mesh_file.h"
#include "illum/io/scene_files.h"
#include "illum/scene_file.h"
#include "obj_reader.h"
#include "scratch_files.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

const std::string kData = std::string(ILLUM_SOURCE_DIR) + "/tests/web/data";

std::string data(const std::string& name) { return kData + "/" + name; }

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Outcome {
  bool loaded = false;
  Mesh mesh;
  std::string error;
};

template <class Read>
Outcome outcome(Read read) {
  Outcome o;
  try {
    o.mesh = read();
    o.loaded = true;
  } catch (const InputError& e) {
    o.error = e.what();
  }
  return o;
}

bool near(float a, float b, float tolerance) {
  return std::fabs(a - b) <= tolerance * std::max(1.0f, std::fabs(a));
}
bool near(glm::vec3 a, glm::vec3 b, float t) {
  return near(a.x, b.x, t) && near(a.y, b.y, t) && near(a.z, b.z, t);
}
std::string text(glm::vec3 v) {
  std::ostringstream s;
  s.precision(9);
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}

// The same mesh: sizes, triangles index for index, then each vertex.
void expectSameMesh(const Mesh& desktop, const Mesh& web) {
  ASSERT_EQ(web.triangles.size(), desktop.triangles.size());
  ASSERT_EQ(web.positions.size(), desktop.positions.size());
  ASSERT_EQ(web.normals.size(), desktop.normals.size());
  ASSERT_EQ(web.uvs.size(), desktop.uvs.size());
  int shown = 0;
  for (std::size_t i = 0; i < web.triangles.size() && shown < 5; ++i)
    if (web.triangles[i] != desktop.triangles[i]) {
      ADD_FAILURE() << "triangle " << i << ": web (" << web.triangles[i].x << ", "
                    << web.triangles[i].y << ", " << web.triangles[i].z << "), desktop ("
                    << desktop.triangles[i].x << ", " << desktop.triangles[i].y << ", "
                    << desktop.triangles[i].z << ")";
      ++shown;
    }
  for (std::size_t i = 0; i < web.positions.size() && shown < 10; ++i) {
    if (!near(web.positions[i], desktop.positions[i], 1e-6f)) {
      ADD_FAILURE() << "position " << i << ": web " << text(web.positions[i]) << ", desktop "
                    << text(desktop.positions[i]);
      ++shown;
    }
    if (glm::length(web.normals[i] - desktop.normals[i]) > 1e-6f) {
      ADD_FAILURE() << "normal " << i << ": web " << text(web.normals[i]) << ", desktop "
                    << text(desktop.normals[i]);
      ++shown;
    }
    if (!web.uvs.empty() &&
        !near(glm::vec3(web.uvs[i], 0.0f), glm::vec3(desktop.uvs[i], 0.0f), 1e-6f)) {
      ADD_FAILURE() << "uv " << i << ": web " << text(glm::vec3(web.uvs[i], 0.0f)) << ", desktop "
                    << text(glm::vec3(desktop.uvs[i], 0.0f));
      ++shown;
    }
  }
}

// Both readers on one file: the same mesh or the same message. Returns whether it loaded.
bool expectSameOutcome(const std::string& path) {
  SCOPED_TRACE(path);
  const Outcome desktop = outcome([&] { return loadMesh(path); });
  const Outcome web = outcome([&] { return web::readObjMesh(path); });
  if (!desktop.loaded || !web.loaded) {
    EXPECT_EQ(web.loaded, desktop.loaded) << "web: " << web.error << "\ndesktop: " << desktop.error;
    EXPECT_EQ(web.error, desktop.error);
    return false;
  }
  expectSameMesh(desktop.mesh, web.mesh);
  return true;
}

std::vector<std::string> objFiles(const fs::path& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (it->is_regular_file(ec) && ext == ".obj") files.push_back(it->path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(WebObj, DataFilesMatchDesktop) {
  const std::vector<std::string> files = objFiles(kData);
  ASSERT_GE(files.size(), 20u);
  int loaded = 0, refused = 0;
  for (const std::string& f : files) (expectSameOutcome(f) ? loaded : refused)++;
  EXPECT_GE(loaded, 14);
  EXPECT_GE(refused, 8);
}

// Values worked out by hand, on the web reader alone (the desktop gives the same: above).
TEST(WebObj, HandCheckedMeshes) {
  // Quads with a normal and uvs per face: the corners of different faces stay apart.
  const Mesh cube = web::readObjMesh(data("cube.obj"));
  EXPECT_EQ(cube.triangleCount(), 12u);
  EXPECT_EQ(cube.positions.size(), 24u);
  ASSERT_EQ(cube.uvs.size(), 24u);
  // The first face "1/1/1 4/4/1 3/3/1 2/2/1", fanned from its first corner.
  EXPECT_EQ(cube.triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(cube.triangles[1], glm::uvec3(0, 2, 3));
  EXPECT_EQ(cube.positions[1], glm::vec3(-0.5f, 0.5f, -0.5f));
  EXPECT_EQ(cube.uvs[1], glm::vec2(0.0f, 1.0f));
  for (int i = 0; i < 4; ++i) EXPECT_EQ(cube.normals[i], glm::vec3(0, 0, -1));

  // The concave quad "5 6 7 8" of quads.obj is fanned from its concave corner, vertex 7.
  const Mesh quads = web::readObjMesh(data("quads.obj"));
  ASSERT_EQ(quads.triangleCount(), 8u);
  const auto corner = [&](std::size_t t, int k) { return quads.positions[quads.triangles[t][k]]; };
  EXPECT_EQ(corner(2, 0), glm::vec3(4, 0.5f, 0));
  EXPECT_EQ(corner(2, 1), glm::vec3(3, 2, 0));
  EXPECT_EQ(corner(2, 2), glm::vec3(3, 0, 0));
  EXPECT_EQ(corner(3, 0), glm::vec3(4, 0.5f, 0));
  EXPECT_EQ(corner(3, 1), glm::vec3(3, 0, 0));
  EXPECT_EQ(corner(3, 2), glm::vec3(5, 0, 0));

  // Two triangles and no normals: 4 vertices once joined, the smooth normal of the shared
  // corners the unit sum of the two faces' unit normals.
  const Mesh tri = web::readObjMesh(data("triangles.obj"));
  ASSERT_EQ(tri.positions.size(), 4u);
  const glm::vec3 a = glm::normalize(glm::vec3(0.0f, -0.5f, 1.0f));  // (1,0,0) x (1,1,0.5)
  const glm::vec3 b = glm::normalize(glm::vec3(-0.5f, 0.0f, 1.0f));  // (1,1,0.5) x (0,1,0)
  EXPECT_LT(glm::length(tri.normals[0] - glm::normalize(a + b)), 1e-6f);
  EXPECT_LT(glm::length(tri.normals[1] - a), 1e-6f);
  EXPECT_LT(glm::length(tri.normals[2] - glm::normalize(a + b)), 1e-6f);
  EXPECT_LT(glm::length(tri.normals[3] - b), 1e-6f);

  // w divides; "1,25" is 1.25 to assimp (a comma is a decimal point), "3.1+e2" is 3.1.
  const Mesh h = web::readObjMesh(data("homogeneous.obj"));
  const auto has = [&](glm::vec3 p) {
    return std::any_of(h.positions.begin(), h.positions.end(),
                       [&](glm::vec3 q) { return glm::length(q - p) < 1e-6f; });
  };
  EXPECT_TRUE(has({1, 0, 0}));
  EXPECT_TRUE(has({0, 6, 0}));
  EXPECT_TRUE(has({1.25f, 0.25f, -0.75f}));
  EXPECT_TRUE(has({2, 3.1f, 0.001f}));

  // A mesh of faces, lines and points keeps its 3 faces' triangles (4 once the quad is cut).
  EXPECT_EQ(web::readObjMesh(data("lines.obj")).triangleCount(), 4u);
}

TEST(WebObj, RefusalsAreTheDesktops) {
  const auto error = [](const std::string& name) {
    try {
      web::readObjMesh(data(name));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(loaded)");
  };
  EXPECT_EQ(error("bad_index.obj"),
            data("bad_index.obj") + ":4: a face refers to vertex 4, but the file has 3 vertices");
  EXPECT_EQ(error("bad_number.obj"),
            data("bad_number.obj") + ":2: vertex coordinate \"zero\" is not a number");
  EXPECT_EQ(error("w_zero.obj"), data("w_zero.obj") + ":1: a vertex has w = 0");
  EXPECT_EQ(error("too_small.obj"), data("too_small.obj") + ": OBJ-file is too small.");
  EXPECT_EQ(error("face_comment.obj"), data("face_comment.obj") + ": OBJ: Invalid face index.");
  EXPECT_EQ(error("vt_point.obj"), data("vt_point.obj") + ": OBJ: Invalid number of components");
  EXPECT_EQ(error("lines_only.obj"),
            data("lines_only.obj") + ": no triangles in the file (points and lines are ignored)");
  EXPECT_EQ(error("missing.obj"),
            data("missing.obj") + ": cannot read file: No such file or directory");
}

TEST(WebObj, AssimpTestModelsMatchDesktop) {
  const fs::path root = "/usr/share/assimp/models";
  std::error_code ec;
  if (!fs::is_directory(root, ec)) GTEST_SKIP() << "assimp-testmodels is not installed";
  std::vector<std::string> files = objFiles(root / "OBJ");
  for (const std::string& f : objFiles(root / "invalid")) files.push_back(f);
  ASSERT_GE(files.size(), 20u);
  int loaded = 0;
  for (const std::string& f : files) loaded += expectSameOutcome(f);
  EXPECT_GE(loaded, 15);
}

// Random OBJ files from a fixed seed: statements of every kind, numbers and references
// written in the ways assimp reads differently, lines it skips or joins.
class RandomObj {
 public:
  explicit RandomObj(std::uint64_t seed) : state_(seed) {}

  std::string file() {
    std::string out;
    vertices_ = uvs_ = normals_ = 0;
    grid_ = pick(3) == 0;    // small integers only: shared corners, flat polygons, slivers
    quirks_ = pick(3) == 0;  // the rarer ways of writing a file
    const int statements = 5 + pick(60);
    if (pick(8) == 0) out += "mtllib materials.mtl\n";
    for (unsigned i = 3 + pick(8); i > 0; --i) {
      out += "v " + number() + " " + number() + " " + number() + "\n";
      ++vertices_;
    }
    for (int i = 0; i < statements; ++i) {
      out += quirks_ ? quirk(statement()) : statement();
      out += pick(12) == 0 ? "\r\n" : "\n";
    }
    return out;
  }

 private:
  unsigned pick(unsigned n) {
    state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<unsigned>((state_ >> 33) % n);
  }

  // A number as files write them, and as assimp reads some differently ("1,5" is 1.5 to it;
  // a "v" with ".5" is skipped).
  std::string number() {
    if (grid_) return std::to_string(pick(3));
    char buf[64];
    const int a = static_cast<int>(pick(5)), b = static_cast<int>(pick(1000)),
              e = static_cast<int>(pick(4));
    switch (pick(24)) {
      case 0:
        std::snprintf(buf, sizeof buf, "%d.%de-%d", a, b, e);
        break;
      case 1:
        std::snprintf(buf, sizeof buf, "%de%d", a, e);
        break;
      case 2:
        std::snprintf(buf, sizeof buf, "+%d", a);
        break;
      case 3:
        std::snprintf(buf, sizeof buf, "%d.", a);
        break;
      case 4:
        std::snprintf(buf, sizeof buf, "%d,%d", a, b);
        break;
      case 5:
        std::snprintf(buf, sizeof buf, pick(4) ? "%d.5" : ".%d", b);
        break;
      case 6:
        std::snprintf(buf, sizeof buf, "-0.%03d", b);
        break;
      case 7:
      case 8:
      case 9:
        std::snprintf(buf, sizeof buf, "%d", a);
        break;
      default:
        std::snprintf(buf, sizeof buf, pick(2) ? "%d.%d" : "-%d.%d", a, b);
    }
    return buf;
  }

  std::string reference(unsigned count) {
    if (count == 0) return "1";
    if (pick(6) == 0) return "-" + std::to_string(1 + pick(count));
    return std::to_string(1 + pick(count + (pick(40) == 0 ? 2 : 0)));
  }

  std::string corner() {
    std::string c = reference(vertices_);
    const unsigned kind = pick(5);
    if ((kind == 0 || kind == 2) && uvs_ == 0 && pick(4)) return c;
    if (kind >= 1 && kind <= 3 && normals_ == 0 && pick(4)) return c;
    switch (kind) {
      case 0:
        return c + "/" + reference(uvs_);
      case 1:
        return c + "//" + reference(normals_);
      case 2:
        return c + "/" + reference(uvs_) + "/" + reference(normals_);
      case 3:
        return c + "/" + reference(normals_);  // a normal to assimp when there are no uvs
      default:
        return c;
    }
  }

  std::string statement() {
    static const char* const kNames[] = {"a", "b", "c", "red", "blue", "side"};
    const unsigned kind = pick(100);
    std::string s;
    if (kind < 30) {
      s = "v " + number() + " " + number() + " " + number();
      const unsigned extra = pick(24);
      if (extra < 2) s += " " + std::to_string(1 + pick(3));  // w
      if (extra == 2) s += " 0.5 0.5 0.5";                    // a colour
      ++vertices_;
      if (pick(20) == 0) s = "  " + s;  // skipped by assimp
    } else if (kind < 38) {
      s = "vt " + number() + " " + number() + (pick(3) == 0 ? " " + number() : "");
      ++uvs_;
    } else if (kind < 46) {
      s = "vn " + number() + " " + number() + " " + number();
      ++normals_;
    } else if (kind < 80) {
      const unsigned n = 3 + (pick(3) == 0 ? pick(6) : 0);
      s = "f";
      for (unsigned k = 0; k < n; ++k) s += " " + corner();
    } else if (kind < 84) {
      s = "l " + reference(vertices_) + " " + reference(vertices_);
    } else if (kind < 86) {
      s = "p " + reference(vertices_);
    } else if (kind < 90) {
      s = std::string(pick(2) ? "o " : "g ") + kNames[pick(6)];
    } else if (kind < 94) {
      s = std::string("usemtl ") + kNames[pick(6)];
    } else if (kind < 96) {
      s = "s " + std::to_string(pick(2));
    } else if (kind < 98) {
      s = "# a comment";
    } else {
      s = "v " + number() + " " + number() + " \\\n" + number();  // a continued line
      ++vertices_;
    }
    return s;
  }

  // A statement written another way, or another statement: tabs and runs of blanks, a
  // trailing blank or comment, a line ending in '\r' alone, a line continued by an empty one
  // (assimp then reads a stale part of its line buffer), statements without their arguments.
  std::string quirk(std::string s) {
    switch (pick(16)) {
      case 0:
        std::replace(s.begin(), s.end(), ' ', '\t');
        return s;
      case 1:
        return s + "  ";
      case 2:
        return s + " # comment";
      case 3:
        return s + "\r" + statement();
      case 4:
        return s + " \\\n";
      case 5:
        return s + "            " + std::string(pick(60), 'x');
      case 6: {
        static const char* const kBare[] = {"g",
                                            "o",
                                            "usemtl",
                                            "f",
                                            "v",
                                            "vt",
                                            "vn",
                                            "l",
                                            "g a b",
                                            "mtllib materials.mtl",
                                            "mtllib none.mtl",
                                            "vn nan 0 1",
                                            "vn 0 0 0",
                                            "cstype bezier\nend",
                                            "f 1 2 /",
                                            "p 1 2 3"};
        return kBare[pick(16)];
      }
      default:
        return s;
    }
  }

  std::uint64_t state_;
  unsigned vertices_ = 0, uvs_ = 0, normals_ = 0;
  bool grid_ = false, quirks_ = false;
};

TEST(WebObj, RandomFilesMatchDesktop) {
  const std::string dir = fs::path(test::scratchPath("web_obj", "x")).parent_path().string();
  fs::copy_file(data("materials.mtl"), dir + "/materials.mtl",
                fs::copy_options::overwrite_existing);
  RandomObj random(std::getenv("SEED") ? std::strtoull(std::getenv("SEED"), nullptr, 10)
                                       : 20240613);
  int loaded = 0;
  const int kFiles = std::getenv("NFILES") ? std::atoi(std::getenv("NFILES")) : 400;
  for (int i = 0; i < kFiles; ++i) {
    const std::string path =
        test::writeScratch("web_obj", "random" + std::to_string(i) + ".obj", random.file());
    loaded += expectSameOutcome(path);
    if (HasFailure()) break;
  }
  EXPECT_GE(loaded, kFiles / 5);
  EXPECT_LE(loaded, kFiles - kFiles / 5);
}

// gnuSort leaves equal elements in the order libstdc++'s std::sort does (assimp's SpatialSort
// sums normals in that order): keys with many ties, of sizes around the insertion-sort runs.
TEST(WebObj, GnuSortOrdersTiesAsLibstdcxx) {
#ifndef __GLIBCXX__
  GTEST_SKIP() << "the reference is libstdc++'s std::sort";
#else
  std::uint64_t state = 7;
  const auto pick = [&](unsigned n) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<unsigned>((state >> 33) % n);
  };
  using Item = std::pair<float, unsigned>;  // a key, and where the item started
  const auto less = [](const Item& a, const Item& b) { return a.first < b.first; };
  for (int run = 0; run < 300; ++run) {
    const unsigned n = run < 40 ? static_cast<unsigned>(run) : 1 + pick(run < 200 ? 100 : 3000);
    const unsigned distinct = 1 + pick(run % 3 == 0 ? 3 : 50);
    std::vector<Item> a(n);
    for (unsigned i = 0; i < n; ++i) a[i] = {static_cast<float>(pick(distinct)), i};
    if (run % 5 == 0) std::sort(a.begin(), a.end(), less);  // sorted and reversed inputs too
    if (run % 10 == 0) std::reverse(a.begin(), a.end());
    std::vector<Item> expected = a;
    std::sort(expected.begin(), expected.end(), less);
    std::vector<Item> heap = a, expectedHeap = a;  // past the depth limit: heapsort
    std::partial_sort(expectedHeap.begin(), expectedHeap.end(), expectedHeap.end(), less);
    web::gnu_sort_detail::heapSort(heap.begin(), heap.end(), less);
    ASSERT_EQ(heap, expectedHeap) << "run " << run << ", " << n << " items";
    web::gnuSort(a.begin(), a.end(), less);
    ASSERT_EQ(a, expected) << "run " << run << ", " << n << " items";
  }
#endif
}

// --- The page's assets ---------------------------------------------------------------------

std::string assetError(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(WebAssets, MessagesAreTheDesktops) {
  const SceneAssets page = web::pageAssets(), desktop = fileAssets();
  const std::string missing = data("missing.obj"), png = data("missing.png");
  EXPECT_EQ(assetError([&] { page.mesh(missing); }), assetError([&] { desktop.mesh(missing); }));
  EXPECT_EQ(assetError([&] { page.image(png); }), assetError([&] { desktop.image(png); }));
  EXPECT_EQ(assetError([&] { page.image(data("cube.obj")); }),
            assetError([&] { desktop.image(data("cube.obj")); }));
  // Another mesh format: missing is missing, else the formats the page reads.
  EXPECT_EQ(assetError([&] { page.mesh(data("missing.ply")); }),
            data("missing.ply") + ": cannot read file: No such file or directory");
  const std::string ply = test::writeScratch("web_obj", "bunny.PLY", "ply\n");
  EXPECT_EQ(assetError([&] { page.mesh(ply); }),
            ply +
                ": the web page reads OBJ mesh files only (the illum command reads .ply); "
                "convert it to OBJ, e.g. with \"assimp export bunny.PLY bunny.obj\" (Debian "
                "package assimp-utils)");
}

TEST(WebAssets, SceneLoadsAsOnTheDesktop) {
  const std::string path = data("mesh-scene.json");
  const Scene desktop = loadScene(path);
  const Scene web = parseScene(readText(path), path, kData, web::pageAssets());
  ASSERT_EQ(web.objects.size(), desktop.objects.size());
  for (std::size_t i = 0; i < web.objects.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(web.objects[i].kind, desktop.objects[i].kind);
    expectSameMesh(desktop.objects[i].mesh, web.objects[i].mesh);
    const Texture &wt = web.objects[i].material.texture, &dt = desktop.objects[i].material.texture;
    EXPECT_EQ(wt.kind, dt.kind);
    if (wt.image && dt.image) {
      EXPECT_EQ(wt.image->pixels, dt.image->pixels);
    }
  }
  EXPECT_EQ(web.objects[0].mesh.triangleCount(), 32u * 16u * 2u);
  ASSERT_TRUE(web.objects[2].material.texture.image);
  EXPECT_EQ(web.objects[2].material.texture.image->width, 8);
  // A bad mesh is located at its "file" value, word for word as the desktop says it.
  const std::string bad = test::writeScratch(
      "web_obj", "bad-scene.json",
      "{\"objects\": [{\"shape\": \"mesh\", \"file\": \"" + data("bad_index.obj") + "\"}]}");
  EXPECT_EQ(assetError([&] { parseScene(readText(bad), bad, ".", web::pageAssets()); }),
            assetError([&] { loadScene(bad); }));
}

TEST(WebAssets, AssetPathsListTheSceneFiles) {
  const std::string scene = readText(data("mesh-scene.json"));
  // Files not there yet: the scene's own. Once the OBJ files are there, their material files
  // too (cube.obj's mtllib names materials.mtl, then the fallback cube.mtl; torus.obj has none).
  EXPECT_EQ(web::assetPaths(scene, "mesh-scene.json", "no/such/folder"),
            (std::vector<std::string>{"no/such/folder/torus.obj", "no/such/folder/cube.obj",
                                      "no/such/folder/checker.png"}));
  EXPECT_EQ(web::assetPaths(scene, "mesh-scene.json", kData),
            (std::vector<std::string>{data("torus.obj"), data("cube.obj"), data("materials.mtl"),
                                      data("cube.mtl"), data("checker.png")}));
  // A texture named twice is listed once; a scene with an error lists what comes before it;
  // malformed JSON lists nothing.
  const std::string twice =
      "{\"objects\": [{\"shape\": \"sphere\", \"material\": {\"texture\": \"t.png\"}},"
      " {\"shape\": \"sphere\", \"material\": {\"texture\": {\"image\": \"t.png\"},"
      " \"normal_map\": \"n.png\"}}, {\"shape\": \"mesh\", \"file\": \"m/a.obj\"},"
      " {\"shape\": \"cube\", \"size\": -1}, {\"shape\": \"mesh\", \"file\": \"b.obj\"}]}";
  EXPECT_EQ(web::assetPaths(twice, "s.json", "scenes"),
            (std::vector<std::string>{"scenes/t.png", "scenes/n.png", "scenes/m/a.obj"}));
  EXPECT_EQ(web::assetPaths(twice, "s.json", ""),
            (std::vector<std::string>{"./t.png", "./n.png", "./m/a.obj"}));
  EXPECT_TRUE(web::assetPaths("{\"objects\": [", "s.json", ".").empty());
  EXPECT_EQ(std::string(illum_asset_paths("s.json", twice.c_str(), "scenes")),
            "scenes/t.png\nscenes/n.png\nscenes/m/a.obj");
  EXPECT_EQ(std::string(illum_asset_paths("s.json", "{}", nullptr)), "");
}

}  // namespace
}  // namespace illum
