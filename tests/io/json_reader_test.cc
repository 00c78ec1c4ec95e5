#include "io/json_reader.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "io/json_writer.h"

namespace platebif {
namespace {

JsonValue Parsed(const std::string& text) {
  JsonValue value;
  std::string error;
  EXPECT_TRUE(ParseJson(text, &value, &error)) << "expected '" << text << "' to parse, got: " << error;
  return value;
}

std::string ErrorOf(const std::string& text) {
  JsonValue value;
  std::string error;
  EXPECT_FALSE(ParseJson(text, &value, &error)) << "expected '" << text << "' to be refused";
  return error;
}

TEST(JsonReader, ReadsEveryKindInDocumentOrder) {
  const JsonValue value = Parsed(" {\"b\": [1, -2.5e3, true, false, null], \"a\": {\"s\": \"x\"}, \"n\": 0} \n");
  ASSERT_TRUE(value.IsObject());
  ASSERT_EQ(value.Members().size(), 3u);
  EXPECT_EQ(value.Members()[0].first, "b") << "expected the document's key order";
  EXPECT_EQ(value.Members()[1].first, "a");
  const JsonValue* array = value.Find("b");
  ASSERT_NE(array, nullptr);
  ASSERT_EQ(array->Elements().size(), 5u);
  EXPECT_EQ(array->Elements()[0].AsNumber(0.0), 1.0);
  EXPECT_EQ(array->Elements()[1].AsNumber(0.0), -2500.0);
  EXPECT_TRUE(array->Elements()[2].AsBool(false));
  EXPECT_FALSE(array->Elements()[3].AsBool(true));
  EXPECT_TRUE(array->Elements()[4].IsNull());
  EXPECT_EQ(value.Find("a")->Find("s")->AsString(), "x");
  EXPECT_EQ(value.Find("n")->AsNumber(1.0), 0.0);
  EXPECT_EQ(value.Find("missing"), nullptr);
  EXPECT_EQ(array->Find("b"), nullptr) << "an array has no members";
}

TEST(JsonReader, AccessorsOfTheWrongKindGiveTheFallback) {
  const JsonValue value = Parsed("\"text\"");
  EXPECT_EQ(value.AsNumber(7.0), 7.0);
  EXPECT_TRUE(value.AsBool(true));
  EXPECT_TRUE(Parsed("1").AsString().empty());
}

TEST(JsonReader, DecodesEscapesAndUnicode) {
  const JsonValue value = Parsed(R"("q\" b\\ s\/ \b\f\n\r\t \u00e9 \u03d6 \ud83d\ude00")");
  EXPECT_EQ(value.AsString(), "q\" b\\ s/ \b\f\n\r\t \xC3\xA9 \xCF\x96 \xF0\x9F\x98\x80");
}

TEST(JsonReader, ReadsBackWhatJsonWriterWrites) {
  const double third = 1.0 / 3.0;
  std::ostringstream out;
  JsonWriter writer(&out);
  writer.BeginObject();
  writer.Field("third", third);
  writer.Field("nan", std::numeric_limits<double>::quiet_NaN());
  writer.Field("label", std::string("bif1+ \"quoted\"\n"));
  writer.Key("list");
  writer.BeginArray();
  writer.Integer(-3);
  writer.EndArray();
  writer.EndObject();
  const JsonValue value = Parsed(out.str());
  EXPECT_EQ(value.Find("third")->AsNumber(0.0), third) << "the shortest round-trip digits must read back exactly";
  EXPECT_TRUE(value.Find("nan")->IsNull()) << "the writer's null for NaN";
  EXPECT_EQ(value.Find("label")->AsString(), "bif1+ \"quoted\"\n");
  EXPECT_EQ(value.Find("list")->Elements().at(0).AsNumber(0.0), -3.0);
}

// The text written by hand: two-space indent, keys in the order written,
// shortest round-trip numbers, whole numbers without ".0", null for NaN.
TEST(JsonWriter, WritesTheDocumentedText) {
  std::ostringstream out;
  JsonWriter writer(&out);
  writer.BeginObject();
  writer.Field("z", 8.0);
  writer.Field("a", 0.3);
  writer.Field("m", -0.0);
  writer.Field("nan", std::numeric_limits<double>::quiet_NaN());
  writer.Key("empty");
  writer.BeginArray();
  writer.EndArray();
  writer.EndObject();
  EXPECT_EQ(out.str(), "{\n  \"z\": 8,\n  \"a\": 0.3,\n  \"m\": -0.0,\n  \"nan\": null,\n  \"empty\": []\n}\n");
}

// The line and column are counted by hand in each text; what follows them is
// nlohmann-json's description, without its echo of the offending token.
TEST(JsonReader, MalformedTextNamesLineColumnAndWhatWasExpected) {
  EXPECT_EQ(ErrorOf("{\n  \"a\" 1\n}"),
            "line 2, column 7: syntax error while parsing object separator - unexpected number literal; expected ':'");
  EXPECT_EQ(ErrorOf("[1, 2"),
            "line 1, column 6: syntax error while parsing array - unexpected end of input; expected ']'");
  EXPECT_EQ(ErrorOf("{\"a\": 1,}"),
            "line 1, column 9: syntax error while parsing object key - unexpected '}'; expected string literal");
  EXPECT_EQ(ErrorOf("\"open"),
            "line 1, column 6: syntax error while parsing value - invalid string: missing closing quote");
  EXPECT_EQ(ErrorOf("01"),
            "line 1, column 2: syntax error while parsing value - unexpected number literal; expected end of input");
  EXPECT_EQ(ErrorOf("1."),
            "line 1, column 3: syntax error while parsing value - invalid number; expected digit after '.'");
  EXPECT_EQ(ErrorOf("nan"), "line 1, column 2: syntax error while parsing value - invalid literal");
  EXPECT_EQ(
      ErrorOf(""),
      "line 1, column 1: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal");
  EXPECT_EQ(ErrorOf("\"\\x\""),
            "line 1, column 3: syntax error while parsing value - invalid string: forbidden character after backslash");
  EXPECT_EQ(ErrorOf("\"\\ud83d\""),
            "line 1, column 8: syntax error while parsing value - invalid string: surrogate "
            "U+D800..U+DBFF must be followed by U+DC00..U+DFFF");
  EXPECT_EQ(ErrorOf("{} {}"),
            "line 1, column 4: syntax error while parsing value - unexpected '{'; expected end of input");
}

TEST(JsonReader, DoesNotEchoAHostileToken) {
  const std::string error = ErrorOf("[\"" + std::string(100000, 'x'));
  EXPECT_LT(error.size(), 200u) << error.substr(0, 300);
}

TEST(JsonReader, RepeatedKeysAreKeptAndTheLastWins) {
  const JsonValue value = Parsed("{\"a\": 1, \"a\": 2}");
  ASSERT_EQ(value.Members().size(), 2u);
  EXPECT_EQ(value.Find("a")->AsNumber(0.0), 2.0);
}

// "schema" (docs/outputs.md): platebif/2 or absent is read; anything else is
// refused, naming the value.
TEST(JsonReader, SchemaProblemAcceptsPlatebif3Or2OrNoneAndNamesAnyOther) {
  EXPECT_EQ(SchemaProblem(Parsed("{\"schema\": \"platebif/3\"}")), "");
  EXPECT_EQ(SchemaProblem(Parsed("{\"schema\": \"platebif/2\"}")), "");
  EXPECT_EQ(SchemaProblem(Parsed("{\"a\": 1}")), "");
  EXPECT_EQ(SchemaProblem(Parsed("{\"schema\": \"platebif/4\"}")),
            "schema 'platebif/4' is not platebif/3 or platebif/2, the layouts this platebif reads (a file without "
            "\"schema\" is read as platebif/2)");
  EXPECT_EQ(SchemaProblem(Parsed("{\"schema\": 2}")).rfind("schema '(not a string)' is not platebif/3", 0), 0u);
}

TEST(JsonReader, RefusesNestingDeeperThan256Levels) {
  EXPECT_EQ(ErrorOf(std::string(300, '[') + std::string(300, ']')),
            "line 1, column 258: expected at most 256 nested levels");
  Parsed(std::string(200, '[') + std::string(200, ']'));
}

}  // namespace
}  // namespace platebif
