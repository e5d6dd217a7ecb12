#include <gtest/gtest.h>

#include <charconv>
#include <fstream>

#include "scene/json.h"
#include "scene/json_reader.h"

namespace prisme::json {
namespace {

std::unique_ptr<Document> parse(std::string_view text) {
  return Document::parse(std::string(text), "scene.json");
}

template <typename F>
std::string thrown(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

std::string parseError(std::string_view text) {
  return thrown([&] { parse(text); });
}

// The "file:line:col: error: message" line, without the quoted source and caret.
std::string headline(const std::string& message) {
  return message.substr(0, message.find('\n'));
}

// Canonical compact JSON, to check that parsing loses nothing.
std::string dump(const Value& v) {
  if (v.isArray() || v.isObject()) {
    std::string s(1, v.isArray() ? '[' : '{');
    for (size_t i = 0; i < v.size(); ++i) {
      if (i > 0) s += ',';
      if (v.isArray()) s += dump(v[i]);
      if (v.isObject()) s += '"' + v.members()[i].key + "\":" + dump(v.members()[i].value);
    }
    return s + (v.isArray() ? ']' : '}');
  }
  char buf[32];
  if (v.isNumber()) return std::string(buf, std::to_chars(buf, buf + 32, v.asNumber()).ptr);
  if (v.isString()) return '"' + v.asString() + '"';
  return v.isNull() ? "null" : v.asBool() ? "true" : "false";
}

TEST(JsonParse, ValuesAndNestingRoundTripInMemberOrder) {
  const char* text =
      R"({"z":1,"a":[true,false,null,-0.5,1e+300,"hé"],"m":{"x":{},"y":[[]]},"b":"é"})";
  auto doc = parse(text);
  EXPECT_EQ(dump(doc->root()), text);
  const Value& root = doc->root();
  EXPECT_EQ(root.members()[0].key, "z");  // file order, not sorted
  EXPECT_EQ(root.size(), 4u);
  EXPECT_EQ((*root.find("a"))[3].asNumber(), -0.5);
  EXPECT_TRUE((*root.find("a"))[2].isNull());
  EXPECT_TRUE(root.find("m")->find("x")->isObject());
  EXPECT_EQ(root.find("missing"), nullptr);
  EXPECT_EQ(root.find("z")->find("z"), nullptr);  // find on a non-object is absent, not UB
  EXPECT_EQ(root.find("z")->doc(), doc.get());
}

TEST(JsonParse, NumbersFollowRfc8259) {
  auto doc = parse("[0, -0, 12, 1.25, 2E3, 2e-3, 5e+1, 123456789012, 1e-400]");
  std::vector<double> expected{0, -0.0, 12, 1.25, 2000, 0.002, 50, 123456789012.0, 0};
  for (size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(doc->root()[i].asNumber(), expected[i]) << i;
  EXPECT_TRUE(std::signbit(doc->root()[1].asNumber()));
}

TEST(JsonParse, EscapesIncludingUnicodeAndSurrogatePairsBecomeUtf8) {
  auto doc =
      parse(R"(["\" \\ \/ \b \f \n \r \t", "\u0041\u00e9\u20ac", "\ud83d\ude00", "\u0000"])");
  EXPECT_EQ(doc->root()[0].asString(), "\" \\ / \b \f \n \r \t");
  EXPECT_EQ(doc->root()[1].asString(), "A\xC3\xA9\xE2\x82\xAC");
  EXPECT_EQ(doc->root()[2].asString(), "\xF0\x9F\x98\x80");  // U+1F600
  EXPECT_EQ(doc->root()[3].asString(), std::string(1, '\0'));
}

TEST(JsonParse, CommentsAndByteOrderMarkAreWhitespace) {
  auto doc = parse("// scene\n{ /* a\n b */ \"spp\": /**/ 16 // samples\n}\n// end");
  EXPECT_EQ(doc->root().find("spp")->asNumber(), 16);
  EXPECT_EQ(doc->root().find("spp")->line(), 3);
  EXPECT_EQ(parseError("{\"a\": \"// not a comment\"}"), "no error");
  EXPECT_EQ(parse("\xEF\xBB\xBF[7]")->root()[0].column(), 2);  // a byte order mark is no column
}

TEST(JsonLocation, ValuesAndKeysKnowLineAndColumnInAMultiLineDocument) {
  auto doc = parse(
      "{\n  \"camera\": {\n    \"fov\": 45,\n\t\"eye\": [0, 1, 2]\n  },\n"
      "  \"name\": \"test\"\n}\n");
  const Value& root = doc->root();
  const Member& camera = root.members()[0];
  EXPECT_EQ(std::pair(root.line(), root.column()), std::pair(1, 1));
  EXPECT_EQ(std::pair(camera.keyLine, camera.keyColumn), std::pair(2, 3));
  EXPECT_EQ(std::pair(camera.value.line(), camera.value.column()), std::pair(2, 13));
  const Member& fov = camera.value.members()[0];
  EXPECT_EQ(std::pair(fov.keyLine, fov.keyColumn), std::pair(3, 5));
  EXPECT_EQ(std::pair(fov.value.line(), fov.value.column()), std::pair(3, 12));
  const Member& eye = camera.value.members()[1];  // the tab counts as one column
  EXPECT_EQ(std::pair(eye.keyLine, eye.keyColumn), std::pair(4, 2));
  EXPECT_EQ(std::pair(eye.value.line(), eye.value.column()), std::pair(4, 9));
  EXPECT_EQ(std::pair(eye.value[2].line(), eye.value[2].column()), std::pair(4, 16));
  EXPECT_EQ(std::pair(root.find("name")->line(), root.find("name")->column()), std::pair(6, 11));

  EXPECT_EQ(
      std::string(eye.value[2].error("bad").what()),
      "scene.json:4:16: error: bad\n  \t\"eye\": [0, 1, 2]\n  \t" + std::string(14, ' ') + "^");
  EXPECT_EQ(std::string(camera.value.keyError("fov", "no fov").what()),
            "scene.json:3:5: error: no fov\n      \"fov\": 45,\n      ^");
}

TEST(JsonLocation, ColumnsCountUtf8CharactersAndCrLfIsOneLineEnd) {
  EXPECT_EQ(parse("{\"\xC3\xA9\": 1}")->root().members()[0].value.column(), 7);
  EXPECT_EQ(parseError("{\r\n  \"a\": tru\r\n}"),
            "scene.json:2:8: error: expected a value, found 'tru'\n    \"a\": tru\n         ^");
}

TEST(JsonLocation, AccessorsOnTheWrongTypeNameExpectedAndFound) {
  auto doc = parse("[\"x\", 3]");
  EXPECT_EQ(headline(thrown([&] { doc->root()[0].asNumber(); })),
            "scene.json:1:2: error: expected a number, found a string");
  EXPECT_EQ(headline(thrown([&] { doc->root()[1].members(); })),
            "scene.json:1:7: error: expected an object, found 3");
  EXPECT_EQ(headline(thrown([&] { doc->root()[2]; })),
            "scene.json:1:1: error: index 2 is out of range for an array of 2 elements");
}

TEST(JsonParseError, UnterminatedStringPointsAtTheOpeningQuote) {
  EXPECT_EQ(parseError("{\"name\": \"glass}\n"),
            "scene.json:1:10: error: unterminated string; missing closing '\"'\n"
            "  {\"name\": \"glass}\n           ^");
  EXPECT_EQ(headline(parseError("[\n \"ab")),
            "scene.json:2:2: error: unterminated string; missing closing '\"'");
}

TEST(JsonParseError, TrailingCommaPointsAtTheComma) {
  EXPECT_EQ(parseError("[1, 2,\n]"),
            "scene.json:1:6: error: trailing comma in array; JSON allows no comma before ']'\n"
            "  [1, 2,\n       ^");
  EXPECT_EQ(headline(parseError("{\"a\": 1, }")),
            "scene.json:1:8: error: trailing comma in object; JSON allows no comma before '}'");
}

TEST(JsonParseError, EndOfInputPointsJustAfterTheLastTokenAndNamesTheOpenBracket) {
  EXPECT_EQ(parseError("{\"a\": [1, 2\n\n// comment\n"),
            "scene.json:1:12: error: unexpected end of input; expected ',' or ']'; the array "
            "opened at line 1, column 7 is never closed\n  {\"a\": [1, 2\n             ^");
  EXPECT_EQ(parseError(""), "scene.json:1:1: error: unexpected end of input; expected a value");
  EXPECT_EQ(headline(parseError("{\"a\":")),
            "scene.json:1:6: error: unexpected end of input; expected a value");
}

struct ErrorCase {
  const char* text;
  const char* headline;
};

class JsonParseErrorKinds : public testing::TestWithParam<ErrorCase> {};

TEST_P(JsonParseErrorKinds, AreLocatedAndExplained) {
  EXPECT_EQ(headline(parseError(GetParam().text)), GetParam().headline) << GetParam().text;
}

INSTANTIATE_TEST_SUITE_P(
    Json, JsonParseErrorKinds,
    testing::Values(
        ErrorCase{R"(["a\qb"])",
                  R"(scene.json:1:4: error: invalid escape: expected one of \" \\ \/ \b \f \n )"
                  R"(\r \t \u after '\', found 'q')"},
        ErrorCase{R"(["\u12G4"])",
                  R"(scene.json:1:3: error: invalid unicode escape; expected 4 hex digits after )"
                  R"('\u')"},
        ErrorCase{R"(["x\uD83D"])",
                  R"(scene.json:1:4: error: unpaired high surrogate \uD83D; it must be )"
                  R"(followed by a low surrogate \uDC00-\uDFFF)"},
        ErrorCase{R"(["\uDE00"])", R"(scene.json:1:3: error: unpaired low surrogate \uDE00 in )"
                                   R"(string)"},
        ErrorCase{"[\"a\tb\"]",
                  "scene.json:1:4: error: control character U+0009 in string; write it as an "
                  "escape such as \\t or \\n"},
        ErrorCase{"{\"a\" 1}", "scene.json:1:6: error: expected ':' after key 'a', found '1'"},
        ErrorCase{"{a: 1}", "scene.json:1:2: error: expected a key in double quotes, found 'a'"},
        ErrorCase{"[1 2]", "scene.json:1:4: error: expected ',' or ']', found '2'"},
        ErrorCase{"[1,,2]", "scene.json:1:4: error: expected a value, found ','"},
        ErrorCase{"['a']", "scene.json:1:2: error: expected a value, found \"'\""},
        ErrorCase{"[01]",
                  "scene.json:1:2: error: invalid number '01': leading zeros are not allowed"},
        ErrorCase{"[1.]", "scene.json:1:2: error: invalid number '1.': expected a digit after '.'"},
        ErrorCase{"[-]", "scene.json:1:2: error: invalid number '-': expected a digit after '-'"},
        ErrorCase{"[1e+]",
                  "scene.json:1:2: error: invalid number '1e+': expected a digit in the exponent"},
        ErrorCase{"[1.2.3]", "scene.json:1:2: error: invalid number '1.2.3': unexpected '.'"},
        ErrorCase{"[.5]", "scene.json:1:2: error: expected a value, found '.'"},
        ErrorCase{"[1e999]", "scene.json:1:2: error: number '1e999' is too large for a double"},
        ErrorCase{"[NaN]",
                  "scene.json:1:2: error: 'NaN' is not valid JSON; numbers must be finite"},
        ErrorCase{"[-Infinity]",
                  "scene.json:1:2: error: '-Infinity' is not valid JSON; numbers must be finite"},
        ErrorCase{"{} x",
                  "scene.json:1:4: error: expected end of input after the document, "
                  "found 'x'"},
        ErrorCase{"[1] /* no end", "scene.json:1:5: error: unterminated comment; missing '*/'"},
        ErrorCase{"{\n  \"a\": 1,\n  \"a\": 2\n}",
                  "scene.json:3:3: error: duplicate key 'a'; first defined at line 2, column 3"}),
    // Stable test names for ctest: gtest would otherwise print the struct's bytes.
    [](const testing::TestParamInfo<ErrorCase>& p) { return "case" + std::to_string(p.index); });

TEST(JsonParseError, DeepNestingIsAnErrorNotACrash) {
  EXPECT_EQ(headline(parseError(std::string(100000, '['))),
            "scene.json:1:258: error: nesting deeper than 256 levels");
}

TEST(JsonDocument, LoadKeepsThePathAsTypedAndMissingFilesNameIt) {
  std::string path = testing::TempDir() + "json_test_scene.json";
  std::ofstream(path) << "{\n  \"spp\": \"many\"\n}\n";
  auto doc = Document::load(path);
  EXPECT_EQ(doc->fileName(), path);
  EXPECT_EQ(headline(doc->root().find("spp")->error("bad").what()), path + ":2:10: error: bad");
  EXPECT_EQ(thrown([] { Document::load("no/such/scene.json"); }),
            "no/such/scene.json: error: cannot read file: No such file or directory");
  EXPECT_EQ(thrown([] { Document::load(testing::TempDir()); }),
            testing::TempDir() + ": error: cannot read file: it is a directory");
}

TEST(JsonReader, ReadsTypedValuesAndFallsBackWhenAbsent) {
  auto doc = parse(R"({"s": "x", "n": 2.5, "i": 64, "b": true, "v": [1, 2, 3]})");
  ObjectReader r(doc->root(), "test");
  EXPECT_EQ(r.string("s", ""), "x");
  EXPECT_EQ(r.number("n", 0), 2.5);
  EXPECT_EQ(r.requiredNumber("n"), 2.5);
  EXPECT_EQ(r.integer("i", 0, 1, 100), 64);
  EXPECT_TRUE(r.boolean("b", false));
  EXPECT_EQ(r.vec3("v", Vec3(0)), Vec3(1, 2, 3));
  EXPECT_EQ(r.number("absent", 7, 0, 1), 7);  // the fallback is not range-checked
  EXPECT_NO_THROW(r.finish());
}

TEST(JsonReader, UnknownKeyListsAllowedKeysAndPointsAtTheKey) {
  auto doc = parse("{\n  \"type\": \"diffuse\",\n  \"kd\": [0.5, 0.25, 1],\n  \"colour\": 1\n}");
  ObjectReader r(doc->root(), "material");
  r.string("type", "");
  r.vec3("kd", Vec3(0));
  r.optional("ks");  // allowed although absent
  EXPECT_EQ(thrown([&] { r.finish(); }),
            "scene.json:4:3: error: unknown key 'colour' in material; allowed keys: type, kd, ks\n"
            "    \"colour\": 1\n    ^");
  r.optional("color");
  EXPECT_EQ(headline(thrown([&] { r.finish(); })),
            "scene.json:4:3: error: unknown key 'colour' in material; allowed keys: type, kd, ks, "
            "color; did you mean 'color'?");
}

TEST(JsonReader, MissingRequiredKeyPointsAtTheObject) {
  auto doc = parse("[1, {\"eye\": [0, 0, 0]}]");
  ObjectReader r(doc->root()[1], "camera");
  EXPECT_EQ(thrown([&] { r.requiredNumber("fov"); }),
            "scene.json:1:5: error: missing required key 'fov' in camera\n"
            "  [1, {\"eye\": [0, 0, 0]}]\n      ^");
  EXPECT_EQ(headline(thrown([&] { ObjectReader(doc->root(), "scene"); })),
            "scene.json:1:1: error: expected an object for scene, found an array");
}

TEST(JsonReader, TypeMismatchSaysWhatWasExpectedAndFound) {
  auto doc = parse(R"({"spp": "64", "kd": [1, 2], "ks": [1, "x", 3], "on": 1, "n": true})");
  ObjectReader r(doc->root(), "integrator");
  EXPECT_EQ(headline(thrown([&] { r.integer("spp", 1, 1, 100); })),
            "scene.json:1:9: error: expected an integer for 'spp', found a string");
  EXPECT_EQ(headline(thrown([&] { r.number("spp", 1); })),
            "scene.json:1:9: error: expected a number for 'spp', found a string");
  EXPECT_EQ(headline(thrown([&] { r.vec3("kd", Vec3(0)); })),
            "scene.json:1:21: error: expected an array of 3 numbers for 'kd', found an array of 2 "
            "elements");
  EXPECT_EQ(headline(thrown([&] { r.vec3("ks", Vec3(0)); })),
            "scene.json:1:39: error: expected a number for 'ks[1]', found a string");
  EXPECT_EQ(headline(thrown([&] { r.boolean("on", false); })),
            "scene.json:1:54: error: expected a boolean for 'on', found 1");
  EXPECT_EQ(headline(thrown([&] { r.string("n", ""); })),
            "scene.json:1:62: error: expected a string for 'n', found a boolean");
}

TEST(JsonReader, RangeAndIntegerChecksNameKeyValueAndRange) {
  auto doc = parse(R"({"fov": 200, "spp": 2.5, "depth": 2000, "big": [1e39, 0, 0]})");
  ObjectReader r(doc->root(), "camera");
  EXPECT_EQ(headline(thrown([&] { r.number("fov", 45, 1, 179.5); })),
            "scene.json:1:9: error: expected a number in [1, 179.5] for 'fov', found 200");
  EXPECT_EQ(headline(thrown([&] { r.integer("spp", 1, 1, 100); })),
            "scene.json:1:21: error: expected an integer for 'spp', found 2.5");
  EXPECT_EQ(headline(thrown([&] { r.integer("depth", 1, 0, 1024); })),
            "scene.json:1:35: error: expected an integer in [0, 1024] for 'depth', found 2000");
  EXPECT_EQ(headline(thrown([&] { r.vec3("big", Vec3(0)); })),
            "scene.json:1:49: error: expected a number within float range for 'big[0]', found "
            "1e+39");
}

}  // namespace
}  // namespace prisme::json
