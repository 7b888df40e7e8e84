// OBJ mesh files for the web page (obj_reader.h), without assimp: the same illum::Mesh as the
// desktop's illum::loadMesh (src/io/mesh_file.cpp), which reads them through assimp 5.2.5
// (Debian 12's libassimp5). In the order loadMesh goes:
//
// 1. The desktop's checks of the data, with their `path:line:` messages: a copy of
//    src/io/mesh_file.cpp's (below, kept identical but for std::from_chars, which emscripten's
//    libc++ lacks for floating point).
// 2. assimp's reading of the format (its code/AssetLib/Obj/ObjFileParser.cpp and
//    ObjFileImporter.cpp, IOStreamBuffer.h, fast_atof.h), reimplemented: how lines are cut, what
//    each statement reads, how faces, objects, groups and materials make meshes, and the
//    messages assimp throws (loadMesh reports them as `path: message`).
// 3. The post-processing loadMesh asks for (aiProcess_Triangulate, SortByPType,
//    GenSmoothNormals, JoinIdenticalVertices; their code/PostProcessing/*.cpp): quads split at
//    their concave corner, larger polygons by ear cutting, the corners' order as assimp leaves
//    it, smooth normals for meshes without any, identical vertices joined.
// 4. loadMesh's merge of the meshes (its Merger): normals normalised, missing ones repaired,
//    the same checks and messages.
//
// Where this differs from assimp, the comments say so. tests/web/obj_parity_test.cpp compares
// both on files written for it, on assimp's own test models and on random files.

#include "obj_reader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "gnu_sort.h"
#include "illum/error.h"
#include "io/input_file.h"

namespace illum::web {
namespace {

// --- std::from_chars for the copied checks -----------------------------------------------

enum class FromChars { Ok, Invalid, OutOfRange };

bool startsWithNoCase(const char* p, const char* end, const char* word) {
  for (; *word; ++word, ++p)
    if (p == end || std::tolower(static_cast<unsigned char>(*p)) != *word) return false;
  return true;
}

// std::from_chars(first, last, x, std::chars_format::general) for a double, as libstdc++ 12
// reads it: an optional '-', then "inf", "infinity" or "nan" (any case, "nan(...)" too), or
// the longest prefix digits[.digits][(e|E)[+-]digits] with a digit before the exponent; the
// value correctly rounded (strtod on that prefix alone). OutOfRange when it overflows, or
// rounds to 0 from digits that are not all 0; x is then left as it was.
FromChars fromCharsGeneral(const char* first, const char* last, double& x) {
  const char* p = first;
  const bool negative = p != last && *p == '-';
  if (negative) ++p;
  if (startsWithNoCase(p, last, "inf")) {
    x = negative ? -HUGE_VAL : HUGE_VAL;
    return FromChars::Ok;
  }
  if (startsWithNoCase(p, last, "nan")) {
    x = negative ? -std::nan("") : std::nan("");
    return FromChars::Ok;
  }
  const char* start = p;
  bool digits = false, nonzero = false;
  for (; p != last && *p >= '0' && *p <= '9'; ++p) {
    digits = true;
    nonzero = nonzero || *p != '0';
  }
  if (p != last && *p == '.') {
    ++p;
    for (; p != last && *p >= '0' && *p <= '9'; ++p) {
      digits = true;
      nonzero = nonzero || *p != '0';
    }
  }
  if (!digits) return FromChars::Invalid;
  if (p != last && (*p == 'e' || *p == 'E')) {
    const char* e = p + 1;
    if (e != last && (*e == '+' || *e == '-')) ++e;
    if (e != last && *e >= '0' && *e <= '9') {
      while (e != last && *e >= '0' && *e <= '9') ++e;
      p = e;
    }
  }
  const std::string number(start, p);
  const double v = std::strtod(number.c_str(), nullptr);
  if (std::isinf(v) || (v == 0.0 && nonzero)) return FromChars::OutOfRange;
  x = negative ? -v : v;
  return FromChars::Ok;
}

// --- The desktop's checks (a copy of src/io/mesh_file.cpp's) -------------------------------
//
// From quoteWord to checkObj, as src/io/mesh_file.cpp has them (readReal calls
// fromCharsGeneral instead of std::from_chars); tests/web/obj_parity_test.cpp compares their
// messages with loadMesh's. A change there belongs here too.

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
  const FromChars r = fromCharsGeneral(first, last, x);  // std::from_chars on the desktop
  if (r == FromChars::Invalid) return Number::NotANumber;
  if (r == FromChars::OutOfRange) {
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

// --- assimp's reading of OBJ ---------------------------------------------------------------

// assimp's character classes (include/assimp/ParsingUtils.h).
bool aiSpace(char c) { return c == ' ' || c == '\t'; }
bool aiLineEnd(char c) { return c == '\r' || c == '\n' || c == '\0' || c == '\f'; }
bool aiSpaceOrLineEnd(char c) { return aiSpace(c) || aiLineEnd(c); }
bool aiNumeric(char c) { return (c >= '0' && c <= '9') || c == '-' || c == '+'; }

// ASSIMP_strincmp(s, t, n) == 0: the first n characters equal, ignoring case.
bool aiEqualNoCase(const char* s, const char* t, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const int a = std::tolower(static_cast<unsigned char>(s[i]));
    const int b = std::tolower(static_cast<unsigned char>(t[i]));
    if (a != b) return false;
    if (a == 0) return true;
  }
  return true;
}

// ai_str_toprintable: '?' for each character that is not printable.
std::string aiPrintable(const char* s) {
  std::string out(s);
  for (char& c : out)
    if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
  return out;
}

// An error assimp throws (DeadlyImportError) while reading `path`, as loadMesh words it:
// `path: message`, the message on one line with single spaces.
[[noreturn]] void assimpFail(const std::string& path, const std::string& message) {
  std::string oneLine;
  for (char c : message) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    if (c == ' ' && (oneLine.empty() || oneLine.back() == ' ')) continue;
    oneLine += c;
  }
  while (!oneLine.empty() && oneLine.back() == ' ') oneLine.pop_back();
  throw InputError(path + ": " + (oneLine.empty() ? std::string("unknown error") : oneLine));
}

// strtoul10_64 (fast_atof.h): the decimal digits at `in`, at most `*maxDigits` of them when
// given (the others skipped, `*maxDigits` set to the count read), `in` moved past them. On
// overflow assimp returns 0 and leaves `in` where it was; no digit at `in` is an error.
std::uint64_t aiStrtoul64(const std::string& path, const char*& in, unsigned* maxDigits = nullptr) {
  if (*in < '0' || *in > '9')
    assimpFail(path, "The string \"" + aiPrintable(in) + "\" cannot be converted into a value.");
  const char* p = in;
  unsigned count = 0;
  std::uint64_t value = 0;
  while (*p >= '0' && *p <= '9') {
    const std::uint64_t next = value * 10u + static_cast<std::uint64_t>(*p - '0');
    if (next < value) return 0;
    value = next;
    ++p;
    ++count;
    if (maxDigits && *maxDigits == count) {
      while (*p >= '0' && *p <= '9') ++p;
      in = p;
      return value;
    }
  }
  in = p;
  if (maxDigits) *maxDigits = count;
  return value;
}

// fast_atof (fast_atof.h, fast_atoreal_move<float> with check_comma): a sign, "nan" or
// "inf[inity]", or digits, '.' or ',' and at most 15 decimals, an exponent; computed in float
// as assimp does (not always the nearest float), what follows the number ignored.
float aiAtof(const std::string& path, const char* c) {
  static const double kDecimals[16] = {0.0,
                                       0.1,
                                       0.01,
                                       0.001,
                                       0.0001,
                                       0.00001,
                                       0.000001,
                                       0.0000001,
                                       0.00000001,
                                       0.000000001,
                                       0.0000000001,
                                       0.00000000001,
                                       0.000000000001,
                                       0.0000000000001,
                                       0.00000000000001,
                                       0.000000000000001};
  float f = 0.0f;
  const bool negative = *c == '-';
  if (negative || *c == '+') ++c;
  if ((c[0] == 'N' || c[0] == 'n') && aiEqualNoCase(c, "nan", 3))
    return std::numeric_limits<float>::quiet_NaN();
  if ((c[0] == 'I' || c[0] == 'i') && aiEqualNoCase(c, "inf", 3))
    return negative ? -std::numeric_limits<float>::infinity()
                    : std::numeric_limits<float>::infinity();
  if (!(c[0] >= '0' && c[0] <= '9') &&
      !((c[0] == '.' || c[0] == ',') && c[1] >= '0' && c[1] <= '9'))
    assimpFail(path, "Cannot parse string \"" + aiPrintable(c) +
                         "\" as a real number: does not start with digit or decimal point "
                         "followed by digit.");
  if (*c != '.' && *c != ',') f = static_cast<float>(aiStrtoul64(path, c));
  if ((*c == '.' || *c == ',') && c[1] >= '0' && c[1] <= '9') {
    ++c;
    unsigned decimals = 15;
    double fraction = static_cast<double>(aiStrtoul64(path, c, &decimals));
    fraction *= kDecimals[decimals];
    f += static_cast<float>(fraction);
  } else if (*c == '.') {
    ++c;
  }
  if (*c == 'e' || *c == 'E') {
    ++c;
    const bool negativeExponent = *c == '-';
    if (negativeExponent || *c == '+') ++c;
    float exponent = static_cast<float>(aiStrtoul64(path, c));
    if (negativeExponent) exponent = -exponent;
    f *= std::pow(10.0f, exponent);
  }
  return negative ? -f : f;
}

// The lines of a file as IOStreamBuffer::getNextDataLine(buffer, '\\') cuts them: a line ends
// at '\n', '\r', '\f' or '\0' (so "\r\n" leaves an empty line after it), a '\\' before a line
// end joins the line after the next '\n' (whose first character is then kept, even a line
// end), the last line ends with the file. Each line is written from the start of one buffer
// and ended with '\n'; after it the buffer holds what longer lines before it left there (zeros
// where none did), which assimp reads on in one case (ObjParser::face). (assimp reads files in
// 16 MiB blocks; what it does at their boundaries is not reproduced.)
class AssimpLines {
 public:
  explicit AssimpLines(const std::string& text)
      : text_(text), cacheSize_(std::min<std::size_t>(text.size(), 4096 * 4096)) {}

  bool next() {
    resize(cacheSize_);
    if (pos_ >= text_.size()) return false;
    std::size_t i = 0;
    for (;;) {
      if (at(pos_) == '\\' && aiLineEnd(at(pos_ + 1))) {
        ++pos_;
        while (at(pos_) != '\n') ++pos_;
        ++pos_;
      } else if (aiLineEnd(at(pos_))) {
        break;
      }
      buf_[i] = at(pos_);
      ++pos_;
      ++i;
      if (i == size_) resize(size_ * 2);
      if (pos_ >= text_.size()) break;
    }
    buf_[i] = '\n';
    ++pos_;
    return true;
  }

  const char* begin() const { return buf_.data(); }
  const char* end() const { return buf_.data() + size_; }

 private:
  // assimp's buffer holds '\n' after the file's bytes.
  char at(std::size_t i) const { return i < text_.size() ? text_[i] : '\n'; }

  // std::vector::resize: what is cut off is lost, what is added is zero. Zeros beyond the end
  // guard the readers that look a few characters ahead.
  void resize(std::size_t n) {
    if (n < size_)
      std::fill(buf_.begin() + static_cast<std::ptrdiff_t>(n),
                buf_.begin() + static_cast<std::ptrdiff_t>(size_), '\0');
    if (buf_.size() < n + 64) buf_.resize(n + 64, '\0');
    size_ = n;
  }

  const std::string& text_;
  const std::size_t cacheSize_;
  std::vector<char> buf_;
  std::size_t size_ = 0, pos_ = 0;
};

// getNextWord and getNextToken (ObjTools.h): past the blanks; past a word, then the blanks.
const char* aiNextWord(const char* p) {
  while (aiSpace(*p)) ++p;
  return p;
}
const char* aiNextToken(const char* p) {
  while (!aiSpaceOrLineEnd(*p)) ++p;
  return aiNextWord(p);
}
// getNameNoSpace from a line's start: its first word.
std::string aiFirstWord(const char* p) {
  const char* q = p;
  while (!aiSpaceOrLineEnd(*q)) ++q;
  return std::string(p, q);
}
// The rest of the line from p.
std::string aiRestOfLine(const char* p) {
  const char* q = p;
  while (!aiLineEnd(*q)) ++q;
  return std::string(p, q);
}
// skipLine (ObjTools.h): past the line's end and the blanks after it.
const char* aiSkipLine(const char* p, const char* end) {
  while (p != end && p != end - 1 && !aiLineEnd(*p)) ++p;
  if (p != end) ++p;
  while (p != end && (*p == '\t' || *p == ' ')) ++p;
  return p;
}
// trim_whitespaces (ObjTools.h) as it works on a string that starts with no blank: the blanks
// at its end removed.
std::string aiTrimEnd(std::string s) {
  while (!s.empty() && aiSpace(s.back())) s.pop_back();
  return s;
}

// The file's bytes, from a file already known to be a regular file.
std::string readAll(const std::string& path, std::FILE* f) {
  std::string text;
  char buf[65536];
  for (;;) {
    const std::size_t n = std::fread(buf, 1, sizeof buf, f);
    text.append(buf, n);
    if (n < sizeof buf) break;
  }
  if (std::ferror(f)) fail(path, std::string("cannot read file: ") + std::strerror(errno));
  return text;
}

// --- The model assimp builds (ObjFileData.h) -----------------------------------------------

constexpr unsigned kNoMaterial = ~0u;
enum class Primitive { Point, Line, Polygon };

struct ObjFace {
  Primitive type;
  std::size_t v, nv, t, nt, n, nn;  // where its v, vt and vn indices start, and their counts
};

struct ObjMesh {
  std::vector<ObjFace> faces;
  std::vector<unsigned> v, t, n;  // the faces' indices (0-based, as assimp keeps them)
  unsigned material = kNoMaterial;
  bool hasNormals = false;
  std::uint64_t uvReferences = 0;
};

struct ObjObject {
  std::vector<std::size_t> meshes;
};

struct ObjModel {
  std::vector<glm::vec3> vertices, texcoords, normals;
  std::size_t colours = 0;
  std::vector<std::string> objectNames;
  std::vector<ObjObject> objects;
  std::vector<ObjMesh> meshes;
};

// FileSystemFilter::Cleanup (code/Common/FileSystemFilter.h), the last spelling assimp tries
// for a file: leading blanks removed (with the character after them, as assimp does), '\\' as
// '/', doubled separators made single (but in "://" and a leading "\\\\").
std::string aiCleanupPath(std::string in) {
  if (in.empty()) return in;
  std::size_t start = 0;
  while (start < in.size() && aiSpaceOrLineEnd(in[start])) ++start;
  if (start != 0) in.erase(0, std::min(in.size(), start + 1));
  std::string out;
  char last = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    // "://" and the character after it, or a leading "\\\\" and the character after it, are
    // kept as they are.
    if (in.compare(i, 3, "://") == 0) {
      out += in.substr(i, 4);
      i += 3;
      continue;
    }
    if (i == 0 && in.compare(0, 2, "\\\\") == 0) {
      out += in.substr(0, 3);
      i += 2;
      continue;
    }
    char c = in[i];
    if (c == '/' || c == '\\') {
      c = '/';
      if (last == '/') continue;
    }
    out += c;
    last = c;
  }
  return out;
}

// The files the mtllib statement `name` (the rest of its line) opens, in the order
// ObjFileParser::getMaterialLib tries them: the name in the OBJ file's folder, then the OBJ
// file's name ending in "mtl" instead of "obj"; each as written, then cleaned up (the other
// spellings of FileSystemFilter::BuildPath, under the OBJ's folder again, are not tried).
std::vector<std::string> materialCandidates(const std::string& objPath, const std::string& name) {
  const std::size_t slash = objPath.find_last_of("\\/");
  const std::string folder = slash == std::string::npos ? std::string() : objPath.substr(0, slash);
  const std::string named =
      folder.empty() ? name : (folder.back() == '/' ? folder : folder + "/") + name;
  const std::string fallback =
      objPath.substr(0, objPath.size() >= 3 ? objPath.size() - 3 : 0) + "mtl";
  std::vector<std::string> out;
  for (const std::string& c : {named, aiCleanupPath(named), fallback, aiCleanupPath(fallback)})
    if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  return out;
}

// The names "newmtl" gives in a material file, in order, as ObjFileMtlImporter reads them:
// a statement starts a line (blanks skipped but on the first), "ne..." in any case of its n
// defines a material named by the rest of the line after its first word ("DefaultMaterial"
// when there is none). Other statements define nothing that changes the meshes; their errors
// (numbers assimp cannot read) are not reproduced. A UTF-8 byte order mark is skipped.
std::vector<std::string> materialNames(std::string text) {
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
  text += '\0';
  std::vector<std::string> names;
  const std::size_t end = text.size();
  std::size_t it = 0;
  while (it != end) {
    if ((text[it] == 'n' || text[it] == 'N') && text[it + 1] == 'e') {
      ++it;
      std::string line;
      while (!aiLineEnd(text[it])) line += text[it++];
      std::size_t words = 0;
      for (std::size_t i = 0; i < line.size();) {
        while (i < line.size() && aiSpace(line[i])) ++i;
        if (i == line.size()) break;
        ++words;
        while (i < line.size() && !aiSpace(line[i])) ++i;
      }
      std::string name = "DefaultMaterial";
      if (words != 1) {
        name.clear();
        const std::size_t blank = line.find_first_of(" \t");
        const std::size_t start = line.find_first_not_of(" \t", blank);
        if (start != std::string::npos) name = line.substr(start);
      }
      names.push_back(aiTrimEnd(name));
    }
    // skipLine (ObjTools.h): to the line end, past it, past the blanks that follow.
    while (it != end && it != end - 1 && !aiLineEnd(text[it])) ++it;
    if (it != end) ++it;
    while (it != end && (text[it] == '\t' || text[it] == ' ')) ++it;
  }
  return names;
}

// A material file's text, or false when fopen cannot open it (assimp then tries the next).
bool readMaterialFile(const std::string& path, std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(f, std::fclose);
  text.clear();
  char buf[65536];
  for (;;) {
    const std::size_t n = std::fread(buf, 1, sizeof buf, f);
    text.append(buf, n);
    if (n < sizeof buf) break;
  }
  return !std::ferror(f);
}

// ObjFileParser: the statements of the file, as assimp reads them, into an ObjModel.
class ObjParser {
 public:
  ObjParser(const std::string& path, ObjModel& model) : path_(path), m_(model) {}

  void parse(const std::string& text) {
    AssimpLines lines(text);
    bool insideCstype = false;
    while (lines.next()) {
      const char* p = lines.begin();
      end_ = lines.end();
      if (insideCstype) {
        if (*p == 'e') insideCstype = aiFirstWord(p) != "end";
        continue;
      }
      switch (*p) {
        case 'v':
          vertexData(p + 1);
          break;
        case 'p':
          face(p, Primitive::Point);
          break;
        case 'l':
          face(p, Primitive::Line);
          break;
        case 'f':
          face(p, Primitive::Polygon);
          break;
        case 'u':
          if (aiFirstWord(p) == "usemtl") useMaterial(p);
          break;
        case 'm':
          if (aiFirstWord(p) == "mtllib") materialLibrary(p);
          break;
        case 'g':
          group(p);
          break;
        case 'o':
          object(p);
          break;
        case 'c':
          insideCstype = aiFirstWord(p) == "cstype";
          break;
        default:  // comments, s, mg and anything else
          break;
      }
    }
  }

 private:
  // getNumComponentsInDataDefinition: the words that start like a number ('+', '-', a digit,
  // "nan", "inf"), to the end of the line.
  static std::size_t components(const char* p) {
    std::size_t n = 0;
    bool last = false;
    while (!last) {
      if (p[0] == '\\' && aiLineEnd(p[1]))
        p += 2;
      else if (aiLineEnd(*p))
        last = true;
      while (aiSpace(*p)) ++p;
      if (aiLineEnd(*p)) break;
      const bool number = aiNumeric(*p) ||
                          ((p[0] == 'N' || p[0] == 'n') && aiEqualNoCase(p, "nan", 3)) ||
                          ((p[0] == 'I' || p[0] == 'i') && aiEqualNoCase(p, "inf", 3));
      while (!aiSpaceOrLineEnd(*p)) ++p;
      if (number) ++n;
      while (aiSpace(*p)) ++p;
      if (aiLineEnd(*p)) break;
    }
    return n;
  }

  // copyNextWord + fast_atof: the next word (past a "\\" and a character, as assimp skips
  // them), at most 4095 characters, as a number.
  float number(const char*& p) {
    p = aiNextWord(p);
    if (*p == '\\') {
      p += 2;
      p = aiNextWord(p);
    }
    std::string word;
    while (!aiSpaceOrLineEnd(*p)) {
      word += *p;
      if (word.size() == 4095) break;
      ++p;
    }
    return aiAtof(path_, word.c_str());
  }

  glm::vec3 three(const char*& p) {
    const float x = number(p), y = number(p), z = number(p);
    return {x, y, z};
  }

  // "v", "vt", "vn": p is after the 'v'.
  void vertexData(const char* p) {
    if (*p == ' ' || *p == '\t') {
      const std::size_t n = components(p);
      if (n == 3) {
        m_.vertices.push_back(three(p));
      } else if (n == 4) {
        const glm::vec3 v = three(p);
        const float w = number(p);
        if (w == 0.0f)
          assimpFail(path_, "OBJ: Invalid component in homogeneous vector (Division by zero)");
        m_.vertices.emplace_back(v.x / w, v.y / w, v.z / w);
      } else if (n == 6) {
        m_.vertices.push_back(three(p));
        three(p);  // the colour: loadMesh keeps none
        ++m_.colours;
      }
    } else if (*p == 't') {
      ++p;
      const std::size_t n = components(p);
      if (n != 2 && n != 3) assimpFail(path_, "OBJ: Invalid number of components");
      float x = number(p), y = number(p), z = n == 3 ? number(p) : 0.0f;
      // "Coerce nan and inf to 0 as is the OBJ default value"
      if (!std::isfinite(x)) x = 0.0f;
      if (!std::isfinite(y)) y = 0.0f;
      if (!std::isfinite(z)) z = 0.0f;
      m_.texcoords.emplace_back(x, y, z);
    } else if (*p == 'n') {
      ++p;
      m_.normals.push_back(three(p));
    }
  }

  // atoi (glibc: strtol, its long saturated, then the low 32 bits).
  static int cAtoi(const char* p) {
    while (*p == ' ' || (*p >= '\t' && *p <= '\r')) ++p;
    const bool negative = *p == '-';
    if (*p == '-' || *p == '+') ++p;
    unsigned long long v = 0;
    bool saturated = false;
    for (; *p >= '0' && *p <= '9'; ++p) {
      if (v > (static_cast<unsigned long long>(std::numeric_limits<long long>::max()) -
               static_cast<unsigned>(*p - '0')) /
                  10)
        saturated = true;
      else
        v = v * 10 + static_cast<unsigned>(*p - '0');
    }
    long long l = 0;
    if (saturated)
      l = negative ? std::numeric_limits<long long>::min() : std::numeric_limits<long long>::max();
    else
      l = negative ? -static_cast<long long>(v) : static_cast<long long>(v);
    return static_cast<int>(static_cast<std::uint32_t>(static_cast<std::uint64_t>(l)));
  }

  // getFace: the indices read character by character, as assimp does: '/' moves to the next
  // kind (vt, then vn; to vn when the file has normals but no uvs so far), a blank back to the
  // vertex; a number is read with atoi and skipped by as many characters as its value has
  // digits (so "+1" and "01" read their digits again).
  void face(const char* p, Primitive type) {
    p = aiNextToken(p);
    if (*p == '\0') return;
    const int vSize = static_cast<int>(m_.vertices.size());
    const int vtSize = static_cast<int>(m_.texcoords.size());
    const int vnSize = static_cast<int>(m_.normals.size());
    const bool vt = !m_.texcoords.empty(), vn = !m_.normals.empty();
    std::vector<unsigned>& fv = faceV_;
    std::vector<unsigned>& ft = faceT_;
    std::vector<unsigned>& fn = faceN_;
    fv.clear();
    ft.clear();
    fn.clear();
    bool hasNormal = false;
    int kind = 0;
    while (p < end_) {
      int step = 1;
      if (aiLineEnd(*p)) break;
      if (*p == '/') {
        ++kind;
      } else if (aiSpaceOrLineEnd(*p)) {
        kind = 0;
      } else {
        const int value = cAtoi(p);
        int digits = value;
        if (value < 0) ++step;
        while ((digits = digits / 10) != 0) ++step;
        if (kind == 1 && !vt && vn) kind = 2;
        if (value == 0) assimpFail(path_, "OBJ: Invalid face index.");
        const int size = kind == 0 ? vSize : kind == 1 ? vtSize : vnSize;
        const unsigned index = static_cast<unsigned>(value > 0 ? value - 1 : size + value);
        if (kind == 0) {
          fv.push_back(index);
        } else if (kind == 1) {
          ft.push_back(index);
        } else if (kind == 2) {
          fn.push_back(index);
          hasNormal = true;
        } else {
          // reportErrorTokenInFace skips the line, and assimp goes on reading what the
          // buffer holds after it.
          p = aiSkipLine(p, end_);
        }
      }
      p += step;
    }
    if (fv.empty()) return;  // "Obj: Ignoring empty face"
    if (object_ < 0) createObject("defaultobject");
    if (mesh_ < 0) createMesh();
    ObjMesh& mesh = m_.meshes[static_cast<std::size_t>(mesh_)];
    mesh.faces.push_back(
        {type, mesh.v.size(), fv.size(), mesh.t.size(), ft.size(), mesh.n.size(), fn.size()});
    mesh.v.insert(mesh.v.end(), fv.begin(), fv.end());
    mesh.t.insert(mesh.t.end(), ft.begin(), ft.end());
    mesh.n.insert(mesh.n.end(), fn.begin(), fn.end());
    mesh.uvReferences += ft.size();
    mesh.hasNormals = mesh.hasNormals || hasNormal;
  }

  // getMaterialIndex: the material's place in the library, -1 for none.
  int materialIndex(const std::string& name) const {
    if (name.empty()) return -1;
    for (std::size_t i = 0; i < library_.size(); ++i)
      if (library_[i] == name) return static_cast<int>(i);
    return -1;
  }

  void createMesh() {
    m_.meshes.emplace_back();
    mesh_ = static_cast<long>(m_.meshes.size() - 1);
    if (object_ >= 0)
      m_.objects[static_cast<std::size_t>(object_)].meshes.push_back(m_.meshes.size() - 1);
  }

  void createObject(const std::string& name) {
    m_.objects.emplace_back();
    m_.objectNames.push_back(name);
    object_ = static_cast<long>(m_.objects.size() - 1);
    createMesh();
    if (hasMaterial_)
      m_.meshes[static_cast<std::size_t>(mesh_)].material =
          static_cast<unsigned>(materialIndex(material_));
  }

  bool needsNewMesh(const std::string& name) const {
    if (mesh_ < 0) return true;
    const ObjMesh& mesh = m_.meshes[static_cast<std::size_t>(mesh_)];
    const int current = static_cast<int>(mesh.material);
    return current != static_cast<int>(kNoMaterial) && current != materialIndex(name) &&
           !mesh.faces.empty();
  }

  // getMaterialDesc: "usemtl name" (the rest of the line, blanks at its end removed).
  void useMaterial(const char* p) {
    const std::string name = aiTrimEnd(aiRestOfLine(aiNextToken(p)));
    if (name.empty() || (hasMaterial_ && material_ == name)) return;
    if (!known_.count(name)) {
      known_.insert(name);
      library_.push_back(name);
    }
    material_ = name;
    hasMaterial_ = true;
    if (needsNewMesh(name)) createMesh();
    m_.meshes[static_cast<std::size_t>(mesh_)].material =
        static_cast<unsigned>(materialIndex(name));
  }

  // getMaterialLib: the file's materials join the library (ObjFileMtlImporter::createMaterial:
  // each becomes the current material, a new one the current mesh's).
  void materialLibrary(const char* p) {
    const std::string name = aiRestOfLine(aiNextToken(p));
    if (name.empty()) return;
    std::string text;
    bool found = false;
    for (const std::string& candidate : materialCandidates(path_, name))
      if ((found = readMaterialFile(candidate, text))) break;
    if (!found) return;
    for (const std::string& material : materialNames(text)) {
      if (!known_.count(material)) {
        known_.insert(material);
        library_.push_back(material);
        if (mesh_ >= 0)
          m_.meshes[static_cast<std::size_t>(mesh_)].material =
              static_cast<unsigned>(library_.size() - 1);
      }
      material_ = material;
      hasMaterial_ = true;
    }
  }

  // getGroupName: "g name" (the rest of the line) starts an object of that name, unless it is
  // the group already active.
  void group(const char* p) {
    const std::string name = aiRestOfLine(aiNextToken(p));
    if (activeGroup_ == name) return;
    createObject(name);
    activeGroup_ = name;
  }

  // getObjectName: "o name" (one word) makes the object of that name current (the current mesh
  // stays as it is), or a new one.
  void object(const char* p) {
    p = aiNextToken(p);
    const std::string name = aiFirstWord(p);
    if (name.empty()) return;
    object_ = -1;
    for (std::size_t i = 0; i < m_.objectNames.size(); ++i)
      if (m_.objectNames[i] == name) {
        object_ = static_cast<long>(i);
        break;
      }
    if (object_ < 0) createObject(name);
  }

  const std::string& path_;
  ObjModel& m_;
  const char* end_ = nullptr;  // the end of the line buffer
  long object_ = -1, mesh_ = -1;
  std::string activeGroup_;
  bool hasMaterial_ = false;
  std::string material_;
  std::vector<std::string> library_{"DefaultMaterial"};
  std::set<std::string> known_{"DefaultMaterial"};
  std::vector<unsigned> faceV_, faceT_, faceN_;
};

// --- ObjFileImporter: the model's meshes as assimp's aiMesh -----------------------------------

// What loadMesh needs of one aiMesh as ObjFileImporter::createTopology and createVertexArray
// make it: a vertex for each corner of each face (the faces' corners are consecutive), the
// faces of three corners or more, and which primitive types the mesh has.
struct AiMesh {
  std::vector<glm::vec3> positions, normals, uvs;  // uvs with assimp's third component
  bool hasNormals = false, hasUvs = false;
  std::vector<std::pair<unsigned, unsigned>> polygons;  // first corner, corner count (>= 3)
  bool points = false, lines = false, triangles = false, polygonsFlag = false;
  // The faces of 1 or 2 corners made by "f" (their index among the aiMesh's faces, their
  // corner count), which ValidateDataStructure refuses unless the mesh has points (lines) too.
  std::vector<std::pair<unsigned long long, unsigned>> shortFaces;
};

// createTopology + createVertexArray for one mesh that has faces. Only the corners of "f"
// faces are kept: lines and points take vertices too, but a mesh that has them is split by
// SortByPType, which numbers the triangles' corners afresh.
AiMesh importMesh(const std::string& path, const ObjModel& model, const ObjMesh& om) {
  AiMesh m;
  unsigned long long faceIndex = 0;
  unsigned long long indexCount = 0;
  for (const ObjFace& f : om.faces) {
    if (f.type == Primitive::Line) {
      faceIndex += f.nv - 1;
      indexCount += 2 * (f.nv - 1);
      m.lines = true;
    } else if (f.type == Primitive::Point) {
      faceIndex += f.nv;
      indexCount += f.nv;
      m.points = true;
    } else {
      if (f.nv < 3) m.shortFaces.emplace_back(faceIndex, static_cast<unsigned>(f.nv));
      ++faceIndex;
      indexCount += f.nv;
      if (f.nv > 3)
        m.polygonsFlag = true;
      else
        m.triangles = true;
    }
  }
  if (indexCount == 0) assimpFail(path, "OBJ: no vertices");
  m.hasNormals = !model.normals.empty() && om.hasNormals;
  m.hasUvs = !model.texcoords.empty() && om.uvReferences > 0;
  bool normalsOk = true, uvsOk = true;
  for (const ObjFace& f : om.faces) {
    const bool keep = f.type == Primitive::Polygon && f.nv >= 3;
    if (keep) m.polygons.emplace_back(static_cast<unsigned>(m.positions.size()), f.nv);
    for (std::size_t k = 0; k < f.nv; ++k) {
      const unsigned vertex = om.v[f.v + k];
      if (vertex >= model.vertices.size()) assimpFail(path, "OBJ: vertex index out of range");
      glm::vec3 normal(0.0f), uv(0.0f);
      if (normalsOk && !model.normals.empty() && k < f.nn) {
        const unsigned n = om.n[f.n + k];
        if (n >= model.normals.size())
          normalsOk = false;
        else
          normal = model.normals[n];
      }
      if (uvsOk && !model.texcoords.empty() && k < f.nt) {
        const unsigned t = om.t[f.t + k];
        if (t >= model.texcoords.size())
          uvsOk = false;
        else
          uv = model.texcoords[t];
      }
      if (!keep) continue;
      m.positions.push_back(model.vertices[vertex]);
      m.normals.push_back(normal);
      m.uvs.push_back(uv);
    }
  }
  if (!normalsOk) m.hasNormals = false;
  if (!uvsOk) m.hasUvs = false;
  if (!m.hasNormals) m.normals.clear();
  if (!m.hasUvs) m.uvs.clear();
  return m;
}

// --- The post-processing ---------------------------------------------------------------------

// TriangulateProcess's NGONEncoder: a triangle whose first corner is the first corner of the
// triangle before it is rotated to (c, a, b), so as not to read as part of the same polygon,
// and a quad's two triangles both likewise.
class NgonEncoder {
 public:
  void triangle(glm::uvec3& t) {
    if (t.x == last_) {
      std::swap(t.x, t.z);
      std::swap(t.y, t.z);
    }
    last_ = t.x;
  }
  void quad(glm::uvec3& a, glm::uvec3& b) {
    if (a.x == last_) {
      std::swap(a.x, a.z);
      std::swap(a.y, a.z);
      std::swap(b.y, b.z);
      std::swap(b.x, b.z);
    }
    last_ = a.x;
  }

 private:
  unsigned last_ = ~0u;
};

struct Vec2f {
  float x, y;
  bool operator!=(const Vec2f& o) const { return x != o.x || y != o.y; }
};

// GetArea2D (code/Common/PolyTools.h): the signed area, in double from floats.
double area2D(const Vec2f& a, const Vec2f& b, const Vec2f& c) {
  return 0.5 * (a.x * (static_cast<double>(c.y) - b.y) + b.x * (static_cast<double>(a.y) - c.y) +
                c.x * (static_cast<double>(b.y) - a.y));
}

// PointInTriangle2D (PolyTools.h): barycentric, strictly inside; float differences and dot
// products, the rest in double.
bool pointInTriangle2D(const Vec2f& p0, const Vec2f& p1, const Vec2f& p2, const Vec2f& pp) {
  const Vec2f v0{p1.x - p0.x, p1.y - p0.y}, v1{p2.x - p0.x, p2.y - p0.y},
      v2{pp.x - p0.x, pp.y - p0.y};
  double dot00 = v0.x * v0.x + v0.y * v0.y;
  double dot11 = v1.x * v1.x + v1.y * v1.y;
  const double dot01 = v0.x * v1.x + v0.y * v1.y;
  const double dot02 = v0.x * v2.x + v0.y * v2.y;
  const double dot12 = v1.x * v2.x + v1.y * v2.y;
  const double denom = dot00 * dot11 - dot01 * dot01;
  if (denom == 0.0) return false;
  const double invDenom = 1.0 / denom;
  dot11 = (dot11 * dot02 - dot01 * dot12) * invDenom;
  dot00 = (dot00 * dot12 - dot01 * dot02) * invDenom;
  return (dot11 > 0) && (dot00 > 0) && (dot11 + dot00 < 1);
}

// aiVector3D::Normalize: times the inverse of the length, unless it is 0.
glm::vec3 aiNormalize(glm::vec3 v) {
  const float l = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  if (l == 0.0f) return v;
  const float inv = 1.0f / l;
  return {v.x * inv, v.y * inv, v.z * inv};
}

float aiDot(const glm::vec3& a, const glm::vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// TriangulateProcess::TriangulateMesh for the mesh's faces of three corners or more.
std::vector<glm::uvec3> triangulate(const AiMesh& m) {
  std::vector<glm::uvec3> out;
  NgonEncoder encoder;
  const std::vector<glm::vec3>& verts = m.positions;
  std::vector<glm::vec3> poly;
  std::vector<Vec2f> flat;
  std::vector<char> done;
  for (const auto& [first, count] : m.polygons) {
    if (count == 3) {
      glm::uvec3 t(first, first + 1, first + 2);
      encoder.triangle(t);
      out.push_back(t);
      continue;
    }
    if (count == 4) {
      // A quad has at most one concave corner: fan from it (from the first corner if none).
      unsigned start = 0;
      for (unsigned i = 0; i < 4; ++i) {
        const glm::vec3& v = verts[first + i];
        const glm::vec3 left = aiNormalize(verts[first + (i + 3) % 4] - v);
        const glm::vec3 diag = aiNormalize(verts[first + (i + 2) % 4] - v);
        const glm::vec3 right = aiNormalize(verts[first + (i + 1) % 4] - v);
        const float angle = std::acos(aiDot(left, diag)) + std::acos(aiDot(right, diag));
        if (angle > 3.1415926538f) {  // AI_MATH_PI_F
          start = i;
          break;
        }
      }
      glm::uvec3 a(first + start, first + (start + 1) % 4, first + (start + 2) % 4);
      glm::uvec3 b(first + start, first + (start + 2) % 4, first + (start + 3) % 4);
      encoder.quad(a, b);
      out.push_back(a);
      out.push_back(b);
      continue;
    }
    // Larger polygons: ear cutting in the plane that the Newell normal's largest coordinate
    // points out of, as assimp does it (an ear is a corner whose triangle is not
    // counter-clockwise there and holds no other corner); when no ear is found, the triangles
    // cut so far are kept and the rest is dropped.
    const int max = static_cast<int>(count);
    poly.assign(verts.begin() + first, verts.begin() + first + count);
    poly.push_back(poly[0]);
    poly.push_back(poly[1]);
    float sumXY = 0.0f, sumYZ = 0.0f, sumZX = 0.0f;
    for (int i = 0; i < max; ++i) {
      sumXY += poly[i + 1].x * (poly[i + 2].y - poly[i].y);
      sumYZ += poly[i + 1].y * (poly[i + 2].z - poly[i].z);
      sumZX += poly[i + 1].z * (poly[i + 2].x - poly[i].x);
    }
    const glm::vec3 n(sumYZ, sumZX, sumXY);
    const float ax = n.x > 0 ? n.x : -n.x, ay = n.y > 0 ? n.y : -n.y, az = n.z > 0 ? n.z : -n.z;
    int ac = 0, bc = 1;
    float inv = n.z;
    if (ax > ay) {
      if (ax > az) {
        ac = 1;
        bc = 2;
        inv = n.x;
      }
    } else if (ay > az) {
      ac = 2;
      bc = 0;
      inv = n.y;
    }
    if (inv < 0.0f) std::swap(ac, bc);
    flat.resize(count);
    done.assign(count, 0);
    for (int i = 0; i < max; ++i) flat[i] = {verts[first + i][ac], verts[first + i][bc]};

    const std::size_t firstOut = out.size();
    int num = max, ear = 0, prev = num - 1, next = 0;
    while (num > 3) {
      int found = 0;
      for (ear = next;; prev = ear, ear = next) {
        for (next = ear + 1; done[(next >= max ? next = 0 : next)]; ++next) {
        }
        if (next < ear && ++found == 2) break;
        const Vec2f &p1 = flat[ear], &p0 = flat[prev], &p2 = flat[next];
        if (area2D(p0, p1, p2) > 0) continue;  // OnLeftSideOfLine2D(p0, p2, p1)
        int tmp = 0;
        for (; tmp < max; ++tmp) {
          const Vec2f& v = flat[tmp];
          if (v != p1 && v != p2 && v != p0 && pointInTriangle2D(p0, p1, p2, v)) break;
        }
        if (tmp != max) continue;
        break;
      }
      if (found == 2) {  // "Failed to triangulate polygon (no ear found)"
        num = 0;
        break;
      }
      out.emplace_back(prev, ear, next);
      done[ear] = 1;
      --num;
    }
    if (num > 0) {
      int tmp = 0;
      glm::uvec3 last;
      for (; done[tmp]; ++tmp) {
      }
      last.x = static_cast<unsigned>(tmp);
      for (++tmp; done[tmp]; ++tmp) {
      }
      last.y = static_cast<unsigned>(tmp);
      for (++tmp; done[tmp]; ++tmp) {
      }
      last.z = static_cast<unsigned>(tmp);
      out.push_back(last);
    }
    for (std::size_t i = firstOut; i < out.size(); ++i) {
      out[i] += glm::uvec3(first);
      encoder.triangle(out[i]);
    }
  }
  return out;
}

// One mesh once post-processed, as loadMesh's Merger takes it.
struct PostMesh {
  std::vector<glm::vec3> positions, normals, uvs;
  bool hasUvs = false;
  std::vector<glm::uvec3> triangles;
};

// ComputePositionEpsilon (code/PostProcessing/ProcessHelper.cpp): 1e-4 of the bounding box's
// diagonal.
float positionEpsilon(const std::vector<glm::vec3>& p) {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const glm::vec3& v : p) {
    lo = glm::vec3(std::min(v.x, lo.x), std::min(v.y, lo.y), std::min(v.z, lo.z));
    hi = glm::vec3(std::max(v.x, hi.x), std::max(v.y, hi.y), std::max(v.z, hi.z));
  }
  const glm::vec3 d = hi - lo;
  return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z) * 1e-4f;
}

// SpatialSort (code/Common/SpatialSort.cpp): the vertices sorted by their distance along a
// fixed direction from their centroid, in float, and by libstdc++'s std::sort (gnu_sort.h),
// whose order of equal distances decides the order in which FindPositions returns them.
class SpatialSort {
 public:
  explicit SpatialSort(const std::vector<glm::vec3>& p) {
    glm::vec3 n(0.8523f, 0.34321f, 0.5736f);  // PlaneInit, then Normalize()
    const float l = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    const float inv = 1.0f / l;
    normal_ = glm::vec3(n.x * inv, n.y * inv, n.z * inv);
    entries_.reserve(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      entries_.push_back({static_cast<unsigned>(i), p[i], 0.0f});
    const float scale = 1.0f / static_cast<float>(entries_.size());
    for (const Entry& e : entries_)
      centroid_ += glm::vec3(scale * e.position.x, scale * e.position.y, scale * e.position.z);
    for (Entry& e : entries_) e.distance = distance(e.position);
    gnuSort(entries_.begin(), entries_.end(),
            [](const Entry& a, const Entry& b) { return a.distance < b.distance; });
  }

  // FindPositions: the vertices whose squared distance to `p` is below radius^2, among those
  // its binary search and walk reach, in sorted order.
  void find(const glm::vec3& p, float radius, std::vector<unsigned>& out) const {
    out.clear();
    const float dist = distance(p);
    const float minDist = dist - radius, maxDist = dist + radius;
    if (entries_.empty() || maxDist < entries_.front().distance ||
        minDist > entries_.back().distance)
      return;
    const auto size = static_cast<unsigned>(entries_.size());
    unsigned index = size / 2, step = size / 4;
    while (step > 1) {
      if (entries_[index].distance < minDist)
        index += step;
      else
        index -= step;
      step /= 2;
    }
    while (index > 0 && entries_[index].distance > minDist) --index;
    while (index < size - 1 && entries_[index].distance < minDist) ++index;
    const float squared = radius * radius;
    for (unsigned i = index; i < size && entries_[i].distance < maxDist; ++i) {
      const glm::vec3 d = entries_[i].position - p;
      if (d.x * d.x + d.y * d.y + d.z * d.z < squared) out.push_back(entries_[i].index);
    }
  }

 private:
  struct Entry {
    unsigned index;
    glm::vec3 position;
    float distance;
  };

  float distance(const glm::vec3& p) const {
    const glm::vec3 d = p - centroid_;
    return d.x * normal_.x + d.y * normal_.y + d.z * normal_.z;
  }

  glm::vec3 normal_, centroid_{0.0f};
  std::vector<Entry> entries_;
};

// GenVertexNormalsProcess (no smoothing angle: loadMesh leaves it at 175 degrees): each
// corner takes the unit normal of the last triangle through it; then, for each vertex not yet
// given one, the vertices SpatialSort finds within `eps` of it all take the unit sum of those
// normals, summed in the order it finds them.
std::vector<glm::vec3> smoothNormals(const std::vector<glm::vec3>& p,
                                     const std::vector<glm::uvec3>& triangles, float eps) {
  const std::size_t n = p.size();
  std::vector<glm::vec3> face(n, glm::vec3(0.0f));
  for (const glm::uvec3& t : triangles) {
    glm::vec3 nor = glm::cross(p[t.y] - p[t.x], p[t.z] - p[t.x]);
    const float len = std::sqrt(nor.x * nor.x + nor.y * nor.y + nor.z * nor.z);
    if (len > 0.0f) {  // NormalizeSafe
      const float inv = 1.0f / len;
      nor = glm::vec3(nor.x * inv, nor.y * inv, nor.z * inv);
    }
    face[t.x] = face[t.y] = face[t.z] = nor;
  }
  const SpatialSort sorted(p);
  std::vector<glm::vec3> out(n, glm::vec3(0.0f));
  std::vector<char> had(n, 0);
  std::vector<unsigned> found;
  for (unsigned i = 0; i < n; ++i) {
    if (had[i]) continue;
    sorted.find(p[i], eps, found);
    glm::vec3 sum(0.0f);
    for (unsigned j : found)
      if (face[j].x == face[j].x) sum += face[j];  // is_not_qnan
    const float len = std::sqrt(sum.x * sum.x + sum.y * sum.y + sum.z * sum.z);
    if (len > 0.0f) {
      const float inv = 1.0f / len;
      sum = glm::vec3(sum.x * inv, sum.y * inv, sum.z * inv);
    }
    for (unsigned j : found) {
      out[j] = sum;
      had[j] = 1;
    }
  }
  return out;
}

// JoinVerticesProcess: the vertices the triangles use, in their order, each joined to an
// earlier one at the same position whose normal and uv differ by at most 1e-5 (squared
// distances, in float), the latest such one first, as assimp's hash map finds them. (assimp
// may also join positions less than 1e-5 apart when its hash map happens to put them in one
// bucket; that is not reproduced.)
void joinVertices(PostMesh& m, bool hasNormals) {
  const std::size_t n = m.positions.size();
  std::vector<char> used(n, 0);
  for (const glm::uvec3& t : m.triangles) used[t.x] = used[t.y] = used[t.z] = 1;
  const float squareEpsilon = 1e-5f * 1e-5f;
  const auto far = [&](const glm::vec3& a, const glm::vec3& b) {
    const glm::vec3 d = a - b;
    return d.x * d.x + d.y * d.y + d.z * d.z > squareEpsilon;
  };
  const auto bits = [](float f) {
    std::uint32_t u = 0;
    if (f != 0.0f) std::memcpy(&u, &f, sizeof u);  // +0 and -0 hash alike
    return u;
  };
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>, std::vector<unsigned>> at;
  std::vector<unsigned> replace(n, ~0u);
  PostMesh out;
  out.hasUvs = m.hasUvs;
  const glm::vec3 zero(0.0f);
  for (unsigned a = 0; a < n; ++a) {
    if (!used[a]) continue;
    const glm::vec3& normal = hasNormals ? m.normals[a] : zero;
    const glm::vec3& uv = m.hasUvs ? m.uvs[a] : zero;
    std::vector<unsigned>& same =
        at[{bits(m.positions[a].x), bits(m.positions[a].y), bits(m.positions[a].z)}];
    unsigned match = ~0u;
    for (auto it = same.rbegin(); it != same.rend(); ++it) {
      const unsigned u = *it;
      if (far(m.positions[a], out.positions[u])) continue;
      if (far(normal, hasNormals ? out.normals[u] : zero)) continue;
      if (far(uv, m.hasUvs ? out.uvs[u] : zero)) continue;
      match = u;
      break;
    }
    if (match == ~0u) {
      match = static_cast<unsigned>(out.positions.size());
      out.positions.push_back(m.positions[a]);
      if (hasNormals) out.normals.push_back(normal);
      if (m.hasUvs) out.uvs.push_back(uv);
      same.push_back(match);
    }
    replace[a] = match;
  }
  for (glm::uvec3& t : m.triangles) t = glm::uvec3(replace[t.x], replace[t.y], replace[t.z]);
  out.triangles = std::move(m.triangles);
  m = std::move(out);
}

// Triangulate, SortByPType, GenSmoothNormals and JoinIdenticalVertices on one mesh.
PostMesh postProcess(AiMesh& m) {
  PostMesh out;
  if (m.polygonsFlag) {
    out.triangles = triangulate(m);
  } else {
    for (const auto& [first, count] : m.polygons)
      out.triangles.emplace_back(first, first + 1, first + 2);
  }
  out.hasUvs = m.hasUvs;
  // SortByPType: a mesh of points or lines too keeps its triangles in a mesh of their own,
  // with a vertex for each of their corners.
  const bool triangleFlag = m.triangles || m.polygonsFlag;
  if (triangleFlag + m.points + m.lines > 1) {
    for (glm::uvec3& t : out.triangles) {
      for (int k = 0; k < 3; ++k) {
        out.positions.push_back(m.positions[t[k]]);
        if (m.hasNormals) out.normals.push_back(m.normals[t[k]]);
        if (m.hasUvs) out.uvs.push_back(m.uvs[t[k]]);
      }
      const auto base = static_cast<unsigned>(out.positions.size() - 3);
      t = glm::uvec3(base, base + 1, base + 2);
    }
  } else {
    out.positions = std::move(m.positions);
    out.normals = std::move(m.normals);
    out.uvs = std::move(m.uvs);
  }
  if (out.triangles.empty()) return out;
  if (!m.hasNormals)
    out.normals = smoothNormals(out.positions, out.triangles, positionEpsilon(out.positions));
  joinVertices(out, true);
  return out;
}

// --- loadMesh's merge (src/io/mesh_file.cpp, Merger) -----------------------------------------

bool isFinite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

Mesh merge(const std::string& path, std::vector<PostMesh>& meshes) {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<glm::uvec3> triangles;
  std::vector<bool> normalOk;
  bool hasUvs = false, tooLarge = false, nonFiniteInFile = false;
  std::int64_t firstNonFinite = -1, firstNonFiniteUv = -1;
  // Every node of an OBJ scene has the identity transform.
  const glm::mat4 worldFromMesh(1.0f);
  const glm::mat3 linear(worldFromMesh);
  const glm::mat3 normalFromMesh = glm::transpose(glm::inverse(linear));
  for (PostMesh& m : meshes) {
    if (m.triangles.empty()) continue;
    const auto base = static_cast<std::uint64_t>(positions.size());
    if (base + m.positions.size() > std::numeric_limits<std::uint32_t>::max()) {
      tooLarge = true;
      continue;
    }
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      const glm::vec3& p = m.positions[i];
      const glm::vec3 q = glm::vec3(worldFromMesh * glm::vec4(p.x, p.y, p.z, 1.0f));
      if (!isFinite(q) && firstNonFinite < 0) {
        firstNonFinite = static_cast<std::int64_t>(positions.size());
        nonFiniteInFile = !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z);
      }
      positions.push_back(q);
      glm::vec3 n = normalFromMesh * m.normals[i];
      const float len = glm::length(n);
      const bool ok = std::isfinite(len) && len > 1e-20f;
      if (ok) n /= len;
      normals.push_back(ok ? n : glm::vec3(0.0f));
      normalOk.push_back(ok);
      if (m.hasUvs) {
        hasUvs = true;
        const glm::vec3& t = m.uvs[i];
        if (!(std::isfinite(t.x) && std::isfinite(t.y)) && firstNonFiniteUv < 0)
          firstNonFiniteUv = static_cast<std::int64_t>(uvs.size());
        uvs.emplace_back(t.x, t.y);
      } else {
        uvs.emplace_back(0.0f, 0.0f);
      }
    }
    const auto offset = static_cast<std::uint32_t>(base);
    for (const glm::uvec3& t : m.triangles) triangles.push_back(t + glm::uvec3(offset));
  }
  if (tooLarge) throw InputError(path + ": too many vertices (more than 2^32)");
  if (triangles.empty())
    throw InputError(path + ": no triangles in the file (points and lines are ignored)");
  if (firstNonFinite >= 0)
    throw InputError(path + ": vertex " + std::to_string(firstNonFinite) +
                     (nonFiniteInFile ? " has a non-finite coordinate"
                                      : " is not finite once placed by its node's transform"));
  if (firstNonFiniteUv >= 0)
    throw InputError(path + ": vertex " + std::to_string(firstNonFiniteUv) +
                     " has a non-finite texture coordinate");
  // Merger::repairNormals: area-weighted normals where the file's were missing or degenerate.
  bool any = false;
  for (bool ok : normalOk) any = any || !ok;
  if (any) {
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
  Mesh mesh;
  mesh.positions = std::move(positions);
  mesh.normals = std::move(normals);
  if (hasUvs) mesh.uvs = std::move(uvs);
  mesh.triangles = std::move(triangles);
  mesh.validate(path);
  return mesh;
}

// Whether the file starts with a UTF-16 or UTF-32 byte order mark: loadMesh then leaves it to
// assimp without checking it.
bool wideText(const std::string& head) {
  return head.compare(0, 2, "\xFF\xFE") == 0 || head.compare(0, 2, "\xFE\xFF") == 0 ||
         head.compare(0, 4, std::string("\0\0\xFE\xFF", 4)) == 0;
}

}  // namespace

Mesh readObjMesh(const std::string& path) {
  std::uint64_t size = 0;
  std::FILE* f = openRegularFile(path, "cannot read file", size);
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(f, std::fclose);
  const std::string text = readAll(path, f);
  if (!wideText(text.substr(0, 4))) {
    std::rewind(f);
    checkObj(path, f);
  }
  // ObjFileImporter::InternReadFile
  if (text.size() < 16) assimpFail(path, "OBJ-file is too small.");
  ObjModel model;
  ObjParser(path, model).parse(text);

  // CreateDataFromImport: the objects' meshes that have faces, in order, or the point cloud of
  // a file without objects.
  std::vector<AiMesh> meshes;
  if (!model.objects.empty()) {
    for (const ObjObject& object : model.objects)
      for (std::size_t id : object.meshes)
        if (!model.meshes[id].faces.empty())
          meshes.push_back(importMesh(path, model, model.meshes[id]));
  } else if (!model.vertices.empty()) {
    if (!model.normals.empty() && model.normals.size() < model.vertices.size())
      assimpFail(path, "OBJ: vertex normal index out of range");
    if (model.colours && model.colours < model.vertices.size())
      assimpFail(path, "OBJ: vertex color index out of range");
    // A mesh of the vertices and no faces, which ValidateDataStructure refuses.
    assimpFail(path, "Validation failed: Mesh  contains no faces");
  }
  // ValidateDataStructure
  if (meshes.empty())
    assimpFail(path,
               "Validation failed: aiScene::mNumMeshes is 0. At least one mesh must be there");
  for (const AiMesh& m : meshes)
    for (const auto& [face, corners] : m.shortFaces) {
      const char* kind = corners == 1 ? "POINT" : "LINE";
      if (corners == 1 ? !m.points : !m.lines)
        assimpFail(path, "Validation failed: aiMesh::mFaces[" + std::to_string(face) + "] is a " +
                             kind + " but aiMesh::mPrimitiveTypes does not report the " + kind +
                             " flag");
    }
  std::vector<PostMesh> post;
  post.reserve(meshes.size());
  for (AiMesh& m : meshes) post.push_back(postProcess(m));
  return merge(path, post);
}

std::vector<std::string> objMaterialFiles(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return {};
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(f, std::fclose);
  std::string text;
  try {
    text = readAll(path, f);
  } catch (const InputError&) {
    return {};
  }
  std::vector<std::string> files;
  AssimpLines lines(text);
  bool insideCstype = false;
  while (lines.next()) {
    const char* p = lines.begin();
    if (insideCstype) {
      if (*p == 'e') insideCstype = aiFirstWord(p) != "end";
    } else if (*p == 'c') {
      insideCstype = aiFirstWord(p) == "cstype";
    } else if (*p == 'm' && aiFirstWord(p) == "mtllib") {
      const std::string name = aiRestOfLine(aiNextToken(p));
      if (name.empty()) continue;
      for (const std::string& c : materialCandidates(path, name))
        if (std::find(files.begin(), files.end(), c) == files.end()) files.push_back(c);
    }
  }
  return files;
}

}  // namespace illum::web
