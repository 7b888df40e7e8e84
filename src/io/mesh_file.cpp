// Mesh files through assimp: every mesh of the file, triangulated, placed by its node's
// transform and merged into one illum::Mesh. Broken files give InputError, never a crash:
// the data is checked first (see "Checking the data" below), so that wrong data is refused
// with `file:line` instead of being clamped, dropped or misread.
//
// Assimp logs nothing unless a DefaultLogger is created, which we never do, so loading is
// silent on stdout and stderr.

#include "illum/io/mesh_file.h"

#include <assimp/BaseImporter.h>
#include <assimp/config.h>
#include <assimp/importerdesc.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <sys/stat.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cerrno>
#include <charconv>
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
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "illum/error.h"
#include "input_file.h"

// assimp checks its own invariants with ai_assert, which Debian's build keeps: a failed one
// prints a line and aborts the process (a PLY face of no vertex did so in its triangulation, a
// broken glTF 1.0 file in its importer). The checks below keep the known cases from assimp;
// for the others, this definition takes the place of assimp's own (libassimp calls it through
// its PLT, so a program's definition wins) and throws instead, which Importer::ReadFile
// catches and turns into its error string: a message, not an abort.
namespace Assimp {
__attribute__((visibility("default"))) void aiAssertViolation(const char* expression,
                                                              const char* file, int line) {
  std::string where = file ? file : "?";
  where = where.substr(where.find_last_of('/') + 1);
  throw illum::BackendError(std::string("assimp failed its internal check \"") +
                            (expression ? expression : "?") + "\" (" + where + ":" +
                            std::to_string(line) + ")");
}
}  // namespace Assimp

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
      if (!isFinite(q) && firstNonFinite < 0) {
        firstNonFinite = static_cast<std::int64_t>(positions.size());
        nonFiniteInFile = !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z);
      }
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
        if (!(std::isfinite(t.x) && std::isfinite(t.y)) && firstNonFiniteUv < 0)
          firstNonFiniteUv = static_cast<std::int64_t>(uvs.size());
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
  std::int64_t firstNonFinite = -1;  // the first vertex that is not finite once placed
  bool nonFiniteInFile = false;      // ... and whether it was already so in the file
  std::int64_t firstNonFiniteUv = -1;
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
void checkDeclaredCounts(const std::string& path, const std::string& ext, const std::string& head,
                         std::uintmax_t fileSize) {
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

// The first bytes of a file, where the headers are.
constexpr std::size_t kHeadBytes = 65536;

// --- Checking the data before assimp reads it -----------------------------------------------
//
// assimp reports bad data without a line number, or not at all: it clamps an OFF face index of
// 10^9 to the last vertex, reads "-5" as 0, skips an OBJ "v" of 2 numbers (shifting every later
// index), and a PLY face of 0 vertices aborts the process in its triangulation. So the text
// formats (OBJ, OFF, ASCII PLY, ASCII STL) are scanned first by the readers below, which follow
// assimp's reading of each format and refuse, with `file:line`, what it would get wrong:
// indices out of range, numbers that are not finite or beyond float range, counts that do not
// match the data. The binary formats (binary PLY and STL, glb) are checked against their
// headers and the file size the same way, with the element's number instead of a line.

// A word of the file as a message quotes it: at most 40 characters, anything unprintable as
// \xNN, so that the message stays one short line whatever the file holds.
std::string quoteWord(std::string_view w) {
  std::string out = "\"";
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (i == 40) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(w[i]);
    if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\') {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    }
  }
  return out + "\"";
}

// "1 vertex", "3 vertices".
std::string counted(std::uint64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

[[noreturn]] void failAt(const std::string& path, std::uint64_t line, const std::string& what) {
  throw InputError(path + ":" + std::to_string(line) + ": " + what);
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError(path + ": " + what);
}

// The lines of a text file, read in blocks: mesh files can be larger than we want to hold
// twice in memory while assimp reads them too. A line comes without its "\n" or "\r\n".
class LineReader {
 public:
  // `f` is positioned where reading starts, which is line `firstLine`.
  LineReader(std::FILE* f, const std::string& path, std::uint64_t firstLine = 1)
      : f_(f), path_(path), number_(firstLine - 1) {}

  // The next line; false at the end of the file. The view lasts until the next call.
  bool next(std::string_view& line) {
    std::size_t scanFrom = begin_;
    for (;;) {
      const char* data = buf_.data();
      const void* nl =
          end_ > scanFrom ? std::memchr(data + scanFrom, '\n', end_ - scanFrom) : nullptr;
      if (nl || eof_) {
        const std::size_t stop =
            nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - data) : end_;
        if (!nl && stop == begin_) return false;
        std::size_t length = stop - begin_;
        if (length > 0 && data[begin_ + length - 1] == '\r') --length;
        line = std::string_view(data + begin_, length);
        begin_ = nl ? stop + 1 : stop;
        ++number_;
        return true;
      }
      const std::size_t scanned = end_ - begin_;  // holds no '\n'
      eof_ = !fill();
      scanFrom = begin_ + scanned;
    }
  }

  // The number (1-based) of the line last returned.
  std::uint64_t number() const { return number_; }

 private:
  static constexpr std::size_t kBlock = 1 << 20;
  // A line this long is no mesh data; the limit bounds the buffer.
  static constexpr std::size_t kMaxLine = std::size_t(64) << 20;

  // Moves the unread part to the front and reads more after it; false at the end of the file.
  bool fill() {
    const std::size_t unread = end_ - begin_;
    if (begin_ > 0) std::memmove(buf_.data(), buf_.data() + begin_, unread);
    begin_ = 0;
    end_ = unread;
    if (buf_.size() - end_ < kBlock / 2) {
      if (unread >= kMaxLine) failAt(path_, number_ + 1, "a line longer than 64 MiB");
      buf_.resize(std::max(buf_.size() * 2, kBlock));
    }
    const std::size_t got = std::fread(buf_.data() + end_, 1, buf_.size() - end_, f_);
    if (got == 0 && std::ferror(f_))
      fail(path_, std::string("cannot read file: ") + std::strerror(errno));
    end_ += got;
    return got > 0;
  }

  std::FILE* f_;
  const std::string& path_;
  std::vector<char> buf_;
  std::size_t begin_ = 0, end_ = 0;
  bool eof_ = false;
  std::uint64_t number_;
};

// The bytes of a binary file after its header, read in blocks.
class ByteReader {
 public:
  explicit ByteReader(std::FILE* f) : f_(f), buf_(1 << 20) {}

  // The next n bytes (n <= 64); false when the file ends first.
  bool read(unsigned char* out, std::size_t n) {
    if (end_ - begin_ < n) {
      const std::size_t unread = end_ - begin_;
      std::memmove(buf_.data(), buf_.data() + begin_, unread);
      begin_ = 0;
      end_ = unread + std::fread(buf_.data() + unread, 1, buf_.size() - unread, f_);
      if (end_ < n) return false;
    }
    std::memcpy(out, buf_.data() + begin_, n);
    begin_ += n;
    return true;
  }

 private:
  std::FILE* f_;
  std::vector<unsigned char> buf_;
  std::size_t begin_ = 0, end_ = 0;
};

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Splits a line at blanks into `out`, stopping at a '#' when `comments` (OBJ, OFF).
void splitWords(std::string_view line, std::vector<std::string_view>& out, bool comments) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    if (isBlank(line[i])) {
      ++i;
      continue;
    }
    if (comments && line[i] == '#') break;
    std::size_t j = i;
    while (j < line.size() && !isBlank(line[j]) && !(comments && line[j] == '#')) ++j;
    out.push_back(line.substr(i, j - i));
    i = j;
  }
}

enum class Number { Ok, NotANumber, NotFinite, BeyondFloat };

// Whether a decimal number that std::from_chars found out of range is tiny rather than huge:
// assimp reads 1e-400 as 0, a valid coordinate, and 1e400 as infinity.
bool isTiny(const char* p, const char* end) {
  long long magnitude = 0;  // the decimal exponent of the first significant digit, plus one
  bool point = false, significant = false;
  for (; p < end && ((*p >= '0' && *p <= '9') || *p == '.'); ++p) {
    if (*p == '.') {
      point = true;
    } else if (!significant && *p == '0') {
      if (point) --magnitude;
    } else {
      significant = true;
      if (!point) ++magnitude;
    }
  }
  long long exponent = 0;
  if (p < end && (*p == 'e' || *p == 'E')) {
    ++p;
    const bool negative = p < end && *p == '-';
    if (p < end && (*p == '-' || *p == '+')) ++p;
    for (; p < end && *p >= '0' && *p <= '9' && exponent < 1000000; ++p)
      exponent = exponent * 10 + (*p - '0');
    if (negative) exponent = -exponent;
  }
  return magnitude + exponent <= 0;
}

// The number a word starts with, as assimp's fast_atof reads it ("3.1+e2" is 3.1: what follows
// the number is ignored). Ok only when it is finite and within float range, for assimp keeps
// it as a float: 1e39 would become infinity.
Number readReal(std::string_view w, double& v) {
  std::size_t i = 0;
  const bool negative = !w.empty() && w[0] == '-';
  if (!w.empty() && (w[0] == '-' || w[0] == '+')) ++i;
  const char* first = w.data() + i;
  const char* last = w.data() + w.size();
  double x = 0.0;
  const std::from_chars_result r = std::from_chars(first, last, x, std::chars_format::general);
  if (r.ec == std::errc::invalid_argument) return Number::NotANumber;
  if (r.ec == std::errc::result_out_of_range) {
    if (!isTiny(first, last)) return Number::BeyondFloat;
    x = 0.0;
  }
  v = negative ? -x : x;
  if (!std::isfinite(v)) return Number::NotFinite;  // "nan", "inf", "infinity"
  if (std::fabs(v) > static_cast<double>(std::numeric_limits<float>::max()))
    return Number::BeyondFloat;
  return Number::Ok;
}

// A number of the file, or a message naming it: `what` "nan" is not finite.
double realOrFail(const std::string& path, std::uint64_t line, std::string_view w,
                  const std::string& what) {
  double v = 0.0;
  switch (readReal(w, v)) {
    case Number::Ok:
      return v;
    case Number::NotANumber:
      failAt(path, line, what + " " + quoteWord(w) + " is not a number");
    case Number::NotFinite:
      failAt(path, line, what + " " + quoteWord(w) + " is not finite");
    case Number::BeyondFloat:
      failAt(path, line, what + " " + quoteWord(w) + " is beyond the float range (3.4e38)");
  }
  return v;
}

// A number that may be infinite or NaN, such as a normal's coordinate (a non-finite normal is
// replaced by a computed one), or a message naming it.
void numberOrFail(const std::string& path, std::uint64_t line, std::string_view w,
                  const std::string& what) {
  double v = 0.0;
  if (readReal(w, v) == Number::NotANumber)
    failAt(path, line, what + " " + quoteWord(w) + " is not a number");
}

// A whole word as an integer: an optional sign and digits. Saturates at ±2^62, beyond every
// count a file can hold. False when the word is something else.
bool readInteger(std::string_view w, long long& v) {
  std::size_t i = 0;
  const bool negative = !w.empty() && w[0] == '-';
  if (!w.empty() && (w[0] == '-' || w[0] == '+')) ++i;
  if (i == w.size()) return false;
  const long long kMax = 1LL << 62;
  long long x = 0;
  for (; i < w.size(); ++i) {
    if (w[i] < '0' || w[i] > '9') return false;
    x = x >= kMax / 10 ? kMax : x * 10 + (w[i] - '0');
  }
  v = negative ? -x : x;
  return true;
}

// --- OBJ ---------------------------------------------------------------------------------

// One kind of OBJ element (v, vt, vn) and the references to it. A positive index may refer to
// an element defined later (assimp resolves them at the end), so only the largest is kept and
// checked at the end; a negative one counts back from the elements defined so far.
struct ObjElements {
  ObjElements(const char* one, const char* many) : one(one), many(many) {}
  const char* one;
  const char* many;
  std::uint64_t count = 0;  // defined so far
  long long largest = 0;
  std::uint64_t largestLine = 0;
  std::string largestStatement;
  std::string badRelative;  // the message for the first negative index out of range
  std::uint64_t badRelativeLine = 0;

  void refer(const std::string& path, std::uint64_t line, long long index,
             const std::string& statement) {
    if (index == 0)
      failAt(path, line, statement + " refers to " + one + " 0 (OBJ numbers them from 1)");
    if (index > largest) {
      largest = index;
      largestLine = line;
      largestStatement = statement;
    } else if (index < 0 && static_cast<unsigned long long>(-index) > count &&
               badRelativeLine == 0) {
      badRelativeLine = line;
      badRelative = statement + " refers to " + one + " " + std::to_string(index) + ", but " +
                    (count == 0 ? std::string("none comes") : counted(count, one, many) + " come") +
                    " before it";
    }
  }

  // assimp ignores the uv and normal indices of a file that has no vt or vn at all.
  void finish(const std::string& path, bool evenIfNone) const {
    if (count == 0 && !evenIfNone) return;
    if (badRelativeLine) failAt(path, badRelativeLine, badRelative);
    if (static_cast<unsigned long long>(largest) > count)
      failAt(path, largestLine,
             largestStatement + " refers to " + one + " " + std::to_string(largest) +
                 ", but the file has " + counted(count, one, many));
  }
};

// "v x y z", "v x y z w" or "v x y z r g b"; assimp skips any other count, which shifts
// every later index.
void checkObjVertex(const std::string& path, std::uint64_t line,
                    const std::vector<std::string_view>& w) {
  const std::size_t n = w.size() - 1;
  if (n != 3 && n != 4 && n != 6)
    failAt(path, line,
           "a vertex has 3 coordinates (4 with w, 6 with a colour), got " + std::to_string(n));
  double c[6];
  for (std::size_t k = 0; k < n; ++k)
    c[k] = realOrFail(path, line, w[k + 1],
                      k < 3    ? "vertex coordinate"
                      : n == 4 ? "vertex w"
                               : "vertex colour");
  if (n == 4) {
    if (c[3] == 0.0) failAt(path, line, "a vertex has w = 0");
    for (int k = 0; k < 3; ++k)
      if (std::fabs(c[k] / c[3]) > static_cast<double>(std::numeric_limits<float>::max()))
        failAt(path, line,
               "vertex coordinate " + quoteWord(w[k + 1]) + " divided by w " + quoteWord(w[4]) +
                   " is beyond the float range (3.4e38)");
  }
}

// "vt u v [w]" or "vn x y z"; a normal's numbers may be non-finite (`finite` false).
void checkObjNumbers(const std::string& path, std::uint64_t line,
                     const std::vector<std::string_view>& w, std::size_t least, std::size_t most,
                     const char* what, bool finite) {
  const std::size_t n = w.size() - 1;
  if (n < least || n > most)
    failAt(path, line,
           std::string("a ") + what + " has " +
               (least == most ? std::to_string(least)
                              : std::to_string(least) + " or " + std::to_string(most)) +
               " numbers, got " + std::to_string(n));
  for (std::size_t k = 1; k <= n; ++k) {
    if (finite)
      realOrFail(path, line, w[k], what);
    else
      numberOrFail(path, line, w[k], what);
  }
}

// "f v/vt/vn ..." (and l, p): each reference is v, v/vt, v//vn or v/vt/vn. As assimp does, the
// second number is a normal when the file has normals but no uvs so far, and the statement's
// first word is skipped whatever it is (it starts with f, l or p).
void checkObjReferences(const std::string& path, std::uint64_t line,
                        const std::vector<std::string_view>& w, ObjElements (&kinds)[3]) {
  const char kind0 = w[0][0];
  const std::string statement = kind0 == 'l' ? "a line" : kind0 == 'p' ? "a point" : "a face";
  // assimp fails on these later, in words of its data structures.
  const std::size_t n = w.size() - 1;
  if (kind0 == 'f' && (n == 1 || n == 2))
    failAt(path, line,
           "a face of " + counted(n, "vertex", "vertices") + " (a face needs 3 or more)");
  if (kind0 == 'l' && n == 1) failAt(path, line, "a line of 1 vertex (a line needs 2 or more)");
  for (std::size_t k = 1; k < w.size(); ++k) {
    std::size_t start = 0;
    for (int part = 0;; ++part) {
      const std::size_t slash = w[k].find('/', start);
      const std::string_view p =
          w[k].substr(start, slash == std::string_view::npos ? slash : slash - start);
      if (!p.empty()) {
        if (part > 2)
          failAt(path, line,
                 quoteWord(w[k]) + " is not a vertex reference (v, v/vt, v//vn or v/vt/vn)");
        long long index = 0;
        if (!readInteger(p, index))
          failAt(path, line, statement + " has " + quoteWord(p) + " where an index was expected");
        const int kind = part == 1 && kinds[1].count == 0 && kinds[2].count > 0 ? 2 : part;
        kinds[kind].refer(path, line, index, statement);
      }
      if (slash == std::string_view::npos) break;
      start = slash + 1;
    }
  }
}

// OBJ, line by line as assimp reads it: a statement is known by the line's first character
// (an indented line is skipped), a '\' at the end of a line continues it, and "cstype" ...
// "end" (free-form geometry) is skipped.
void checkObj(const std::string& path, std::FILE* f) {
  LineReader lines(f, path);
  ObjElements kinds[3] = {
      {"vertex", "vertices"}, {"texture coordinate", "texture coordinates"}, {"normal", "normals"}};
  std::vector<std::string_view> w;
  std::string joined;
  bool freeform = false;
  std::string_view line;
  while (lines.next(line)) {
    const std::uint64_t at = lines.number();
    if (at == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
    if (!line.empty() && line.back() == '\\') {
      joined.assign(line.data(), line.size() - 1);
      std::string_view more;
      while (lines.next(more)) {
        joined.append(more.data(), more.size());
        if (joined.empty() || joined.back() != '\\') break;
        joined.pop_back();
      }
      line = joined;
    }
    if (line.empty()) continue;
    const char c = line[0];
    if (freeform) {
      splitWords(line, w, true);
      freeform = w.empty() || w[0] != "end";
      continue;
    }
    if (c != 'v' && c != 'f' && c != 'l' && c != 'p' && c != 'c') continue;
    splitWords(line, w, true);
    if (w.empty()) continue;
    if (c == 'c') {
      freeform = w[0] == "cstype";
    } else if (c != 'v') {
      checkObjReferences(path, at, w, kinds);
    } else if (w[0] == "v") {
      checkObjVertex(path, at, w);
      ++kinds[0].count;
    } else if (w[0] == "vt") {
      checkObjNumbers(path, at, w, 2, 3, "texture coordinate", true);
      ++kinds[1].count;
    } else if (w[0] == "vn") {
      checkObjNumbers(path, at, w, 3, 3, "normal", false);
      ++kinds[2].count;
    }
  }
  kinds[0].finish(path, true);
  kinds[1].finish(path, false);
  kinds[2].finish(path, false);
}

// --- OFF ---------------------------------------------------------------------------------

// assimp reads OFF data lines into a buffer of 4096 characters; a longer line is cut.
constexpr std::size_t kOffMaxLine = 4095;

// The header's words, across lines, comments skipped.
class OffHeader {
 public:
  explicit OffHeader(LineReader& lines) : lines_(lines) {}
  bool next(std::string& word) {
    while (next_ == words_.size()) {
      std::string_view line;
      if (!lines_.next(line)) return false;
      if (lines_.number() == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
      splitWords(line, words_, true);
      next_ = 0;
    }
    word.assign(words_[next_].data(), words_[next_].size());
    ++next_;
    return true;
  }
  // The words left on the current line.
  bool lineDone() const { return next_ == words_.size(); }
  std::string_view rest() const { return words_[next_]; }

 private:
  LineReader& lines_;
  std::vector<std::string_view> words_;
  std::size_t next_ = 0;
};

// The next data line of an OFF file: assimp skips empty lines but reads every other one,
// a comment line or a blank one included, as data.
bool offDataLine(const std::string& path, LineReader& lines, std::string_view& line,
                 const char* listName) {
  do {
    if (!lines.next(line)) return false;
  } while (line.empty());
  if (line.size() > kOffMaxLine)
    failAt(path, lines.number(),
           "a line longer than " + std::to_string(kOffMaxLine) + " characters");
  std::size_t i = 0;
  while (i < line.size() && isBlank(line[i])) ++i;
  if (i < line.size() && line[i] == '#')
    failAt(path, lines.number(),
           std::string("a comment line among the ") + listName +
               " (comments are read only in the header)");
  return true;
}

// A count of the OFF header.
std::uint64_t offCount(const std::string& path, std::uint64_t line, const std::string& w,
                       const char* what) {
  long long n = 0;
  if (!readInteger(w, n) || n < 0)
    failAt(path, line,
           std::string("the ") + what + " count must be a whole number, got " + quoteWord(w));
  if (n > 0xffffffffLL)
    failAt(path, line, std::string("the ") + what + " count " + w + " is more than 2^32 - 1");
  return static_cast<std::uint64_t>(n);
}

// OFF as assimp reads it: the header [ST][C][N][4][n]OFF (or none), the dimension for nOFF,
// the counts of vertices, faces and edges; then one vertex a line, one face a line.
void checkOff(const std::string& path, std::FILE* f) {
  LineReader lines(f, path);
  OffHeader header(lines);
  std::string w;
  if (!header.next(w)) return;  // empty: assimp says so
  bool uv = false, colour = false, normal = false, homogeneous = false, nDim = false;
  std::size_t i = 0;
  const auto flag = [&](const char* letters, bool& set) {
    const std::size_t n = std::strlen(letters);
    if (w.compare(i, n, letters) != 0) return;
    set = true;
    i += n;
  };
  flag("ST", uv);
  flag("C", colour);
  flag("N", normal);
  flag("4", homogeneous);
  flag("n", nDim);
  long long first = 0;
  const bool named = w.compare(i, std::string::npos, "OFF") == 0;
  if (!named && !readInteger(w, first))
    failAt(path, lines.number(),
           "expected the header OFF (or COFF, NOFF, STOFF, 4OFF, nOFF) or the vertex count, got " +
               quoteWord(w));
  long long dimensions = 3;
  if (named) {
    if (!header.lineDone() && header.rest() == "BINARY") return;  // binary OFF: not read by assimp
    if (nDim) {
      if (!header.next(w) || !readInteger(w, dimensions) || dimensions < 1 || dimensions > 3)
        failAt(path, lines.number(),
               "the dimension of an nOFF file must be 1, 2 or 3, got " + quoteWord(w));
    }
    if (!header.next(w)) failAt(path, lines.number(), "the file ends before the vertex count");
  } else {
    uv = colour = normal = homogeneous = false;  // a header-less file (assimp's reading)
  }
  const std::uint64_t nv = offCount(path, lines.number(), w, "vertex");
  if (!header.next(w)) failAt(path, lines.number(), "the file ends before the face count");
  const std::uint64_t nf = offCount(path, lines.number(), w, "face");
  if (!header.next(w)) failAt(path, lines.number(), "the file ends before the edge count");
  offCount(path, lines.number(), w, "edge");
  const std::uint64_t countsLine = lines.number();
  // assimp reads data lines from the one after the counts: anything after them on their line
  // (as when the edge count is missing) would shift every vertex.
  if (!header.lineDone())
    failAt(path, countsLine,
           "expected the end of the line after the counts (vertices faces edges), got " +
               quoteWord(header.rest()));
  if (nv == 0) failAt(path, countsLine, "the header declares no vertices");
  if (nf == 0) failAt(path, countsLine, "the header declares no faces");

  const std::size_t need = static_cast<std::size_t>(dimensions) + (homogeneous ? 1 : 0) +
                           (normal ? 3 : 0) + (colour ? 1 : 0) + (uv ? 2 : 0);
  std::vector<std::string_view> words;
  std::string_view line;
  for (std::uint64_t v = 0; v < nv; ++v) {
    if (!offDataLine(path, lines, line, "vertices"))
      failAt(path, lines.number(),
             "the file ends after " + std::to_string(v) + " of the " +
                 counted(nv, "vertex", "vertices") + " its header declares (line " +
                 std::to_string(countsLine) + ")");
    splitWords(line, words, true);
    if (words.size() < need)
      failAt(path, lines.number(),
             "a vertex has " + std::to_string(words.size()) + " numbers, the header asks for " +
                 std::to_string(need));
    // The coordinates (and w) must be finite; normals, colours and uvs only numbers (a
    // non-finite normal is replaced, a non-finite uv refused after loading).
    const std::size_t coordinates = static_cast<std::size_t>(dimensions) + (homogeneous ? 1 : 0);
    double c[4] = {0, 0, 0, 1};
    for (std::size_t k = 0; k < need; ++k) {
      if (k < coordinates)
        c[k] = realOrFail(path, lines.number(), words[k], "vertex coordinate");
      else
        numberOrFail(path, lines.number(), words[k], "vertex value");
    }
    if (homogeneous) {
      const double wv = c[dimensions];
      if (wv == 0.0) failAt(path, lines.number(), "a vertex has w = 0");
      for (long long k = 0; k < dimensions; ++k)
        if (std::fabs(c[k] / wv) > static_cast<double>(std::numeric_limits<float>::max()))
          failAt(path, lines.number(),
                 "vertex coordinate " + quoteWord(words[k]) +
                     " divided by w is beyond the float range (3.4e38)");
    }
  }
  for (std::uint64_t face = 0; face < nf; ++face) {
    if (!offDataLine(path, lines, line, "faces"))
      failAt(path, lines.number(),
             "the file ends after " + std::to_string(face) + " of the " +
                 counted(nf, "face", "faces") + " its header declares (line " +
                 std::to_string(countsLine) + ")");
    const std::uint64_t at = lines.number();
    splitWords(line, words, true);
    long long n = 0;
    if (words.empty() || !readInteger(words[0], n) || n < 1)
      failAt(path, at,
             "a face must start with its number of vertices (1 to 9), got " +
                 (words.empty() ? std::string("nothing") : quoteWord(words[0])));
    if (n > 9)  // assimp's OFF reader drops them
      failAt(path, at, "a face of " + std::to_string(n) + " vertices: at most 9 are supported");
    if (words.size() < static_cast<std::size_t>(n) + 1)
      failAt(path, at,
             "a face of " + std::to_string(n) + " vertices lists " +
                 std::to_string(words.size() - 1) + (words.size() == 2 ? " index" : " indices"));
    for (long long k = 1; k <= n; ++k) {
      long long index = 0;
      if (!readInteger(words[k], index))
        failAt(path, at, "face index " + quoteWord(words[k]) + " is not an integer");
      if (index < 0) failAt(path, at, "face index " + std::to_string(index) + " is negative");
      if (static_cast<std::uint64_t>(index) >= nv)
        failAt(path, at,
               "face index " + std::to_string(index) + " is out of range: the file has " +
                   counted(nv, "vertex", "vertices") + " (0 to " + std::to_string(nv - 1) + ")");
    }
  }
}

// --- PLY ---------------------------------------------------------------------------------

enum class PlyFormat { Ascii, LittleEndian, BigEndian };

struct PlyProperty {
  std::string name;
  bool list = false;
  int countType = 0;  // the size in bytes of a list's count
  int type = 0;       // the size in bytes of the value (of each list item)
  bool isFloat = false, isSigned = false, countSigned = false;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  std::size_t dataOffset = 0;  // the first byte after "end_header\n"
  std::uint64_t lines = 0;     // the header's lines
};

// A PLY type name: its size, whether it is a float, whether it is signed; false if unknown.
bool plyType(const std::string& name, int& size, bool& isFloat, bool& isSigned) {
  static const struct {
    const char* name;
    int size;
    bool isFloat, isSigned;
  } kTypes[] = {
      {"char", 1, false, true},    {"int8", 1, false, true},    {"uchar", 1, false, false},
      {"uint8", 1, false, false},  {"short", 2, false, true},   {"int16", 2, false, true},
      {"ushort", 2, false, false}, {"uint16", 2, false, false}, {"int", 4, false, true},
      {"int32", 4, false, true},   {"uint", 4, false, false},   {"uint32", 4, false, false},
      {"float", 4, true, true},    {"float32", 4, true, true},  {"double", 8, true, true},
      {"float64", 8, true, true}};
  for (const auto& t : kTypes)
    if (name == t.name) {
      size = t.size;
      isFloat = t.isFloat;
      isSigned = t.isSigned;
      return true;
    }
  return false;
}

// Reads the header from the first bytes of the file into `h`. Returns what is wrong with it,
// "" when nothing is; `line` is then the header line at fault (0 for the whole header).
// assimp crashes on some broken headers (one without "end_header", for one), so a PLY header
// that this reading does not understand is refused, not left to assimp.
std::string parsePlyHeader(const std::string& head, PlyHeader& h, std::uint64_t& line) {
  std::size_t pos = 0;
  std::vector<std::string_view> w;
  const auto type = [](std::string_view name, int& size, bool& isFloat, bool& isSigned) {
    return plyType(std::string(name), size, isFloat, isSigned);
  };
  // assimp takes any file starting with these 3 letters, in any case ("pLy"), for PLY.
  const auto lower = [&head](std::size_t i) {
    return i < head.size() ? static_cast<char>(std::tolower(static_cast<unsigned char>(head[i])))
                           : '\0';
  };
  if (lower(0) != 'p' || lower(1) != 'l' || lower(2) != 'y') return "not a PLY file";
  for (;;) {
    const std::size_t nl = head.find('\n', pos);
    if (nl == std::string::npos) {
      line = 0;
      return head.size() == kHeadBytes ? "the PLY header is longer than 64 KiB"
                                       : "the PLY header has no \"end_header\" line";
    }
    const std::string_view text(head.data() + pos, nl - pos);
    pos = nl + 1;
    line = ++h.lines;
    splitWords(text, w, false);
    if (h.lines == 1) {
      if (w.size() != 1 || w[0].size() != 3)
        return "the first line must be \"ply\", got " + quoteWord(text);
      continue;
    }
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") break;
    if (w[0] == "format") {
      if (w.size() >= 2 && w[1] == "ascii") {
        h.format = PlyFormat::Ascii;
      } else if (w.size() >= 2 && w[1] == "binary_little_endian") {
        h.format = PlyFormat::LittleEndian;
      } else if (w.size() >= 2 && w[1] == "binary_big_endian") {
        h.format = PlyFormat::BigEndian;
      } else {
        return "unknown format " + quoteWord(text) +
               " (ascii, binary_little_endian or binary_big_endian)";
      }
    } else if (w[0] == "element") {
      long long n = 0;
      if (w.size() != 3 || !readInteger(w[2], n) || n < 0)
        return "expected \"element NAME COUNT\", got " + quoteWord(text);
      PlyElement e;
      e.name = std::string(w[1]);
      e.count = static_cast<std::uint64_t>(n);
      h.elements.push_back(std::move(e));
    } else if (w[0] == "property") {
      if (h.elements.empty()) return "a property before any element";
      PlyProperty p;
      bool countFloat = false;
      if (w.size() == 5 && w[1] == "list") {
        p.list = true;
        if (!type(w[2], p.countType, countFloat, p.countSigned) || countFloat)
          return "unknown list count type " + quoteWord(w[2]);
        if (!type(w[3], p.type, p.isFloat, p.isSigned)) return "unknown type " + quoteWord(w[3]);
        p.name = std::string(w[4]);
      } else if (w.size() == 3) {
        if (!type(w[1], p.type, p.isFloat, p.isSigned)) return "unknown type " + quoteWord(w[1]);
        p.name = std::string(w[2]);
      } else {
        return "expected \"property TYPE NAME\" or \"property list COUNT_TYPE TYPE NAME\", got " +
               quoteWord(text);
      }
      h.elements.back().properties.push_back(std::move(p));
    }  // assimp skips other lines, such as a comment without "comment"
  }
  h.dataOffset = pos;
  return "";
}

// What the check does with an element and its properties.
struct PlyRole {
  bool vertex = false;     // "vertex": its x, y and z must be finite
  bool face = false;       // "face" or "tristrips": its vertex list must be in range
  bool strips = false;     // "tristrips": -1 separates strips
  int indexProperty = -1;  // the "vertex_indices" (or "vertex_index") list
};

PlyRole plyRole(const PlyElement& e) {
  PlyRole r;
  r.vertex = e.name == "vertex";
  r.strips = e.name == "tristrips";
  r.face = e.name == "face" || r.strips;
  for (std::size_t k = 0; k < e.properties.size(); ++k)
    if (e.properties[k].list &&
        (e.properties[k].name == "vertex_indices" || e.properties[k].name == "vertex_index"))
      r.indexProperty = static_cast<int>(k);
  return r;
}

// x, y and z must be finite; normals (nx, ny, nz) may not be, they are replaced, and uvs are
// checked after loading.
bool isCoordinate(const std::string& name) { return name == "x" || name == "y" || name == "z"; }

// What is wrong with a value of an element, or "" (the caller says where).
std::string plyValueProblem(const PlyRole& role, const PlyProperty& p, double v) {
  if (!role.vertex || !p.isFloat || !isCoordinate(p.name)) return "";
  if (!std::isfinite(v)) return "has a non-finite \"" + p.name + "\"";
  if (std::fabs(v) > static_cast<double>(std::numeric_limits<float>::max()))
    return "has \"" + p.name + "\" beyond the float range (3.4e38)";
  return "";
}

// What is wrong with the length of list property k, or "".
std::string plyLengthProblem(const PlyRole& role, int k, long long n) {
  if (n < 0) return "has a list of " + std::to_string(n) + " values";
  // A face of no vertex aborts assimp's triangulation.
  if (role.face && k == role.indexProperty && n == 0) return "has no vertices";
  return "";
}

// What is wrong with a vertex index of a face, or "".
std::string plyIndexProblem(const PlyRole& role, long long i, std::uint64_t vertices) {
  if ((role.strips && i == -1) || (i >= 0 && static_cast<std::uint64_t>(i) < vertices)) return "";
  return "refers to vertex " + std::to_string(i) + ", but the file has " +
         counted(vertices, "vertex", "vertices") +
         (vertices ? " (0 to " + std::to_string(vertices - 1) + ")" : std::string());
}

// A binary value as an index: NaN and huge floats become an index out of every range.
long long plyIndex(double v) {
  const double kMax = std::ldexp(1.0, 62);
  if (!(v > -kMax)) return -(1LL << 62);
  if (!(v < kMax)) return 1LL << 62;
  return static_cast<long long>(v);
}

std::uint64_t plyVertexCount(const PlyHeader& h) {
  for (const PlyElement& e : h.elements)
    if (e.name == "vertex") return e.count;
  return 0;
}

// ASCII PLY as assimp reads it: one element a line. It misreads an element split over lines
// or an empty line (two of them, or one in a CRLF file, abort it), so a line must hold exactly
// the element's values.
void checkAsciiPly(const std::string& path, std::FILE* f, const PlyHeader& h) {
  if (std::fseek(f, static_cast<long>(h.dataOffset), SEEK_SET) != 0) return;
  LineReader lines(f, path, h.lines + 1);
  const std::uint64_t vertices = plyVertexCount(h);
  std::vector<std::string_view> w;
  std::string_view line;
  for (const PlyElement& e : h.elements) {
    const PlyRole role = plyRole(e);
    for (std::uint64_t n = 0; n < e.count; ++n) {
      if (!lines.next(line))
        failAt(path, lines.number(),
               "the file ends after " + std::to_string(n) + " of the " + std::to_string(e.count) +
                   " \"" + e.name + "\" elements its header declares");
      if (line.empty())
        failAt(path, lines.number(),
               "an empty line where " + e.name + " " + std::to_string(n) +
                   " was expected (one element a line)");
      splitWords(line, w, false);
      const auto problem = [&](const std::string& what) {
        failAt(path, lines.number(), e.name + " " + std::to_string(n) + " " + what);
      };
      std::size_t next = 0;
      const auto word = [&](const std::string& what) {
        if (next == w.size())
          problem("ends before its " + what + " (the line holds " +
                  counted(w.size(), "value", "values") + ")");
        return w[next++];
      };
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const PlyProperty& p = e.properties[k];
        const std::string name = "\"" + p.name + "\"";
        if (!p.list) {
          const std::string_view x = word(name);
          double v = 0.0;
          const Number r = readReal(x, v);
          if (r == Number::NotANumber)
            problem("has " + name + " = " + quoteWord(x) + ", not a number");
          if (r != Number::Ok && role.vertex && p.isFloat && isCoordinate(p.name))
            problem("has " + name + " = " + quoteWord(x) +
                    (r == Number::NotFinite ? ", which is not finite"
                                            : ", beyond the float range (3.4e38)"));
          continue;
        }
        long long length = 0;
        const std::string_view x = word("list " + name);
        if (!readInteger(x, length))
          problem("has " + quoteWord(x) + " as the length of list " + name);
        const std::string lengthProblem = plyLengthProblem(role, static_cast<int>(k), length);
        if (!lengthProblem.empty()) problem(lengthProblem);
        const bool indices = role.face && static_cast<int>(k) == role.indexProperty;
        for (long long j = 0; j < length; ++j) {
          const std::string_view item = word(std::to_string(length) + " values of " + name);
          if (!indices) continue;
          long long i = 0;
          if (!readInteger(item, i))
            problem("has vertex index " + quoteWord(item) + ", not an integer");
          const std::string indexProblem = plyIndexProblem(role, i, vertices);
          if (!indexProblem.empty()) problem(indexProblem);
        }
      }
      if (next != w.size())
        problem("has " + counted(w.size(), "value", "values") +
                " on its line, but the header declares " + std::to_string(next));
    }
  }
}

// One binary value of `size` bytes as a double.
double plyBinaryValue(const unsigned char* b, int size, bool isFloat, bool isSigned,
                      bool bigEndian) {
  std::uint64_t u = 0;
  for (int k = 0; k < size; ++k) u |= std::uint64_t(b[bigEndian ? size - 1 - k : k]) << (8 * k);
  if (isFloat && size == 4) {
    const auto u32 = static_cast<std::uint32_t>(u);
    float x;
    std::memcpy(&x, &u32, 4);
    return x;
  }
  if (isFloat) {
    double x;
    std::memcpy(&x, &u, 8);
    return x;
  }
  if (isSigned && (u >> (8 * size - 1)) & 1)
    return static_cast<double>(u) - std::ldexp(1.0, 8 * size);
  return static_cast<double>(u);
}

void checkBinaryPly(const std::string& path, std::FILE* f, const PlyHeader& h) {
  if (std::fseek(f, static_cast<long>(h.dataOffset), SEEK_SET) != 0) return;
  ByteReader bytes(f);
  const std::uint64_t vertices = plyVertexCount(h);
  const bool big = h.format == PlyFormat::BigEndian;
  unsigned char b[8];
  for (const PlyElement& e : h.elements) {
    const PlyRole role = plyRole(e);
    for (std::uint64_t n = 0; n < e.count; ++n) {
      const auto problem = [&](const std::string& what) {
        fail(path, e.name + " " + std::to_string(n) + " " + what);
      };
      const auto read = [&](int size) {
        if (!bytes.read(b, static_cast<std::size_t>(size)))
          fail(path, "the file ends in " + e.name + " " + std::to_string(n) + " of the " +
                         std::to_string(e.count) + " its header declares");
      };
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const PlyProperty& p = e.properties[k];
        if (!p.list) {
          read(p.type);
          const std::string valueProblem =
              plyValueProblem(role, p, plyBinaryValue(b, p.type, p.isFloat, p.isSigned, big));
          if (!valueProblem.empty()) problem(valueProblem);
          continue;
        }
        read(p.countType);
        const long long length =
            plyIndex(plyBinaryValue(b, p.countType, false, p.countSigned, big));
        const std::string lengthProblem = plyLengthProblem(role, static_cast<int>(k), length);
        if (!lengthProblem.empty()) problem(lengthProblem);
        const bool indices = role.face && static_cast<int>(k) == role.indexProperty;
        for (long long j = 0; j < length; ++j) {
          read(p.type);
          if (!indices) continue;
          const std::string indexProblem = plyIndexProblem(
              role, plyIndex(plyBinaryValue(b, p.type, p.isFloat, p.isSigned, big)), vertices);
          if (!indexProblem.empty()) problem(indexProblem);
        }
      }
    }
  }
}

void checkPly(const std::string& path, std::FILE* f, const std::string& head) {
  PlyHeader h;
  std::uint64_t line = 0;
  const std::string problem = parsePlyHeader(head, h, line);
  // Never left to assimp: it hangs or crashes on headers it half understands.
  if (problem == "not a PLY file")
    fail(path, "not a PLY file (it must begin with the line \"ply\")");
  if (!problem.empty()) {
    if (line) failAt(path, line, problem);
    fail(path, problem);
  }
  if (h.format == PlyFormat::Ascii)
    checkAsciiPly(path, f, h);
  else
    checkBinaryPly(path, f, h);
}

// --- STL ---------------------------------------------------------------------------------

std::uint32_t littleEndian32(const unsigned char* b) {
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

// 80 bytes of header, the triangle count, then 50 bytes a triangle: a normal, 3 vertices and
// 2 bytes of attributes.
void checkBinaryStl(const std::string& path, std::FILE* f, std::uint32_t triangles) {
  if (std::fseek(f, 84, SEEK_SET) != 0) return;
  ByteReader bytes(f);
  unsigned char t[50];
  for (std::uint32_t n = 0; n < triangles && bytes.read(t, 50); ++n)
    for (int k = 3; k < 12; ++k) {
      float x;
      const std::uint32_t u = littleEndian32(t + 4 * k);
      std::memcpy(&x, &u, 4);
      if (!std::isfinite(x))
        fail(path, "triangle " + std::to_string(n) + " has a non-finite vertex coordinate");
    }
}

// solid / facet normal / outer loop / vertex x y z (3 times) / endloop / endfacet / endsolid.
void checkAsciiStl(const std::string& path, std::FILE* f) {
  LineReader lines(f, path);
  std::vector<std::string_view> w;
  std::string_view line;
  int vertices = 0;
  while (lines.next(line)) {
    splitWords(line, w, false);
    if (w.empty()) continue;
    const std::uint64_t at = lines.number();
    if (w[0] == "facet") {
      vertices = 0;
    } else if (w[0] == "vertex") {
      if (w.size() != 4)
        failAt(path, at, "a vertex has 3 coordinates, got " + std::to_string(w.size() - 1));
      for (int k = 1; k <= 3; ++k) realOrFail(path, at, w[k], "vertex coordinate");
      if (++vertices > 3) failAt(path, at, "a facet has more than 3 vertices");
    } else if (w[0] == "endfacet") {
      if (vertices != 3)
        failAt(path, at, "a facet has " + counted(vertices, "vertex", "vertices") + ", not 3");
    }
  }
}

// As assimp decides: binary when the size is what the triangle count says, ASCII when the file
// starts with "solid"; neither is an error, which assimp words less clearly.
void checkStl(const std::string& path, std::FILE* f, const std::string& head, std::uint64_t size) {
  std::uint32_t triangles = 0;
  if (head.size() >= 84) {
    triangles = littleEndian32(reinterpret_cast<const unsigned char*>(head.data()) + 80);
    if (84 + 50 * std::uint64_t(triangles) == size) return checkBinaryStl(path, f, triangles);
  }
  const std::size_t start = head.find_first_not_of(" \t\r\n\v\f");
  if (start != std::string::npos && head.compare(start, 5, "solid") == 0)
    return checkAsciiStl(path, f);
  if (head.size() >= 84)
    fail(path, "a binary STL header declares " + counted(triangles, "triangle", "triangles") +
                   " (" + std::to_string(84 + 50 * std::uint64_t(triangles)) +
                   " bytes), but the file has " + std::to_string(size) + " bytes");
}

// --- glb ---------------------------------------------------------------------------------

// The 12-byte header (magic, version, length) and, in glTF 2.0, the chunks (length, type,
// data) must fit in the file.
void checkGlb(const std::string& path, std::FILE* f, const std::string& head, std::uint64_t size) {
  if (head.size() < 12 || head.compare(0, 4, "glTF") != 0) return;
  const auto* b = reinterpret_cast<const unsigned char*>(head.data());
  const std::uint32_t version = littleEndian32(b + 4), length = littleEndian32(b + 8);
  if (length > size)
    fail(path, "the glb header declares " + std::to_string(length) + " bytes, but the file has " +
                   std::to_string(size));
  if (version != 2) return;
  std::uint64_t offset = 12;
  for (int chunk = 0; offset + 8 <= length; ++chunk) {
    unsigned char c[8];
    if (std::fseek(f, static_cast<long>(offset), SEEK_SET) != 0 || std::fread(c, 1, 8, f) != 8)
      return;
    const std::uint32_t chunkLength = littleEndian32(c);
    if (offset + 8 + chunkLength > length)
      fail(path, "glb chunk " + std::to_string(chunk) + " declares " + std::to_string(chunkLength) +
                     " bytes, beyond the end of the file (" + std::to_string(length) + " bytes)");
    offset += 8 + std::uint64_t(chunkLength);
  }
}

// The file's extension in lower case, with its dot (".obj"), or "".
std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// For the formats the checks know by their extension (.obj, .off, .ply, .stl, .gltf, .glb),
// keeps, of the importer's readers, only those that claim it. Otherwise assimp hands a file
// that its reader refuses to any other reader that recognises something in it, past the
// checks: a .glb file holding PLY text went to the PLY reader, which loops forever on it.
// False, all readers kept, for other extensions (several readers claim .xml, for one) and
// files without one: assimp then guesses the format from the content, and so do the checks.
bool keepReadersFor(Assimp::Importer& importer, const std::string& ext) {
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl" && ext != ".gltf" &&
      ext != ".glb")
    return false;
  std::vector<Assimp::BaseImporter*> others;
  for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
    const aiImporterDesc* desc = importer.GetImporterInfo(i);
    std::vector<std::string_view> claimed;
    if (desc && desc->mFileExtensions) splitWords(desc->mFileExtensions, claimed, false);
    bool claims = false;
    for (std::string_view c : claimed) {
      std::string lower(c);
      for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      claims = claims || lower == ext.substr(1);
    }
    if (!claims) others.push_back(importer.GetImporter(i));
  }
  if (others.size() == importer.GetImporterCount()) return false;
  // Unregistering hands a reader back to us; the importer deletes those it keeps.
  for (Assimp::BaseImporter* reader : others) {
    importer.UnregisterLoader(reader);
    delete reader;
  }
  return true;
}

// The format of a file of another extension, for the formats the checks know by their first
// bytes ("" for the others), as assimp guesses it.
std::string formatByContent(const std::string& head, std::uint64_t size) {
  if (head.compare(0, 3, "ply") == 0 || head.compare(0, 3, "PLY") == 0) return ".ply";
  if (head.compare(0, 4, "glTF") == 0) return ".glb";
  const std::size_t start = head.find_first_not_of(" \t\r\n\v\f");
  if (start != std::string::npos && head.compare(start, 5, "solid") == 0) return ".stl";
  if (head.size() >= 84) {
    const auto* b = reinterpret_cast<const unsigned char*>(head.data()) + 80;
    const std::uint64_t triangles = b[0] | b[1] << 8 | b[2] << 16 | std::uint64_t(b[3]) << 24;
    if (84 + 50 * triangles == size) return ".stl";
  }
  if (start != std::string::npos) {
    std::size_t end = start;
    while (end < head.size() && !std::isspace(static_cast<unsigned char>(head[end]))) ++end;
    const std::string word = head.substr(start, end - start);
    if (word.size() >= 3 && word.size() <= 8 && word.compare(word.size() - 3, 3, "OFF") == 0 &&
        word.find_first_not_of("STCN4nOF") == std::string::npos)
      return ".off";
  }
  return "";
}

// The checks of the file's format: that of its extension, `ext`, or guessed from the content.
void checkData(const std::string& path, const std::string& ext, std::FILE* f,
               const std::string& head, std::uint64_t size) {
  // Text in UTF-16 or UTF-32 (a byte order mark): assimp converts it, the checks do not.
  const bool wideText = head.compare(0, 2, "\xFF\xFE") == 0 ||
                        head.compare(0, 2, "\xFE\xFF") == 0 ||
                        head.compare(0, 4, std::string("\0\0\xFE\xFF", 4)) == 0;
  if (ext == ".obj" && !wideText) {
    checkObj(path, f);
  } else if (ext == ".off" && !wideText) {
    checkOff(path, f);
  } else if (ext == ".ply") {
    checkPly(path, f, head);
  } else if (ext == ".stl") {
    checkStl(path, f, head, size);
  } else {
    checkGlb(path, f, head, size);
  }
}

}  // namespace

Mesh loadMesh(const std::string& path) {
  Assimp::Importer importer;
  // Say why a file cannot be read before assimp reports it in its own words, then check its
  // data (above).
  {
    std::uint64_t size = 0;
    std::FILE* f = openRegularFile(path, "cannot read file", size);  // assimp would wait on a FIFO
    const std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(f, std::fclose);
    std::string head(kHeadBytes, '\0');
    head.resize(std::fread(head.data(), 1, head.size(), f));
    std::string ext = lowerExtension(path);
    if (!keepReadersFor(importer, ext)) ext = formatByContent(head, size);
    checkDeclaredCounts(path, ext, head, size);
    std::rewind(f);
    checkData(path, ext, f, head, size);
  }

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
  // The formats checked above cannot get here with non-finite data; others (glTF) can, and
  // any file whose node transforms overflow.
  if (merger.firstNonFinite >= 0)
    throw InputError(path + ": vertex " + std::to_string(merger.firstNonFinite) +
                     (merger.nonFiniteInFile
                          ? " has a non-finite coordinate"
                          : " is not finite once placed by its node's transform"));
  if (merger.firstNonFiniteUv >= 0)
    throw InputError(path + ": vertex " + std::to_string(merger.firstNonFiniteUv) +
                     " has a non-finite texture coordinate");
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
