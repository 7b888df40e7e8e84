#pragma once
// The typed values of a scene file: numbers, integers, vectors, colours, points, lengths and
// light values, each checked against illum's numeric range (docs/scene-format.md, "Numbers";
// docs/reliability.md §1) and refused with an InputError located at the offending value.
// scene_file.cpp builds the scene from them.

#include <cstddef>
#include <glm/vec3.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/json_value.h"

namespace illum::detail {

// illum's numeric range (docs/scene-format.md, "Numbers"): every point of the scene in world
// space within ±kMaxCoordinate, every length within [kMinLength, kMaxLength]. The renderers
// compute in single precision (as OpenGL does) and Embree needs bounded, finite rays; inside
// this range every picture is computed without overflow, underflow or lost precision.
inline constexpr double kMaxCoordinate = 1e6;
inline constexpr double kMinLength = 1e-6, kMaxLength = 1e6;
inline constexpr double kMaxLightValue = 1e6;  // light and ambient colour channels
inline constexpr double kMaxFar = 1e30;        // camera "far" (2·far·near stays finite in float)
inline constexpr double kMinFovy = 1e-3, kMaxFovy = 179.0;  // degrees; tan(fovy/2) finite, > 0
inline constexpr double kMinIor = 1e-2, kMaxIor = 1e2;
/// Limits checked against values that went through float: a float rounding of the limit passes.
inline constexpr double kSlack = 1e-6;

/// Shortest decimal form of a number, for messages ("1.5", "-2", "1e+300").
std::string num(double v);
/// A string in JSON quotes, for messages.
std::string quoted(const std::string& s);
/// A computed value for a message, to 6 significant digits ("1e-08", "1.00001e+06").
std::string approx(double v);
/// "a, b, c".
std::string joinNames(const std::vector<const char*>& names);

/// Reads typed values out of parsed JSON; every failure is an InputError
/// `name:line:column: message` naming the field and what was expected.
class SceneValues {
 public:
  /// `name` (the file's) prefixes every message.
  explicit SceneValues(std::string name) : name_(std::move(name)) {}

  /// Throws InputError `name:line:column: message`.
  [[noreturn]] void fail(json::Location loc, const std::string& message) const;
  /// Throws "`field` must be `expected`, got <the type>".
  [[noreturn]] void wrongType(const json::Value& v, const std::string& field,
                              const std::string& expected) const;
  /// Rejects keys not in `allowed` ("comment" is accepted everywhere, as a string).
  void checkKeys(const json::Value& obj, std::vector<const char*> allowed,
                 const std::string& what) const;
  /// v, which must be an object.
  const json::Value& expectObject(const json::Value& v, const std::string& field) const;
  /// v, which must be an array.
  const json::Value& expectArray(const json::Value& v, const std::string& field) const;
  /// A string.
  const std::string& string(const json::Value& v, const std::string& field) const;
  /// true or false.
  bool boolean(const json::Value& v, const std::string& field) const;
  /// A number that fits a float.
  float number(const json::Value& v, const std::string& field) const;
  /// A number in [lo, hi] (checked before rounding to float); `why` names the rule if any.
  float numberIn(const json::Value& v, const std::string& field, double lo, double hi,
                 const char* why = nullptr) const;
  /// An integer in [lo, hi].
  int integer(const json::Value& v, const std::string& field, int lo, int hi) const;
  /// An array of n numbers.
  std::vector<float> numbers(const json::Value& v, const std::string& field, std::size_t n) const;
  /// An array of 3 numbers.
  glm::vec3 vec3(const json::Value& v, const std::string& field) const;
  /// An array of 3 numbers, not all zero.
  glm::vec3 nonZeroVec3(const json::Value& v, const std::string& field) const;
  /// Three numbers, each in [lo, hi] (numberIn, located at the offending one).
  glm::vec3 vec3In(const json::Value& v, const std::string& field, double lo, double hi,
                   const char* why = nullptr) const;
  /// An RGB colour with channels in [0,1].
  glm::vec3 color(const json::Value& v, const std::string& field) const;
  /// A point of the scene: each coordinate within ±kMaxCoordinate.
  glm::vec3 point(const json::Value& v, const std::string& field) const;
  /// A length (a radius, a size): within [kMinLength, kMaxLength].
  float length(const json::Value& v, const std::string& field) const;
  /// A light colour: channels in [0, kMaxLightValue].
  glm::vec3 lightColor(const json::Value& v, const std::string& field) const;

 private:
  std::string name_;
};

}  // namespace illum::detail
