// Mesh files through assimp: every mesh of the file, triangulated, placed by its node's
// transform and merged into one illum::Mesh. Broken files give InputError, never a crash.
//
// Assimp logs nothing unless a DefaultLogger is created, which we never do, so loading is
// silent on stdout and stderr.

#include "illum/mesh_file.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>
#include <limits>
#include <string>
#include <system_error>
#include <vector>

#include "illum/error.h"

namespace illum {
namespace {

// assimp's matrices are row-major (a1..a4 is the first row); glm's are column-major.
glm::mat4 toGlm(const aiMatrix4x4& m) {
  glm::mat4 g;
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c) g[c][r] = m[r][c];
  return g;
}

bool isFinite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Accumulates the triangles of a scene into one mesh.
class Merger {
 public:
  explicit Merger(const aiScene& scene) : scene_(scene) {}

  void addNode(const aiNode* node, const glm::mat4& parent, int depth) {
    if (!node || depth > 1024) return;  // assimp builds trees; the limit only guards
    const glm::mat4 worldFromNode = parent * toGlm(node->mTransformation);
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      if (!node->mMeshes) break;
      const unsigned index = node->mMeshes[k];
      if (index < scene_.mNumMeshes && scene_.mMeshes)
        addMesh(scene_.mMeshes[index], worldFromNode);
    }
    for (unsigned k = 0; k < node->mNumChildren; ++k)
      if (node->mChildren) addNode(node->mChildren[k], worldFromNode, depth + 1);
  }

  void addMesh(const aiMesh* m, const glm::mat4& worldFromMesh) {
    if (!m || !m->mVertices || m->mNumVertices == 0 || !m->mFaces) return;
    if ((m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) return;

    const auto base = static_cast<std::uint64_t>(positions.size());
    std::vector<glm::uvec3> tris;
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3 || !face.mIndices) continue;  // points and lines are dropped
      const unsigned a = face.mIndices[0], b = face.mIndices[1], c = face.mIndices[2];
      if (a >= m->mNumVertices || b >= m->mNumVertices || c >= m->mNumVertices) continue;
      tris.emplace_back(a, b, c);
    }
    if (tris.empty()) return;
    if (base + m->mNumVertices > std::numeric_limits<std::uint32_t>::max()) {
      tooLarge = true;
      return;
    }

    const glm::mat3 linear(worldFromMesh);
    const float det = glm::determinant(linear);
    const bool normalsUsable = std::isfinite(det) && std::fabs(det) > 1e-30f;
    const glm::mat3 normalFromMesh =
        normalsUsable ? glm::transpose(glm::inverse(linear)) : glm::mat3(1.0f);
    const bool mirrored = det < 0.0f;  // a mirroring transform flips the winding

    for (unsigned i = 0; i < m->mNumVertices; ++i) {
      const aiVector3D& p = m->mVertices[i];
      const glm::vec3 q = glm::vec3(worldFromMesh * glm::vec4(p.x, p.y, p.z, 1.0f));
      if (!isFinite(q)) nonFinite = true;
      positions.push_back(q);
      glm::vec3 n(0.0f);
      bool ok = false;
      if (m->mNormals && normalsUsable) {
        const aiVector3D& a = m->mNormals[i];
        n = normalFromMesh * glm::vec3(a.x, a.y, a.z);
        const float len = glm::length(n);
        ok = std::isfinite(len) && len > 1e-20f;
        if (ok) n /= len;
      }
      normals.push_back(ok ? n : glm::vec3(0.0f));
      normalOk.push_back(ok);
      if (m->mTextureCoords[0]) {
        hasUvs = true;
        const aiVector3D& t = m->mTextureCoords[0][i];
        uvs.emplace_back(t.x, t.y);
      } else {
        uvs.emplace_back(0.0f, 0.0f);
      }
    }
    const auto offset = static_cast<std::uint32_t>(base);
    for (glm::uvec3 t : tris) {
      if (mirrored) std::swap(t.y, t.z);
      triangles.push_back(t + glm::uvec3(offset));
    }
  }

  // Area-weighted normals for the vertices whose file normal was missing or degenerate;
  // +Z where even that is degenerate (isolated or zero-area vertices).
  void repairNormals() {
    bool any = false;
    for (bool ok : normalOk) any = any || !ok;
    if (!any) return;
    std::vector<glm::vec3> sum(positions.size(), glm::vec3(0.0f));
    for (const glm::uvec3& t : triangles) {
      const glm::vec3 n =
          glm::cross(positions[t.y] - positions[t.x], positions[t.z] - positions[t.x]);
      if (!isFinite(n)) continue;
      for (int k = 0; k < 3; ++k) sum[t[k]] += n;
    }
    for (std::size_t i = 0; i < positions.size(); ++i) {
      if (normalOk[i]) continue;
      const float len = glm::length(sum[i]);
      normals[i] = std::isfinite(len) && len > 1e-30f ? sum[i] / len : glm::vec3(0.0f, 0.0f, 1.0f);
    }
  }

  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<glm::uvec3> triangles;
  std::vector<bool> normalOk;
  bool hasUvs = false;
  bool nonFinite = false;
  bool tooLarge = false;

 private:
  const aiScene& scene_;
};

// Whitespace-separated words of a text, '#' comments skipped (OFF); stops after `max`.
std::vector<std::string> words(const std::string& text, std::size_t max, bool hashComments) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < text.size() && out.size() < max) {
    const char c = text[i];
    if (hashComments && c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else {
      std::size_t j = i;
      while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) &&
             !(hashComments && text[j] == '#'))
        ++j;
      out.push_back(text.substr(i, j - i));
      i = j;
    }
  }
  return out;
}

// A decimal count; saturates at 2^64 - 1 for absurdly long ones.
bool toCount(const std::string& w, std::uint64_t& n) {
  if (w.empty() || w.find_first_not_of("0123456789") != std::string::npos) return false;
  n = 0;
  for (char c : w) {
    const auto d = static_cast<std::uint64_t>(c - '0');
    if (n > (~std::uint64_t(0) - d) / 10) {
      n = ~std::uint64_t(0);
      return true;
    }
    n = n * 10 + d;
  }
  return true;
}

// OFF and PLY headers declare element counts, and assimp allocates what they declare before
// reading: a 300-byte OFF file claiming 3·10^11 vertices takes minutes to fail. Reject
// headers that declare more elements than the file could hold, before assimp sees them.
void checkDeclaredCounts(const std::string& path, const std::string& head,
                         std::uintmax_t fileSize) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto tooMany = [&](std::uint64_t count, const std::string& what) {
    throw InputError(path + ": the header declares " + std::to_string(count) + " " + what +
                     ", more than the file's " + std::to_string(fileSize) + " bytes can hold");
  };
  if (ext == ".off") {
    const std::vector<std::string> w = words(head, 4, true);
    // [ST][C][N][4][n]OFF [BINARY], then "vertices faces edges"; nOFF and binary files
    // have other layouts and are left to assimp.
    if (w.size() < 3 || w[0].size() < 3 || w[0].compare(w[0].size() - 3, 3, "OFF") != 0) return;
    if (w[0].find_first_of("n4") != std::string::npos || w[1] == "BINARY") return;
    std::uint64_t nv = 0, nf = 0;
    if (!toCount(w[1], nv) || !toCount(w[2], nf)) return;
    // An ASCII vertex takes at least 6 bytes ("0 0 0\n"), a face at least 2 ("0\n").
    if (nv > fileSize / 5) tooMany(nv, "vertices");
    if (nf > fileSize / 2) tooMany(nf, "faces");
  } else if (ext == ".ply") {
    const std::size_t end = head.find("end_header");
    if (head.compare(0, 3, "ply") != 0 || end == std::string::npos) return;
    bool binary = false;
    // Each element's smallest size: 1 byte per property in binary files (a list may be
    // empty but has its count), 2 per property in ASCII files ("0 ").
    std::uint64_t minBytes = 0;
    std::uint64_t count = 0;
    int properties = 0;
    std::string name;
    const auto flush = [&]() {
      if (count == 0) return;
      const std::uint64_t per =
          static_cast<std::uint64_t>(std::max(properties, 1)) * (binary ? 1 : 2);
      if (count > fileSize / per) tooMany(count, "\"" + name + "\" elements");
      minBytes += count * per;
    };
    // Header lines: "format ascii 1.0", "element vertex 8", "property float x", "comment ...".
    std::size_t lineStart = 0;
    while (lineStart < end) {
      std::size_t lineEnd = head.find('\n', lineStart);
      if (lineEnd == std::string::npos || lineEnd > end) lineEnd = end;
      const std::vector<std::string> w =
          words(head.substr(lineStart, lineEnd - lineStart), 3, false);
      lineStart = lineEnd + 1;
      if (w.empty()) continue;
      if (w[0] == "format" && w.size() > 1) binary = w[1] != "ascii";
      if (w[0] == "element" && w.size() > 2) {
        flush();
        name = w[1];
        properties = 0;
        if (!toCount(w[2], count)) count = 0;
      }
      if (w[0] == "property") ++properties;
    }
    flush();
    if (minBytes > fileSize)
      throw InputError(path + ": the header declares elements needing at least " +
                       std::to_string(minBytes) + " bytes, more than the file's " +
                       std::to_string(fileSize));
  }
}

}  // namespace

Mesh loadMesh(const std::string& path) {
  // Say why a file cannot be read before assimp reports it in its own words.
  {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
      throw InputError(path + ": cannot read file: is a directory");
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw InputError(path + ": cannot read file: " + std::strerror(errno));
    std::string head(65536, '\0');
    head.resize(std::fread(head.data(), 1, head.size(), f));
    std::fclose(f);
    checkDeclaredCounts(path, head, std::filesystem::file_size(path, ec));
  }

  Assimp::Importer importer;
  // SortByPType moves points and lines into meshes of their own, which Merger skips.
  // (AI_CONFIG_PP_SBP_REMOVE would drop them too, but turns a file of lines only into the
  // vaguer error "No meshes remaining".)
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_GenSmoothNormals | aiProcess_SortByPType |
                         aiProcess_ValidateDataStructure;
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(path, flags);
  } catch (const std::exception& e) {
    throw InputError(path + ": cannot load mesh: " + e.what());
  } catch (...) {
    throw InputError(path + ": cannot load mesh: unknown error in the importer");
  }
  if (!scene) {
    std::string reason = importer.GetErrorString();
    if (reason.empty()) reason = "unknown error";
    // assimp's messages may span lines; keep ours to one.
    std::string oneLine;
    for (char c : reason) {
      if (c == '\n' || c == '\r' || c == '\t') c = ' ';
      if (c == ' ' && (oneLine.empty() || oneLine.back() == ' ')) continue;
      oneLine += c;
    }
    while (!oneLine.empty() && oneLine.back() == ' ') oneLine.pop_back();
    reason = oneLine.empty() ? "unknown error" : oneLine;
    throw InputError(path + ": " + reason);
  }

  Merger merger(*scene);
  if (scene->mRootNode) {
    merger.addNode(scene->mRootNode, glm::mat4(1.0f), 0);
  } else {
    for (unsigned k = 0; k < scene->mNumMeshes && scene->mMeshes; ++k)
      merger.addMesh(scene->mMeshes[k], glm::mat4(1.0f));
  }
  if (merger.tooLarge) throw InputError(path + ": too many vertices (more than 2^32)");
  if (merger.triangles.empty())
    throw InputError(path + ": no triangles in the file (points and lines are ignored)");
  if (merger.nonFinite)
    throw InputError(path + ": vertex coordinates are not finite (NaN or infinity)");
  merger.repairNormals();

  Mesh mesh;
  mesh.positions = std::move(merger.positions);
  mesh.normals = std::move(merger.normals);
  if (merger.hasUvs) mesh.uvs = std::move(merger.uvs);
  mesh.triangles = std::move(merger.triangles);
  mesh.validate(path);
  return mesh;
}

}  // namespace illum
