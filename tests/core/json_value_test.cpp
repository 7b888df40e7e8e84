// The located JSON reader: values, escapes, source locations, and the location and wording
// of every syntax error.

#include "core/json_value.h"

#include <gtest/gtest.h>

#include <string>

#include "illum/error.h"

namespace illum::json {
namespace {

// The message of the InputError that parsing `text` throws ("" if none).
std::string errorOf(const std::string& text) {
  try {
    parse(text, "t.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Asserts that parsing fails at line:col with a message containing `part`.
void expectError(const std::string& text, int line, int col, const std::string& part) {
  const std::string msg = errorOf(text);
  const std::string prefix = "t.json:" + std::to_string(line) + ":" + std::to_string(col) + ": ";
  EXPECT_EQ(msg.rfind(prefix, 0), 0u) << "text: " << text << "\nmessage: " << msg;
  EXPECT_NE(msg.find(part), std::string::npos) << "text: " << text << "\nmessage: " << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
}

TEST(JsonValue, Scalars) {
  EXPECT_TRUE(parse("null").isNull());
  EXPECT_TRUE(parse("true").asBool());
  EXPECT_FALSE(parse(" false ").asBool());
  EXPECT_EQ(parse("42").asNumber(), 42.0);
  EXPECT_EQ(parse("-0").asNumber(), 0.0);
  EXPECT_EQ(parse("-1.5e2").asNumber(), -150.0);
  EXPECT_EQ(parse("2.5E-1").asNumber(), 0.25);
  EXPECT_EQ(parse("1e+2").asNumber(), 100.0);
  EXPECT_EQ(parse("0.1").asNumber(), 0.1);
  EXPECT_EQ(parse("1e-400").asNumber(), 0.0);  // underflows to zero, not an error
  EXPECT_EQ(parse("\"hi\"").asString(), "hi");
  EXPECT_EQ(parse("\"\"").asString(), "");
}

TEST(JsonValue, TypeNames) {
  EXPECT_STREQ(typeName(parse("null").type()), "null");
  EXPECT_STREQ(typeName(parse("true").type()), "boolean");
  EXPECT_STREQ(typeName(parse("1").type()), "number");
  EXPECT_STREQ(typeName(parse("\"a\"").type()), "string");
  EXPECT_STREQ(typeName(parse("[]").type()), "array");
  EXPECT_STREQ(typeName(parse("{}").type()), "object");
}

TEST(JsonValue, Escapes) {
  EXPECT_EQ(parse(R"("a\"b\\c\/d\be\ff\ng\rh\ti")").asString(), "a\"b\\c/d\be\ff\ng\rh\ti");
  EXPECT_EQ(parse(R"("\u0041\u00e9\u20AC")").asString(), "A\xC3\xA9\xE2\x82\xAC");  // A é €
  EXPECT_EQ(parse(R"("\uD83D\uDE00")").asString(), "\xF0\x9F\x98\x80");             // 😀
  EXPECT_EQ(parse(R"("\u0000")").asString(), std::string(1, '\0'));
  EXPECT_EQ(parse("\"caf\xC3\xA9\"").asString(), "caf\xC3\xA9");  // raw UTF-8 kept
}

TEST(JsonValue, ArraysAndObjectsKeepOrder) {
  const Value v = parse(R"({"z": [1, [2, 3], {}], "a": {"k": null}, "m": "s"})");
  ASSERT_TRUE(v.isObject());
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v.members()[0].key, "z");
  EXPECT_EQ(v.members()[1].key, "a");
  EXPECT_EQ(v.members()[2].key, "m");
  const Value* z = v.find("z");
  ASSERT_NE(z, nullptr);
  ASSERT_EQ(z->items().size(), 3u);
  EXPECT_EQ(z->items()[0].asNumber(), 1.0);
  EXPECT_EQ(z->items()[1].items()[1].asNumber(), 3.0);
  EXPECT_TRUE(z->items()[2].isObject());
  EXPECT_TRUE(v.find("a")->find("k")->isNull());
  EXPECT_EQ(v.find("missing"), nullptr);
  EXPECT_EQ(z->find("x"), nullptr);  // find on a non-object
  EXPECT_EQ(parse("[]").size(), 0u);
}

TEST(JsonValue, LocationsOfValuesAndKeys) {
  const std::string text =
      "{\n"
      "  \"a\": 1,\n"
      "  \"b\": [true,\n"
      "\t\"x\", null],\n"
      "  \"c\": {\"d\": -2.5}\n"
      "}";
  const Value v = parse(text);
  EXPECT_EQ(v.location().line, 1);
  EXPECT_EQ(v.location().column, 1);
  const Member* a = v.findMember("a");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->keyLocation.line, 2);
  EXPECT_EQ(a->keyLocation.column, 3);
  EXPECT_EQ(a->value.location().line, 2);
  EXPECT_EQ(a->value.location().column, 8);
  const Value& b = *v.find("b");
  EXPECT_EQ(b.location().line, 3);
  EXPECT_EQ(b.location().column, 8);
  EXPECT_EQ(b.items()[0].location().column, 9);
  EXPECT_EQ(b.items()[1].location().line, 4);
  EXPECT_EQ(b.items()[1].location().column, 2);  // a tab counts as one column
  EXPECT_EQ(b.items()[2].location().column, 7);
  const Member* d = v.find("c")->findMember("d");
  EXPECT_EQ(d->keyLocation.line, 5);
  EXPECT_EQ(d->keyLocation.column, 9);
  EXPECT_EQ(d->value.location().column, 14);
}

TEST(JsonValue, ColumnsCountCodePoints) {
  // [1 "2 é3 😀4 "5 ,6 space7 then 7 at column 8: "é" is two bytes and "😀" four, one column each.
  const Value v = parse("[\"\xC3\xA9\xF0\x9F\x98\x80\", 7]");
  EXPECT_EQ(v.items()[1].location().column, 8);
}

TEST(JsonValue, ByteOrderMarkIsSkipped) {
  const Value v = parse("\xEF\xBB\xBF{\"a\": 1}");
  EXPECT_EQ(v.find("a")->asNumber(), 1.0);
  EXPECT_EQ(v.location().column, 1);
}

TEST(JsonValue, FormatLocation) {
  EXPECT_EQ(formatLocation("scene.json", Location{12, 5}), "scene.json:12:5");
}

TEST(JsonValue, QuoteKeepsMessagesOnOneLine) {
  EXPECT_EQ(quote("radius"), "\"radius\"");
  EXPECT_EQ(quote("a\nb\t\"c\"\\\x01"), "\"a\\nb\\t\\\"c\\\"\\\\\\u0001\"");
  EXPECT_EQ(quote(std::string(100, 'x')), "\"" + std::string(60, 'x') + "...\"");
  expectError("{\"a\\nb\": 1, \"a\\nb\": 2}", 1, 13, "duplicate key \"a\\nb\"");
}

TEST(JsonValueErrors, Empty) {
  expectError("", 1, 1, "expected a JSON value, got end of input");
  expectError("  \n  ", 2, 3, "got end of input");
}

TEST(JsonValueErrors, BadTokens) {
  expectError("{\"a\": tru}", 1, 7, "expected a JSON value after ':', got 'tru'");
  expectError("{\"a\": True}", 1, 7, "got 'True'");
  expectError("[nulls]", 1, 2, "got 'nulls'");
  expectError("{\"a\": 'x'}", 1, 7, "got '''");
  expectError("@", 1, 1, "expected a JSON value, got '@'");
  expectError("[1, \xC3\xA9]", 1, 5, "got '\xC3\xA9'");
  expectError("[\xFF]", 1, 2, "invalid UTF-8 byte 0xFF");
}

TEST(JsonValueErrors, Arrays) {
  expectError("[1 2]", 1, 4, "expected ',' or ']' after an array element, got '2'");
  expectError("[1,]", 1, 4, "expected a JSON value after ',', got ']'");
  expectError("[", 1, 2, "expected a JSON value or ']', got end of input");
  expectError("[1,\n  2", 2, 4, "expected ',' or ']' after an array element, got end of input");
}

TEST(JsonValueErrors, Objects) {
  expectError("{\"a\" 1}", 1, 6, "expected ':' after key \"a\", got '1'");
  expectError("{\"a\": 1 \"b\": 2}", 1, 9,
              "expected ',' or '}' after the value of \"a\", got '\"'");
  expectError("{\"a\": 1,}", 1, 9, "expected '\"' to start a key after ',', got '}'");
  expectError("{a: 1}", 1, 2, "expected '\"' to start a key or '}', got 'a'");
  expectError("{\"a\":}", 1, 6, "expected a JSON value after ':', got '}'");
  expectError("{", 1, 2, "got end of input");
}

TEST(JsonValueErrors, DuplicateKeys) {
  expectError("{\"a\": 1,\n \"b\": 2,\n \"a\": 3}", 3, 2, "duplicate key \"a\" (first at 1:2)");
}

TEST(JsonValueErrors, Strings) {
  expectError("\"abc", 1, 5, "expected '\"' to end the string, got end of input");
  expectError("[\"ab\ncd\"]", 1, 5, "expected '\"' to end the string, got newline");
  expectError("\"a\tb\"", 1, 3, "got tab");
  expectError("\"a\x01\"", 1, 3, "got control character U+0001");
  expectError("\"a\\qb\"", 1, 3, "expected an escape");
  expectError("\"a\\u12G4\"", 1, 7, "expected 4 hex digits after \\u, got 'G4'");
  expectError("\"\\uDE00\"", 1, 2, "unpaired low surrogate \\uDE00");
  expectError("\"\\uD83Dx\"", 1, 8, "expected a low surrogate");
  expectError("\"\\uD83D\\u0041\"", 1, 8, "got \\u0041");
  expectError("\"\xC3\x28\"", 1, 2, "invalid UTF-8 byte 0xC3 in string");
  expectError("\"\xED\xA0\x80\"", 1, 2, "invalid UTF-8");  // encoded surrogate
  expectError("\"\xC0\xAF\"", 1, 2, "invalid UTF-8");      // overlong
}

TEST(JsonValueErrors, Numbers) {
  expectError("[01]", 1, 2, "leading zeros");
  expectError("[-]", 1, 3, "expected a digit after '-', got ']'");
  expectError("[1.]", 1, 4, "expected a digit after '.', got ']'");
  expectError("[.5]", 1, 2, "expected a JSON value or ']', got '.'");
  expectError("[1e]", 1, 4, "expected a digit in the exponent, got ']'");
  expectError("[1e+]", 1, 5, "expected a digit in the exponent");
  expectError("[+1]", 1, 2, "got '+'");
  expectError("[1, 1e999]", 1, 5, "number 1e999 is out of range");
  expectError("[-1e400]", 1, 2, "out of range");
  expectError("[NaN]", 1, 2, "got 'NaN'");
  expectError("[Infinity]", 1, 2, "got 'Infinity'");
}

TEST(JsonValueErrors, TrailingText) {
  expectError("{} x", 1, 4, "expected end of input after the JSON value, got 'x'");
  expectError("1 2", 1, 3, "got '2'");
  expectError("{}\n}", 2, 1, "got '}'");
}

TEST(JsonValueErrors, Depth) {
  const std::string ok = std::string(kMaxDepth, '[') + std::string(kMaxDepth, ']');
  EXPECT_NO_THROW(parse(ok));
  const std::string deep = std::string(kMaxDepth + 1, '[') + std::string(kMaxDepth + 1, ']');
  expectError(deep, 1, kMaxDepth + 1, "nesting deeper than 200");
  // Far deeper than the stack would allow without the limit.
  EXPECT_THROW(parse(std::string(1000000, '[')), InputError);
  std::string objects;
  for (int i = 0; i < kMaxDepth + 1; ++i) objects += "{\"a\":";
  expectError(objects, 1, 5 * kMaxDepth + 1, "nesting deeper");
}

}  // namespace
}  // namespace illum::json
