// Typed values of a scene file (scene_values.h): each value checked where it is read, its
// message located at the value.

#include "core/scene_values.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/decimal.h"
#include "illum/error.h"

namespace illum::detail {

using json::Location;
using json::Member;
using json::Value;

// Shortest decimal form of a number, for messages ("1.5", "-2", "1e+300").
std::string num(double v) { return shortestDecimal(v); }

std::string quoted(const std::string& s) { return json::quote(s); }

// A computed value for a message, to 6 significant digits ("1e-08", "1.00001e+06").
std::string approx(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string joinNames(const std::vector<const char*>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) out += ", ";
    out += names[i];
  }
  return out;
}

void SceneValues::fail(Location loc, const std::string& message) const {
  throw InputError(json::formatLocation(name_, loc) + ": " + message);
}

void SceneValues::wrongType(const Value& v, const std::string& field,
                            const std::string& expected) const {
  fail(v.location(), quoted(field) + " must be " + expected + ", got " + json::typeName(v.type()));
}

// Rejects keys not in `allowed` ("comment" is accepted everywhere, as a string).
void SceneValues::checkKeys(const Value& obj, std::vector<const char*> allowed,
                            const std::string& what) const {
  for (const Member& m : obj.members()) {
    bool known = m.key == "comment";
    for (const char* a : allowed) known = known || m.key == a;
    if (!known)
      fail(m.keyLocation, "unknown key " + quoted(m.key) + " in " + what +
                              "; expected one of: " + joinNames(allowed));
    if (m.key == "comment") string(m.value, "comment");
  }
}

const Value& SceneValues::expectObject(const Value& v, const std::string& field) const {
  if (!v.isObject()) wrongType(v, field, "an object");
  return v;
}

const Value& SceneValues::expectArray(const Value& v, const std::string& field) const {
  if (!v.isArray()) wrongType(v, field, "an array");
  return v;
}

const std::string& SceneValues::string(const Value& v, const std::string& field) const {
  if (!v.isString()) wrongType(v, field, "a string");
  return v.asString();
}

bool SceneValues::boolean(const Value& v, const std::string& field) const {
  if (!v.isBool()) wrongType(v, field, "true or false");
  return v.asBool();
}

// A number that fits a float.
float SceneValues::number(const Value& v, const std::string& field) const {
  if (!v.isNumber()) wrongType(v, field, "a number");
  const double d = v.asNumber();
  if (!std::isfinite(d) || std::fabs(d) > std::numeric_limits<float>::max())
    fail(v.location(),
         quoted(field) + " must be a finite number (at most 3.4e38 in magnitude), got " + num(d));
  return static_cast<float>(d);
}

// A number in [lo, hi] (checked before rounding to float); `why` names the rule if any.
float SceneValues::numberIn(const Value& v, const std::string& field, double lo, double hi,
                            const char* why) const {
  const float x = number(v, field);
  const double d = v.asNumber();
  if (!(d >= lo && d <= hi))
    fail(v.location(), quoted(field) + " must be in [" + num(lo) + "," + num(hi) + "]" +
                           (why ? std::string(" (") + why + ")" : std::string()) + ", got " +
                           num(d));
  return x;
}

int SceneValues::integer(const Value& v, const std::string& field, int lo, int hi) const {
  if (!v.isNumber()) wrongType(v, field, "an integer");
  const double d = v.asNumber();
  if (std::floor(d) != d) fail(v.location(), quoted(field) + " must be an integer, got " + num(d));
  if (d < lo || d > hi)
    fail(v.location(), quoted(field) + " must be in [" + std::to_string(lo) + "," +
                           std::to_string(hi) + "], got " + num(d));
  return static_cast<int>(d);
}

// An array of n numbers.
std::vector<float> SceneValues::numbers(const Value& v, const std::string& field,
                                        std::size_t n) const {
  const std::string expected = "an array of " + std::to_string(n) + " numbers";
  if (!v.isArray()) wrongType(v, field, expected);
  if (v.items().size() != n)
    fail(v.location(), quoted(field) + " must be " + expected + ", got an array of " +
                           std::to_string(v.items().size()));
  std::vector<float> out;
  for (std::size_t i = 0; i < n; ++i)
    out.push_back(number(v.items()[i], field + "[" + std::to_string(i) + "]"));
  return out;
}

glm::vec3 SceneValues::vec3(const Value& v, const std::string& field) const {
  const std::vector<float> a = numbers(v, field, 3);
  return glm::vec3(a[0], a[1], a[2]);
}

glm::vec3 SceneValues::nonZeroVec3(const Value& v, const std::string& field) const {
  const glm::vec3 a = vec3(v, field);
  if (a == glm::vec3(0.0f)) fail(v.location(), quoted(field) + " must not be the zero vector");
  return a;
}

// Three numbers, each in [lo, hi] (numberIn, located at the offending one).
glm::vec3 SceneValues::vec3In(const Value& v, const std::string& field, double lo, double hi,
                              const char* why) const {
  vec3(v, field);  // shape and type
  glm::vec3 c;
  for (int i = 0; i < 3; ++i)
    c[i] = numberIn(v.items()[i], field + "[" + std::to_string(i) + "]", lo, hi, why);
  return c;
}

// An RGB colour with channels in [0,1].
glm::vec3 SceneValues::color(const Value& v, const std::string& field) const {
  return vec3In(v, field, 0.0, 1.0);
}

// A point of the scene: each coordinate within ±kMaxCoordinate.
glm::vec3 SceneValues::point(const Value& v, const std::string& field) const {
  return vec3In(v, field, -kMaxCoordinate, kMaxCoordinate, "illum's range of coordinates");
}

// A length (a radius, a size): within [kMinLength, kMaxLength].
float SceneValues::length(const Value& v, const std::string& field) const {
  return numberIn(v, field, kMinLength, kMaxLength, "illum's range of lengths");
}

// A light colour: channels in [0, kMaxLightValue].
glm::vec3 SceneValues::lightColor(const Value& v, const std::string& field) const {
  return vec3In(v, field, 0.0, kMaxLightValue, "illum's range of light values");
}

}  // namespace illum::detail
