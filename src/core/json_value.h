#pragma once
// A small JSON reader (RFC 8259) that remembers where every value and every object key
// was written (line and column, both 1-based), so that scene-file errors can point at
// the offending text: `scene.json:12:5: "shine" must be in [0,1], got 1.5`.
//
// We write our own instead of using nlohmann::json because nlohmann::json does not keep
// the source position of each value, only the position of a syntax error.
//
// Columns count Unicode code points (a tab counts as one), as most editors show them.
// Objects keep their keys in the order written; duplicate keys are a syntax error.

#include <cstddef>
#include <string>
#include <vector>

namespace illum::json {

/// A position in the source text; line and column are 1-based (0 means "unknown").
struct Location {
  int line = 0;
  int column = 0;
};

/// `name:line:column`, the prefix of every located message.
std::string formatLocation(const std::string& name, Location loc);

struct Member;

/// One JSON value with its source location. Numbers are kept as doubles (finite: a
/// literal that overflows a double is a syntax error).
class Value {
 public:
  enum class Type { Null, Bool, Number, String, Array, Object };

  Value();
  explicit Value(Type type, Location loc = {});
  ~Value();
  Value(const Value&);
  Value(Value&&) noexcept;
  Value& operator=(const Value&);
  Value& operator=(Value&&) noexcept;

  Type type() const { return type_; }
  /// Where the value starts (its first character).
  Location location() const { return loc_; }

  bool isNull() const { return type_ == Type::Null; }
  bool isBool() const { return type_ == Type::Bool; }
  bool isNumber() const { return type_ == Type::Number; }
  bool isString() const { return type_ == Type::String; }
  bool isArray() const { return type_ == Type::Array; }
  bool isObject() const { return type_ == Type::Object; }

  /// The value; asserts the type (a programmer error to ask for the wrong one).
  bool asBool() const;
  double asNumber() const;
  const std::string& asString() const;  ///< UTF-8
  /// Elements of an array.
  const std::vector<Value>& items() const;
  /// Members of an object, in the order written.
  const std::vector<Member>& members() const;
  /// The member of an object with that key, or nullptr (also for non-objects).
  const Value* find(const std::string& key) const;
  /// The member (key, key location, value) with that key, or nullptr.
  const Member* findMember(const std::string& key) const;
  /// Number of elements (array) or members (object); 0 otherwise.
  std::size_t size() const;

  // Construction (used by the parser and by tests).
  static Value makeBool(bool b, Location loc = {});
  static Value makeNumber(double n, Location loc = {});
  static Value makeString(std::string s, Location loc = {});
  void append(Value v);                                       ///< arrays only
  void addMember(std::string key, Location keyLoc, Value v);  ///< objects only

 private:
  Type type_ = Type::Null;
  Location loc_;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<Value> items_;
  std::vector<Member> members_;
};

/// One key/value pair of an object.
struct Member {
  std::string key;
  Location keyLocation;  ///< where the key's opening quote is
  Value value;
};

/// `s` in double quotes for a one-line message: control characters, quotes and
/// backslashes escaped as in JSON, and cut (with "...") after about 60 characters.
std::string quote(const std::string& s);

/// "null", "boolean", "number", "string", "array" or "object".
const char* typeName(Value::Type type);

/// The deepest nesting of arrays and objects the parser accepts.
constexpr int kMaxDepth = 200;

/// Parses a whole JSON text (an optional UTF-8 byte order mark is skipped). Throws
/// illum::InputError with a one-line `name:line:column: expected X, got Y` message on
/// malformed input, duplicate keys, nesting deeper than kMaxDepth, or trailing text.
Value parse(const std::string& text, const std::string& name = "<json>");

}  // namespace illum::json
