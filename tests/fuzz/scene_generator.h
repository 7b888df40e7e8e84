#pragma once
// A grammar-aware generator of valid-looking scenes: the fuzzer's bytes are read as a stream
// of choices, and every input becomes a JSON scene of docs/scene-format.md with the keys of
// src/core/scene_file.cpp (camera, lights, model, background, ambient, objects of every
// shape with their materials and transforms, overlays, raytrace). Numbers come from boundary
// sets (0, -0, denormals, 1e-38, 1e-30, 1e-6, 1, 1e6, 1e18..1e20, ±3e38, ...) and ordinary
// values. Each scene has a level: half the scenes keep to ordinary values (so that they pass
// the reader, whatever its range, and reach the renderer), 3 in 10 add denormals and the
// decades around 1e-6 and 1e6 (where a reader's range may end), 2 in 10 go to ±3.4e38.
// Constraints between keys (near < far, minor < major, non-zero scale) are kept. One scene
// in eight is "wild": its values may also be out of range (a missing texture, a coefficient
// of 2, a 1.5 resolution), to exercise the reader's refusals too. Resolutions and sample
// counts are small except occasionally. When the bytes run out every choice is 0 (the first
// option), so short inputs give small scenes.
//
// Header-only, no dependencies: used by fuzz_scene_gen.cpp and fuzz_scene_gl.cpp, and by
// both the libFuzzer and the replay builds.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace illum_fuzz {

/// The input bytes as a stream of choices (0 once exhausted).
class Choices {
 public:
  Choices(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}
  std::uint8_t byte() { return i_ < n_ ? p_[i_++] : 0; }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 8) | byte();
    return v;
  }
  /// One of n options (n in 1..256).
  unsigned pick(unsigned n) { return n <= 1 ? 0 : byte() % n; }
  /// True with probability about num/den (from one byte).
  bool chance(unsigned num, unsigned den) { return (byte() % den) < num; }
  /// An integer in [lo, hi] (hi - lo < 2^32).
  long long range(long long lo, long long hi) {
    const unsigned long long span = static_cast<unsigned long long>(hi - lo) + 1;
    if (span <= 256) return lo + static_cast<long long>(byte() % span);
    return lo + static_cast<long long>(u32() % span);
  }
  bool exhausted() const { return i_ >= n_; }

 private:
  const std::uint8_t* p_;
  std::size_t n_, i_ = 0;
};

/// Builds one scene's JSON text from the choices.
class SceneGenerator {
 public:
  explicit SceneGenerator(Choices& c) : c_(c) {}

  std::string scene() {
    out_.clear();
    wild_ = c_.chance(1, 8);
    const unsigned r = c_.pick(10);
    regime_ = r < 5 ? 0 : r < 8 ? 1 : 2;
    beginObject();
    if (c_.chance(3, 4)) key("camera"), camera();
    if (c_.chance(3, 4)) key("lights"), lights();
    if (c_.chance(1, 3)) key("model"), model();
    if (c_.chance(1, 4)) key("background"), colour();
    if (c_.chance(1, 4)) key("ambient"), lightColour();
    if (c_.chance(7, 8)) key("objects"), objects();
    if (c_.chance(1, 3)) key("overlays"), overlays();
    if (c_.chance(1, 3)) key("raytrace"), raytrace();
    if (c_.chance(1, 32)) key("comment"), str("generated");
    endObject();
    return out_;
  }

 private:
  Choices& c_;
  bool wild_ = false;  // values may be out of range
  int regime_ = 0;     // the level of extremity of the scene's numbers (see fromTable)
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet

  // --- JSON writing: a value right after key() takes no comma; elements of an array and
  // members of an object are separated by commas ------------------------------------------

  bool pendingValue_ = false;  // a key was written and waits for its value

  void separate() {
    if (pendingValue_) {
      pendingValue_ = false;
    } else if (!first_.empty()) {
      if (!first_.back()) out_ += ',';
      first_.back() = false;
    }
  }
  void key(const char* k) {
    separate();
    out_ += '"';
    out_ += k;
    out_ += "\":";
    pendingValue_ = true;
  }
  void value(const std::string& text) {
    separate();
    out_ += text;
  }
  void str(const std::string& s) { value("\"" + s + "\""); }
  void boolean(bool b) { value(b ? "true" : "false"); }
  void openObject() {
    separate();
    out_ += '{';
    first_.push_back(true);
  }
  void openArray() {
    separate();
    out_ += '[';
    first_.push_back(true);
  }
  void beginObject() { openObject(); }
  void endObject() {
    out_ += '}';
    first_.pop_back();
  }
  void endArray() {
    out_ += ']';
    first_.pop_back();
  }

  // --- numbers ---------------------------------------------------------------------------

  static std::string fmt(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
  }

  // Numbers by level of extremity: 0 ordinary, 1 denormals and the 1e-6..1e6 decades (where
  // a reader's range may end), 2 beyond (1e18..3.4e38). Each scene has a level (regime_):
  // its numbers come from the levels up to it, so that half the scenes are ordinary and
  // reach the renderer whatever the reader's range, and the rest probe the boundaries.
  struct Entry {
    double value;
    int level;
  };
  double fromTable(const Entry* table, unsigned count) {
    for (int tries = 0; tries < 4; ++tries) {
      const Entry& e = table[c_.pick(count)];
      if (e.level <= regime_) return e.value;
    }
    return table[0].value;  // level 0 by convention
  }

  // Any float: the table, or an ordinary value.
  double anyValue() {
    static const Entry kAny[] = {
        {0, 0},       {1, 0},          {-1, 0},         {0.5, 0},      {2, 0},        {-2, 0},
        {0.25, 0},    {3.14159265, 0}, {90, 0},         {180, 0},      {360, 0},      {-90, 0},
        {10, 0},      {-10, 0},        {-0.0, 1},       {1e-45, 1},    {-1e-45, 1},   {1.4e-45, 1},
        {1e-38, 1},   {1.2e-38, 1},    {-1e-38, 1},     {1e-30, 1},    {1e-20, 1},    {1e-7, 1},
        {1e-6, 1},    {-1e-6, 1},      {1e3, 1},        {1e6, 1},      {-1e6, 1},     {999999, 1},
        {1000001, 1}, {-1000001, 1},   {6.28318531, 1}, {16777217, 1}, {0.999999, 1}, {1.000001, 1},
        {1e10, 2},    {1e18, 2},       {1.9e18, 2},     {1e19, 2},     {1e20, 2},     {-1e20, 2},
        {1e30, 2},    {3e38, 2},       {-3e38, 2},      {3.4e38, 2},   {-3.4e38, 2}};
    if (c_.chance(1, 3)) return static_cast<int>(c_.range(-1000, 1000)) / 100.0;
    return fromTable(kAny, sizeof kAny / sizeof kAny[0]);
  }
  std::string anyNumber() { return fmt(anyValue()); }
  // An ordinary value in [-10, 10], or at the scene's level.
  std::string ordinary() {
    if (regime_ > 0 && c_.chance(1, 4)) return anyNumber();
    return fmt(static_cast<int>(c_.range(-1000, 1000)) / 100.0);
  }
  // A value meant to be > 0: lengths, distances, radii.
  double positiveValue() {
    static const Entry kPositive[] = {{1, 0},     {0.5, 0},    {2, 0},       {0.25, 0},  {10, 0},
                                      {0.1, 0},   {3, 0},      {1e-45, 1},   {1e-38, 1}, {1e-30, 1},
                                      {1e-20, 1}, {1e-7, 1},   {1e-6, 1},    {1e-3, 1},  {1e3, 1},
                                      {1e6, 1},   {999999, 1}, {1000001, 1}, {1e10, 2},  {1e18, 2},
                                      {1e20, 2},  {1e30, 2},   {3e38, 2}};
    if (c_.chance(1, 4)) return 1 + c_.byte() / 32.0;
    return fromTable(kPositive, sizeof kPositive / sizeof kPositive[0]);
  }
  std::string positive() {
    if (wild_ && c_.chance(1, 16)) return anyNumber();  // maybe <= 0
    return fmt(positiveValue());
  }
  // A value meant to be in [0, 1] (out of range now and then).
  std::string unit() {
    static const Entry kUnit[] = {{0, 0},     {1, 0},    {0.5, 0},      {0.1, 0},
                                  {0.8, 0},   {0.99, 0}, {-0.0, 1},     {1e-45, 1},
                                  {1e-38, 1}, {1e-6, 1}, {0.999999, 1}, {0.9999999, 1}};
    if (wild_ && c_.chance(1, 16)) return anyNumber();  // maybe out of range
    if (c_.chance(1, 3)) return fmt(c_.byte() / 255.0);
    return fmt(fromTable(kUnit, sizeof kUnit / sizeof kUnit[0]));
  }
  // A value meant to be >= 0.
  std::string nonNegative() { return c_.chance(1, 8) ? "0" : positive(); }
  // An integer field: small mostly, the range's ends or beyond now and then.
  std::string integer(long long lo, long long smallHi, long long hi) {
    switch (c_.pick(16)) {
      case 0:
        return std::to_string(lo);
      case 1:
        return std::to_string(c_.chance(1, 2) ? hi : c_.range(lo, hi));
      case 2:
        return wild_ ? std::to_string(lo - 1) : std::to_string(lo);
      case 3:
        return wild_ ? (c_.chance(1, 4) ? std::to_string(hi + 1) : "1.5") : std::to_string(smallHi);
      default:
        return std::to_string(c_.range(lo, smallHi));
    }
  }

  void vec3(std::string (SceneGenerator::*element)()) {
    openArray();
    for (int i = 0; i < 3; ++i) value((this->*element)());
    endArray();
  }
  void point() { vec3(c_.chance(1, 2) ? &SceneGenerator::ordinary : &SceneGenerator::anyNumber); }
  void colour() { vec3(&SceneGenerator::unit); }
  void lightColour() { vec3(&SceneGenerator::nonNegative); }

  // --- sections --------------------------------------------------------------------------

  void camera() {
    openObject();
    const bool spherical = c_.chance(1, 3);
    if (spherical) {
      if (c_.chance(2, 3)) key("theta"), value(anyNumber());
      if (c_.chance(2, 3)) key("phi"), value(anyNumber());
      if (c_.chance(2, 3)) key("dist"), value(positive());
    } else if (c_.chance(7, 8)) {
      key("position"), point();
    }
    if (c_.chance(1, 2)) key("target"), point();
    if (c_.chance(1, 4)) key("up"), point();
    if (c_.chance(1, 3)) {
      static const Entry kFovy[] = {{40, 0},   {90, 0},  {1, 0},      {20, 0},
                                    {120, 0},  {170, 0}, {1e-45, 1},  {1e-6, 1},
                                    {1e-3, 1}, {179, 1}, {179.99, 1}, {179.9999, 2}};
      key("fovy"), value(wild_ && c_.chance(1, 4) ? anyNumber() : fmt(fromTable(kFovy, 12)));
    }
    // near < far: a pair of the positive values, in order unless wild.
    const bool near = c_.chance(1, 3), far = c_.chance(1, 3);
    double n = positiveValue(), f = positiveValue();
    if (!wild_) {  // far > near, the defaults (1 and 100) standing in for a missing one
      if (!far) f = 100;
      if (!near) n = 1;
      if (!(f > n)) {
        if (near && far) {
          if (f != n)
            std::swap(n, f);
          else
            n = f / 2;
        } else if (far) {
          f = 2;  // given alone, with the default near of 1
        } else {
          n = 50;  // given alone, with the default far of 100
        }
      }
    }
    if (near) key("near"), value(fmt(n));
    if (far) key("far"), value(fmt(f));
    endObject();
  }

  void lights() {
    openArray();
    const unsigned n = c_.pick(4);
    for (unsigned i = 0; i < n; ++i) {
      beginObject();
      if (c_.chance(3, 4)) key("position"), point();
      if (c_.chance(1, 4)) key("ambient"), lightColour();
      if (c_.chance(1, 4)) key("diffuse"), lightColour();
      if (c_.chance(1, 4)) key("specular"), lightColour();
      if (c_.chance(1, 4)) key("intensity"), value(nonNegative());
      if (c_.chance(1, 4)) key("radius"), value(nonNegative());
      if (c_.chance(1, 4)) key("samples"), value(integer(1, 8, 65536));
      endObject();
    }
    endArray();
  }

  void model() {
    static const char* const kModels[] = {"course", "opengl", "phong", "blinn-phong", "gouraud"};
    str(kModels[c_.pick(wild_ ? 5 : 4)]);
  }

  void material() {
    openObject();
    if (c_.chance(1, 2)) key("color"), colour();
    static const char* const kCoefficients[] = {"ambi",  "diff",       "spec",        "shine",
                                                "alpha", "reflection", "transparency"};
    for (const char* k : kCoefficients)
      if (c_.chance(1, 3)) key(k), value(unit());
    if (c_.chance(1, 4)) key("ior"), value(positive());
    if (c_.chance(1, 6)) key("fresnel"), boolean(c_.chance(1, 2));
    if (c_.chance(1, 6)) key("texture"), texture();
    if (c_.chance(1, 8)) {
      key("bump");
      openObject();
      if (c_.chance(1, 2))
        key("image"), str(imageFile());
      else
        key("waves"), value(positive());
      if (c_.chance(1, 2)) key("scale"), value(anyNumber());
      endObject();
    }
    if (c_.chance(1, 10)) key("normal_map"), str(imageFile());
    endObject();
  }

  std::string imageFile() {
    static const char* const kImages[] = {
        "textures/bricks.png",      "textures/bricks-height.png", "textures/bricks-normal.png",
        "textures/flat-normal.png", "textures/missing.png",       "sphere.json"};
    return kImages[c_.pick(wild_ ? 6 : 4)];
  }

  void texture() {
    switch (c_.pick(3)) {
      case 0:
        str(imageFile());
        break;
      case 1:
        openObject();
        key("image"), str(imageFile());
        endObject();
        break;
      default:
        openObject();
        key("checker");
        openObject();
        if (c_.chance(1, 2)) key("scale"), value(positive());
        if (c_.chance(1, 2)) {
          key("colors");
          openArray();
          colour();
          colour();
          endArray();
        }
        endObject();
        endObject();
    }
  }

  void rotate() {
    if (c_.chance(1, 2)) {
      openArray();
      value(anyNumber());
      for (int i = 0; i < 3; ++i) value(c_.chance(1, 2) ? ordinary() : anyNumber());
      endArray();
    } else {
      openObject();
      key("angle"), value(anyNumber());
      if (c_.chance(1, 2)) key("axis"), point();
      endObject();
    }
  }

  // Not zero in any component, unless wild.
  std::string scaleFactor() {
    const std::string v = c_.chance(1, 2) ? positive() : anyNumber();
    if (!wild_ && (v == "0" || v == "-0")) return "-1";
    return v;
  }
  void scale() {
    if (c_.chance(1, 2))
      value(scaleFactor());
    else
      vec3(&SceneGenerator::scaleFactor);
  }

  void matrix() {
    openArray();
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 4; ++col) {
        const bool diagonal = row == col;
        if (c_.chance(1, 2))
          value(diagonal ? "1" : "0");
        else
          value(anyNumber());
      }
    if (wild_ && c_.chance(1, 4))
      value(anyNumber());  // not affine
    else
      value("0");
    value("0"), value("0"), value("1");
    endArray();
  }

  void transformStep(bool single) {
    openObject();
    if (single) {
      switch (c_.pick(4)) {
        case 0:
          key("translate"), point();
          break;
        case 1:
          key("rotate"), rotate();
          break;
        case 2:
          key("scale"), scale();
          break;
        default:
          key("matrix"), matrix();
      }
    } else if (c_.chance(1, 5)) {
      key("matrix"), matrix();
    } else {
      if (c_.chance(1, 2)) key("translate"), point();
      if (c_.chance(1, 2)) key("rotate"), rotate();
      if (c_.chance(1, 2)) key("scale"), scale();
    }
    endObject();
  }

  void transform() {
    if (c_.chance(1, 2)) {
      transformStep(false);
    } else {
      openArray();
      const unsigned n = 1 + c_.pick(4);
      for (unsigned i = 0; i < n; ++i) transformStep(true);
      endArray();
    }
  }

  void object() {
    static const char* const kShapes[] = {"sphere", "cube",  "cylinder", "cone",
                                          "torus",  "plane", "mesh"};
    const unsigned s = c_.pick(7);
    const std::string shape = kShapes[s];
    beginObject();
    key("shape"), str(shape);
    if (c_.chance(1, 8)) key("name"), str("o");
    if (c_.chance(2, 3)) key("material"), material();
    if (c_.chance(1, 3)) key("transform"), transform();
    const bool round = shape != "cube" && shape != "plane";
    if (shape == "mesh") {
      static const char* const kMeshes[] = {
          "../tests/fuzz/data/cube.obj",      "../tests/fuzz/data/tetra.off",
          "../tests/fuzz/data/quad.ply",      "../tests/fuzz/data/triangle.stl",
          "../tests/fuzz/data/triangle.gltf", "../tests/fuzz/data/missing.obj"};
      key("file"), str(kMeshes[c_.pick(wild_ ? 6 : 5)]);
    } else {
      if (c_.chance(1, 2)) key("center"), point();
      if (shape == "sphere" || shape == "cylinder" || shape == "cone")
        if (c_.chance(1, 2)) key("radius"), value(positive());
      if (shape == "cube" || shape == "plane")
        if (c_.chance(1, 2)) key("size"), value(positive());
      if (shape == "cylinder" || shape == "cone")
        if (c_.chance(1, 2)) key("height"), value(positive());
      if (shape == "torus") {
        // minor < major (default 1 and 0.25): both from the distances, in order unless wild.
        if (c_.chance(1, 2)) {
          double major = positiveValue(), minor = positiveValue();
          if (!wild_ && !(minor < major)) std::swap(major, minor);
          if (!wild_ && minor == major) minor = major / 2;
          key("major"), value(fmt(major));
          key("minor"), value(fmt(minor));
        }
      }
      // Resolutions: small mostly, larger now and then (up to 256 segments or 64 per edge,
      // about 100,000 triangles; the range's ends, 4096 and 1024, give 17 M and 13 M, far too
      // slow for the fuzzer under the sanitizers: only wild scenes ask for them, and the
      // harness skips them before parsing).
      if (c_.chance(2, 3)) {
        const long long hi = wild_ ? (round ? 4096 : 1024) : (round ? 256 : 64);
        key("resolution"), value(round ? integer(3, 12, hi) : integer(1, 6, hi));
      }
    }
    endObject();
  }

  void objects() {
    openArray();
    const unsigned n = c_.pick(5);
    for (unsigned i = 0; i < n; ++i) object();
    endArray();
  }

  void overlays() {
    openArray();
    const unsigned n = 1 + c_.pick(3);
    for (unsigned i = 0; i < n; ++i) {
      beginObject();
      switch (c_.pick(4)) {
        case 0:
        case 1:
          key("type"), str(c_.chance(1, 2) ? "line" : "arrow");
          if (c_.chance(1, 2)) key("from"), point();
          key("to"), point();
          if (c_.chance(1, 2)) key("color"), colour();
          break;
        case 2:
          key("type"), str("point");
          key("position"), point();
          if (c_.chance(1, 2)) key("color"), colour();
          break;
        default:
          key("type"), str("axes");
          if (c_.chance(1, 2)) key("origin"), point();
          if (c_.chance(1, 2)) key("length"), value(positive());
      }
      endObject();
    }
    endArray();
  }

  void raytrace() {
    openObject();
    if (c_.chance(1, 2)) key("shadows"), boolean(c_.chance(2, 3));
    if (c_.chance(1, 2)) key("depth"), value(integer(0, 6, 1000));
    if (c_.chance(1, 3)) key("samples"), value(integer(1, 4, 65536));
    if (c_.chance(1, 4)) key("seed"), value(integer(0, 255, 2147483647));
    endObject();
  }
};

/// The scene of an input.
inline std::string generateScene(const std::uint8_t* data, std::size_t size) {
  Choices c(data, size);
  return SceneGenerator(c).scene();
}

}  // namespace illum_fuzz
