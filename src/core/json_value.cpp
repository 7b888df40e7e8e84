// The located JSON reader of json_value.h: a recursive-descent parser of RFC 8259 that
// tracks line and column (1-based, in code points) as it consumes the text.

#include "core/json_value.h"

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unordered_map>
#include <utility>

#include "illum/error.h"

namespace illum::json {

std::string formatLocation(const std::string& name, Location loc) {
  return name + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.column);
}

const char* typeName(Value::Type type) {
  switch (type) {
    case Value::Type::Null:
      return "null";
    case Value::Type::Bool:
      return "boolean";
    case Value::Type::Number:
      return "number";
    case Value::Type::String:
      return "string";
    case Value::Type::Array:
      return "array";
    case Value::Type::Object:
      return "object";
  }
  return "?";
}

std::string quote(const std::string& s) {
  constexpr std::size_t kMax = 60;
  std::string out = "\"";
  std::size_t chars = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if ((c & 0xC0u) != 0x80u && ++chars > kMax) {
      out += "...";
      break;
    }
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c == 0x7F) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

// --- Value -------------------------------------------------------------------------------

Value::Value() = default;
Value::Value(Type type, Location loc) : type_(type), loc_(loc) {}
Value::~Value() = default;
Value::Value(const Value&) = default;
Value::Value(Value&&) noexcept = default;
Value& Value::operator=(const Value&) = default;
Value& Value::operator=(Value&&) noexcept = default;

bool Value::asBool() const {
  assert(type_ == Type::Bool && "json::Value::asBool on a non-boolean");
  return bool_;
}

double Value::asNumber() const {
  assert(type_ == Type::Number && "json::Value::asNumber on a non-number");
  return number_;
}

const std::string& Value::asString() const {
  assert(type_ == Type::String && "json::Value::asString on a non-string");
  return string_;
}

const std::vector<Value>& Value::items() const {
  assert(type_ == Type::Array && "json::Value::items on a non-array");
  return items_;
}

const std::vector<Member>& Value::members() const {
  assert(type_ == Type::Object && "json::Value::members on a non-object");
  return members_;
}

const Member* Value::findMember(const std::string& key) const {
  if (type_ != Type::Object) return nullptr;
  for (const Member& m : members_)
    if (m.key == key) return &m;
  return nullptr;
}

const Value* Value::find(const std::string& key) const {
  const Member* m = findMember(key);
  return m ? &m->value : nullptr;
}

std::size_t Value::size() const {
  if (type_ == Type::Array) return items_.size();
  if (type_ == Type::Object) return members_.size();
  return 0;
}

Value Value::makeBool(bool b, Location loc) {
  Value v(Type::Bool, loc);
  v.bool_ = b;
  return v;
}

Value Value::makeNumber(double n, Location loc) {
  Value v(Type::Number, loc);
  v.number_ = n;
  return v;
}

Value Value::makeString(std::string s, Location loc) {
  Value v(Type::String, loc);
  v.string_ = std::move(s);
  return v;
}

void Value::append(Value v) {
  assert(type_ == Type::Array && "json::Value::append on a non-array");
  items_.push_back(std::move(v));
}

void Value::addMember(std::string key, Location keyLoc, Value v) {
  assert(type_ == Type::Object && "json::Value::addMember on a non-object");
  members_.push_back(Member{std::move(key), keyLoc, std::move(v)});
}

// --- Parser ------------------------------------------------------------------------------

namespace {

std::string hex2(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", static_cast<unsigned>(c));
  return buf;
}

std::string hex4(unsigned u) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "%04X", u);
  return buf;
}

// Length of the UTF-8 sequence starting at s[i] if it is well formed (RFC 3629: no
// overlong forms, no surrogates, at most U+10FFFF), else 0.
std::size_t utf8Length(const std::string& s, std::size_t i) {
  const auto byte = [&](std::size_t k) -> unsigned {
    return k < s.size() ? static_cast<unsigned char>(s[k]) : 0u;
  };
  const unsigned c = byte(i);
  const auto cont = [&](std::size_t k) { return (byte(k) & 0xC0u) == 0x80u; };
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) return cont(i + 1) ? 2 : 0;
  if (c >= 0xE0 && c <= 0xEF) {
    const unsigned c1 = byte(i + 1);
    if (c == 0xE0 && c1 < 0xA0) return 0;   // overlong
    if (c == 0xED && c1 >= 0xA0) return 0;  // UTF-16 surrogate
    return cont(i + 1) && cont(i + 2) ? 3 : 0;
  }
  if (c >= 0xF0 && c <= 0xF4) {
    const unsigned c1 = byte(i + 1);
    if (c == 0xF0 && c1 < 0x90) return 0;   // overlong
    if (c == 0xF4 && c1 >= 0x90) return 0;  // above U+10FFFF
    return cont(i + 1) && cont(i + 2) && cont(i + 3) ? 4 : 0;
  }
  return 0;
}

void appendUtf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isWordChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || isDigit(c) || c == '_';
}

class Parser {
 public:
  Parser(const std::string& text, const std::string& name) : s_(text), name_(name) {}

  Value parseDocument() {
    // RFC 8259 §8.1: a parser may ignore a leading byte order mark.
    if (s_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;
    skipSpace();
    Value v = parseValue(0, "expected a JSON value");
    skipSpace();
    if (pos_ < s_.size())
      fail(here(), "expected end of input after the JSON value, got " + describeHere());
    return v;
  }

 private:
  const std::string& s_;
  const std::string& name_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;

  [[noreturn]] void fail(Location loc, const std::string& message) const {
    throw InputError(formatLocation(name_, loc) + ": " + message);
  }

  Location here() const { return Location{line_, column_}; }
  bool atEnd() const { return pos_ >= s_.size(); }
  char peek() const { return atEnd() ? '\0' : s_[pos_]; }

  // Consumes one byte, keeping line and column (code points) up to date.
  void advance() {
    const unsigned char c = static_cast<unsigned char>(s_[pos_++]);
    if (c == '\n') {
      ++line_;
      column_ = 1;
    } else if ((c & 0xC0u) != 0x80u) {
      ++column_;
    }
  }
  void advance(std::size_t n) {
    for (std::size_t k = 0; k < n && !atEnd(); ++k) advance();
  }

  void skipSpace() {
    while (!atEnd()) {
      const char c = s_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r')
        advance();
      else
        break;
    }
  }

  // A short description of what stands at the current position, for "got ..." messages.
  std::string describeHere() const {
    if (atEnd()) return "end of input";
    const unsigned char c = static_cast<unsigned char>(s_[pos_]);
    if (c == '\n') return "newline";
    if (c == '\r') return "carriage return";
    if (c == '\t') return "tab";
    if (c < 0x20 || c == 0x7F) return "control character U+" + hex4(c);
    if (isWordChar(static_cast<char>(c))) {
      std::size_t end = pos_;
      while (end < s_.size() && end - pos_ < 24 && isWordChar(s_[end])) ++end;
      return "'" + s_.substr(pos_, end - pos_) + "'";
    }
    if (c < 0x80) return "'" + std::string(1, static_cast<char>(c)) + "'";
    const std::size_t n = utf8Length(s_, pos_);
    if (n == 0) return "invalid UTF-8 byte " + hex2(c);
    return "'" + s_.substr(pos_, n) + "'";
  }

  Value parseValue(int depth, const char* expectation) {
    const Location loc = here();
    switch (peek()) {
      case '{':
        return parseObject(depth + 1);
      case '[':
        return parseArray(depth + 1);
      case '"':
        return Value::makeString(parseString(), loc);
      case '-':
      case '0':
      case '1':
      case '2':
      case '3':
      case '4':
      case '5':
      case '6':
      case '7':
      case '8':
      case '9':
        return parseNumber();
      default:
        break;
    }
    if (matchWord("true")) return Value::makeBool(true, loc);
    if (matchWord("false")) return Value::makeBool(false, loc);
    if (matchWord("null")) return Value(Value::Type::Null, loc);
    fail(loc, std::string(expectation) + ", got " + describeHere());
  }

  // Consumes `word` if it stands here as a whole word.
  bool matchWord(const char* word) {
    const std::size_t n = std::char_traits<char>::length(word);
    if (s_.compare(pos_, n, word) != 0) return false;
    if (pos_ + n < s_.size() && isWordChar(s_[pos_ + n])) return false;
    advance(n);
    return true;
  }

  void checkDepth(int depth, Location loc) const {
    if (depth > kMaxDepth)
      fail(loc, "nesting deeper than " + std::to_string(kMaxDepth) + " arrays and objects");
  }

  Value parseArray(int depth) {
    const Location loc = here();
    checkDepth(depth, loc);
    advance();  // '['
    Value array(Value::Type::Array, loc);
    skipSpace();
    if (peek() == ']') {
      advance();
      return array;
    }
    array.append(parseValue(depth, "expected a JSON value or ']'"));
    for (;;) {
      skipSpace();
      if (peek() == ']') {
        advance();
        return array;
      }
      if (peek() != ',')
        fail(here(), "expected ',' or ']' after an array element, got " + describeHere());
      advance();
      skipSpace();
      array.append(parseValue(depth, "expected a JSON value after ','"));
    }
  }

  Value parseObject(int depth) {
    const Location loc = here();
    checkDepth(depth, loc);
    advance();  // '{'
    Value object(Value::Type::Object, loc);
    std::unordered_map<std::string, Location> seen;
    skipSpace();
    if (peek() == '}') {
      advance();
      return object;
    }
    const char* keyExpectation = "expected '\"' to start a key or '}'";
    for (;;) {
      if (peek() != '"') fail(here(), std::string(keyExpectation) + ", got " + describeHere());
      const Location keyLoc = here();
      std::string key = parseString();
      const auto [it, fresh] = seen.emplace(key, keyLoc);
      if (!fresh)
        fail(keyLoc, "duplicate key " + quote(key) + " (first at " +
                         std::to_string(it->second.line) + ":" + std::to_string(it->second.column) +
                         ")");
      skipSpace();
      if (peek() != ':')
        fail(here(), "expected ':' after key " + quote(key) + ", got " + describeHere());
      advance();
      skipSpace();
      Value v = parseValue(depth, "expected a JSON value after ':'");
      skipSpace();
      if (peek() == '}') {
        advance();
        object.addMember(std::move(key), keyLoc, std::move(v));
        return object;
      }
      if (peek() != ',')
        fail(here(),
             "expected ',' or '}' after the value of " + quote(key) + ", got " + describeHere());
      object.addMember(std::move(key), keyLoc, std::move(v));
      advance();
      skipSpace();
      keyExpectation = "expected '\"' to start a key after ','";
    }
  }

  // Four hex digits of a \u escape, at the current position.
  unsigned parseHex4() {
    unsigned u = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = peek();
      unsigned d;
      if (c >= '0' && c <= '9')
        d = static_cast<unsigned>(c - '0');
      else if (c >= 'a' && c <= 'f')
        d = static_cast<unsigned>(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F')
        d = static_cast<unsigned>(c - 'A' + 10);
      else
        fail(here(), "expected 4 hex digits after \\u, got " + describeHere());
      u = u * 16 + d;
      advance();
    }
    return u;
  }

  std::string parseString() {
    advance();  // opening quote
    std::string out;
    for (;;) {
      if (atEnd()) fail(here(), "expected '\"' to end the string, got end of input");
      const unsigned char c = static_cast<unsigned char>(s_[pos_]);
      if (c == '"') {
        advance();
        return out;
      }
      if (c < 0x20) fail(here(), "expected '\"' to end the string, got " + describeHere());
      if (c == '\\') {
        const Location escLoc = here();
        advance();
        const char e = peek();
        switch (e) {
          case '"':
            out += '"';
            break;
          case '\\':
            out += '\\';
            break;
          case '/':
            out += '/';
            break;
          case 'b':
            out += '\b';
            break;
          case 'f':
            out += '\f';
            break;
          case 'n':
            out += '\n';
            break;
          case 'r':
            out += '\r';
            break;
          case 't':
            out += '\t';
            break;
          case 'u': {
            advance();
            std::uint32_t cp = parseHex4();
            if (cp >= 0xDC00 && cp <= 0xDFFF)
              fail(escLoc, "unpaired low surrogate \\u" + hex4(cp) + " in string");
            if (cp >= 0xD800 && cp <= 0xDBFF) {
              if (s_.compare(pos_, 2, "\\u") != 0)
                fail(here(), "expected a low surrogate \\uDC00-\\uDFFF after \\u" + hex4(cp) +
                                 ", got " + describeHere());
              const Location lowLoc = here();
              advance(2);
              const std::uint32_t low = parseHex4();
              if (low < 0xDC00 || low > 0xDFFF)
                fail(lowLoc, "expected a low surrogate \\uDC00-\\uDFFF after \\u" + hex4(cp) +
                                 ", got \\u" + hex4(low));
              cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
            }
            appendUtf8(out, cp);
            continue;  // parseHex4 consumed the digits
          }
          default:
            fail(escLoc,
                 "expected an escape (one of \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\uXXXX) after "
                 "'\\', got " +
                     describeHere());
        }
        advance();
        continue;
      }
      const std::size_t n = utf8Length(s_, pos_);
      if (n == 0) fail(here(), "invalid UTF-8 byte " + hex2(c) + " in string");
      out.append(s_, pos_, n);
      advance(n);
    }
  }

  Value parseNumber() {
    const Location loc = here();
    const std::size_t start = pos_;
    if (peek() == '-') advance();
    if (peek() == '0') {
      advance();
      if (isDigit(peek())) fail(loc, "numbers must not have leading zeros");
    } else if (isDigit(peek())) {
      while (isDigit(peek())) advance();
    } else {
      fail(here(), "expected a digit after '-', got " + describeHere());
    }
    if (peek() == '.') {
      advance();
      if (!isDigit(peek())) fail(here(), "expected a digit after '.', got " + describeHere());
      while (isDigit(peek())) advance();
    }
    bool negativeExponent = false;
    if (peek() == 'e' || peek() == 'E') {
      advance();
      if (peek() == '+' || peek() == '-') {
        negativeExponent = peek() == '-';
        advance();
      }
      if (!isDigit(peek())) fail(here(), "expected a digit in the exponent, got " + describeHere());
      while (isDigit(peek())) advance();
    }
    const char* first = s_.data() + start;
    const char* last = s_.data() + pos_;
    double value = 0.0;
    const auto result = toDouble(first, last, value);
    if (result.ec == std::errc::result_out_of_range) {
      // Either too large (an error: it would be infinite) or too small (it is zero).
      if (tooLarge(first, last, negativeExponent))
        fail(loc, "number " + std::string(first, std::min<std::size_t>(last - first, 40)) +
                      " is out of range");
      value = *first == '-' ? -0.0 : 0.0;
    } else if (result.ec != std::errc() || result.ptr != last || !std::isfinite(value)) {
      fail(loc, "number " + std::string(first, last) + " is out of range");
    }
    return Value::makeNumber(value, loc);
  }

  // std::from_chars for a double where the standard library has it; libc++ before 17 (the
  // emscripten of Debian 12) has none, and strtod reads the same literal there: the grammar is
  // checked above, and a WebAssembly program runs in the "C" locale. Both round correctly and
  // report ERANGE (out of range) for literals too large or too small for a normal double.
  static std::from_chars_result toDouble(const char* first, const char* last, double& value) {
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
    return std::from_chars(first, last, value);
#else
    const std::string copy(first, last);
    char* end = nullptr;
    errno = 0;
    value = std::strtod(copy.c_str(), &end);
    std::from_chars_result r{first + (end - copy.c_str()), std::errc()};
    if (errno == ERANGE) r.ec = std::errc::result_out_of_range;
    return r;
#endif
  }

  // For a literal that from_chars reports out of range: whether its magnitude is huge
  // (decimal exponent of its first significant digit > 0) rather than tiny.
  static bool tooLarge(const char* first, const char* last, bool negativeExponent) {
    const char* p = first;
    if (*p == '-') ++p;
    long long position = -1;  // decimal exponent of the first non-zero digit
    bool found = false;
    for (; p < last && isDigit(*p); ++p) {
      if (!found && *p != '0') {
        found = true;
        position = 0;
      } else if (found) {
        ++position;
      }
    }
    if (p < last && *p == '.') {
      ++p;
      long long k = 0;
      for (; p < last && isDigit(*p); ++p) {
        ++k;
        if (!found && *p != '0') {
          found = true;
          position = -k;
        }
      }
    }
    if (!found) return false;  // zero
    long long exponent = 0;
    if (p < last && (*p == 'e' || *p == 'E')) {
      ++p;
      if (p < last && (*p == '+' || *p == '-')) ++p;
      for (; p < last && isDigit(*p); ++p)
        if (exponent < 1000000000LL) exponent = exponent * 10 + (*p - '0');
      if (negativeExponent) exponent = -exponent;
    }
    return position + exponent > 0;
  }
};

}  // namespace

Value parse(const std::string& text, const std::string& name) {
  return Parser(text, name).parseDocument();
}

}  // namespace illum::json
