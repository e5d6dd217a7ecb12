// Directives and typed parameter lists, and the located errors of malformed input.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "pbrt_test_support.h"

namespace prisme::pbrt {
namespace {

using testing::convert;
using testing::Converted;
using testing::errorOf;
using testing::kCamera;

TEST(PbrtParser, BracketedAndUnbracketedSingleValuesMeanTheSame) {
  Converted a = convert("Camera \"perspective\" \"float fov\" [ 30 ]\n");
  Converted b = convert("Camera \"perspective\" \"float fov\" 30\n");
  EXPECT_DOUBLE_EQ(a.root().find("camera")->find("fov")->asNumber(), 30.0);
  EXPECT_DOUBLE_EQ(b.root().find("camera")->find("fov")->asNumber(), 30.0);
}

TEST(PbrtParser, CommentsAndLineBreaksInsideParameterListsAreIgnored) {
  Converted c = convert(std::string(kCamera) +
                        "Shape \"sphere\" # the ball\n  \"float radius\" [\n 2 # two\n ]\n");
  EXPECT_DOUBLE_EQ(c.shape(0).find("radius")->asNumber(), 2.0);
}

TEST(PbrtParser, UnknownParameterTypeIsLocatedWithASuggestion) {
  std::string e = errorOf("Film \"rgb\"\n  \"intger xresolution\" 45\n");
  EXPECT_NE(
      e.find("test.pbrt:2:3: error: unknown parameter type 'intger'; did you mean 'integer'?"),
      std::string::npos)
      << e;
  EXPECT_NE(e.find("\"intger xresolution\" 45\n    ^"), std::string::npos) << e;
}

TEST(PbrtParser, AStringForANumericParameterIsLocatedAtTheValue) {
  std::string e = errorOf("Camera \"perspective\" \"float fov\" [ \"wide\" ]\n");
  EXPECT_NE(e.find("test.pbrt:1:36: error: 'float fov' takes numbers, found the string \"wide\""),
            std::string::npos)
      << e;
}

TEST(PbrtParser, AParameterOfTheWrongDeclaredTypeIsLocated) {
  std::string e = errorOf("Camera \"perspective\" \"string fov\" \"45\"\n");
  EXPECT_NE(e.find("test.pbrt:1:22: error: parameter 'fov' is declared 'string'; expected "
                   "'float'"),
            std::string::npos)
      << e;
}

TEST(PbrtParser, PointListsMustHoldWholePoints) {
  std::string e =
      errorOf(std::string(kCamera) + "Shape \"trianglemesh\" \"point3 P\" [0 0 0 1 0]\n");
  EXPECT_NE(e.find("test.pbrt:5:22: error: 'point3 P' needs a multiple of 3 numbers, found 5"),
            std::string::npos)
      << e;
}

TEST(PbrtParser, AttributeEndWithoutBeginIsLocated) {
  std::string e = errorOf("WorldBegin\nAttributeBegin\nAttributeEnd\n  AttributeEnd\n");
  EXPECT_NE(e.find("test.pbrt:4:3: error: AttributeEnd without a matching AttributeBegin"),
            std::string::npos)
      << e;
}

TEST(PbrtParser, AttributeBeginLeftOpenIsLocatedAtTheBegin) {
  std::string e = errorOf("WorldBegin\nAttributeBegin\n");
  EXPECT_NE(e.find("test.pbrt:2:1: error: AttributeBegin without AttributeEnd"), std::string::npos)
      << e;
}

TEST(PbrtParser, UnknownDirectiveIsASyntaxErrorWithASuggestion) {
  std::string e = errorOf("WorldBegin\nShpe \"sphere\"\n");
  EXPECT_NE(e.find("test.pbrt:2:1: error: unknown directive 'Shpe'; did you mean 'Shape'?"),
            std::string::npos)
      << e;
}

TEST(PbrtParser, MissingIncludeFileIsLocatedAtItsName) {
  std::string e = errorOf("WorldBegin\nInclude \"nowhere/geometry.pbrt\"\n");
  EXPECT_NE(e.find("test.pbrt:2:9: error: Include file 'nowhere/geometry.pbrt' not found"),
            std::string::npos)
      << e;
}

// A device exists but never ends: refused with the reason, at the name.
TEST(PbrtParser, AnIncludedDeviceIsRefusedAtItsName) {
  std::string e = errorOf("WorldBegin\nInclude \"/dev/zero\"\n");
  EXPECT_NE(e.find("test.pbrt:2:9: error: cannot read pbrt file '/dev/zero': it is a device, "
                   "not a file"),
            std::string::npos)
      << e;
}

// An index beyond long long's range is printed as the number it is (converting it to an
// integer type was undefined and printed -9223372036854775808).
TEST(PbrtParser, AHugeVertexIndexIsReportedAsWritten) {
  std::string e = errorOf(std::string(kCamera) +
                          "Shape \"trianglemesh\" \"integer indices\" [0 1 99999999999999999999] "
                          "\"point3 P\" [0 0 0 1 0 0 0 1 0]\n");
  EXPECT_NE(e.find("vertex index 1e+20 is out of range: there are 3 vertices"), std::string::npos)
      << e;
}

// Finite numbers that multiply past a double's range are refused where they do, not turned
// into an "inf" the converted document cannot hold.
TEST(PbrtParser, TransformationsBeyondADoublesRangeAreLocated) {
  const std::string huge = "ConcatTransform [1e308 0 0 0 0 1e308 0 0 0 0 1e308 0 0 0 0 1]\n";
  std::string e = errorOf(std::string(kCamera) + huge + "Scale 10 10 10\nShape \"sphere\"\n");
  EXPECT_NE(e.find("test.pbrt:6:1: error: Scale takes the current transformation beyond a "
                   "double's range"),
            std::string::npos)
      << e;
  e = errorOf(std::string(kCamera) + huge + "Shape \"sphere\" \"float radius\" 10\n");
  EXPECT_NE(e.find("test.pbrt:6:1: error: Shape \"sphere\" transformed goes beyond a double's "
                   "range"),
            std::string::npos)
      << e;
  e = errorOf(std::string(kCamera) + huge +
              "LightSource \"point\" \"point3 from\" [10 0 0] \"rgb I\" [1 1 1]\n");
  EXPECT_NE(e.find("transformed goes beyond a double's range"), std::string::npos) << e;
}

TEST(PbrtParser, IncludeResolvesAgainstTheIncludingFile) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("prisme_pbrt_include_" + std::to_string(getpid()));
  fs::create_directories(dir / "parts");
  std::ofstream(dir / "main.pbrt") << kCamera << "Include \"parts/a.pbrt\"\n";
  // b.pbrt sits next to a.pbrt, not next to main.pbrt.
  std::ofstream(dir / "parts/a.pbrt") << "Translate 0 3 0\nImport \"b.pbrt\"\n";
  std::ofstream(dir / "parts/b.pbrt") << "Shape \"sphere\" \"float radius\" 0.5\n";
  Conversion c = convertFile((dir / "main.pbrt").string(), (dir / "main.json").string());
  fs::remove_all(dir);
  std::unique_ptr<json::Document> doc = json::Document::parse(c.json, "main.json");
  const json::Value& s = (*doc->root().find("shapes"))[0];
  EXPECT_DOUBLE_EQ(s.find("radius")->asNumber(), 0.5);
  EXPECT_DOUBLE_EQ((*s.find("center"))[1].asNumber(), 3.0);  // the including file's CTM
}

TEST(PbrtParser, ErrorsInAnIncludedFileNameThatFile) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("prisme_pbrt_inc_err_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "main.pbrt") << "WorldBegin\nInclude \"bad.pbrt\"\n";
  std::ofstream(dir / "bad.pbrt") << "\n\nTranslate 1 two 3\n";
  std::string e;
  try {
    convertFile((dir / "main.pbrt").string(), (dir / "main.json").string());
  } catch (const Error& err) {
    e = err.what();
  }
  fs::remove_all(dir);
  EXPECT_NE(e.find("bad.pbrt:3:13: error: Translate expects a number here, found 'two'"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace prisme::pbrt
