#include "scene/spectrum_value.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>

#include "scene/json.h"
#include "spectral/rgb_upsampling.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

const std::string kTestDir = std::string(PRISME_SOURCE_DIR) + "/scenes/tests";
// Relative file names in the snippets resolve against scenes/tests, like a scene file there.
const std::string kSceneFile = kTestDir + "/inline.json";

CurvePtr spectrum(const std::string& text, SpectrumRole role = SpectrumRole::Reflectance) {
  auto doc = json::Document::parse(text, kSceneFile);
  return parseSpectrum(doc->root(), role);
}

std::string spectrumError(const std::string& text, SpectrumRole role = SpectrumRole::Reflectance) {
  try {
    spectrum(text, role);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// "inline.json:L:C: error: ..." as the headline of the message.
std::string located(int line, int column) {
  return kSceneFile + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: ";
}

TEST(SpectrumValue, NumberIsAConstantAtEveryWavelength) {
  CurvePtr c = spectrum("0.25");
  EXPECT_DOUBLE_EQ(c->eval(300.0), 0.25);
  EXPECT_DOUBLE_EQ(c->eval(555.0), 0.25);
  EXPECT_DOUBLE_EQ(c->eval(830.0), 0.25);
}

TEST(SpectrumValue, NameGivesTheEmbeddedTableCaseInsensitively) {
  CurvePtr white = spectrum("\"cornell_white\"");
  EXPECT_DOUBLE_EQ(white->eval(400.0), 0.343);
  EXPECT_DOUBLE_EQ(white->eval(404.0), 0.445);
  EXPECT_DOUBLE_EQ(white->eval(402.0), 0.5 * (0.343 + 0.445));
  CurvePtr d65 = spectrum("\"D65\"", SpectrumRole::Emission);
  EXPECT_DOUBLE_EQ(d65->eval(560.0), namedSpectrum("d65")->eval(560.0));
}

TEST(SpectrumValue, FilePathResolvesAgainstTheSceneDirectory) {
  CurvePtr ramp = spectrum("\"ramp.spd\"");
  EXPECT_NEAR(ramp->eval(550.0), 0.4, 1e-12);
  EXPECT_NEAR(ramp->eval(350.0), 0.1, 1e-12);  // held constant outside the table
  CurvePtr object = spectrum(R"({"file": "ramp.spd", "scale": 0.5})");
  EXPECT_NEAR(object->eval(700.0), 0.35, 1e-12);
}

TEST(SpectrumValue, FileColumnSelectsThatColumn) {
  CurvePtr a = spectrum(R"({"file": "two_columns.spd", "column": "a"})");
  CurvePtr b = spectrum(R"({"file": "two_columns.spd", "column": "b"})");
  EXPECT_DOUBLE_EQ(a->eval(550.0), 0.5);
  EXPECT_NEAR(b->eval(550.0), 0.5, 1e-12);
  EXPECT_NEAR(b->eval(700.0), 0.8, 1e-12);
}

TEST(SpectrumValue, RgbReflectanceIsAnAlbedoCurveKeepingItsTriplet) {
  CurvePtr c = spectrum("[0.2, 0.4, 0.6]");
  ASSERT_NE(dynamic_cast<const RgbAlbedoCurve*>(c.get()), nullptr);
  ASSERT_TRUE(c->sourceRgb().has_value());
  EXPECT_EQ(*c->sourceRgb(), Vec3d(0.2, 0.4, 0.6));
  EXPECT_LE(c->maxValue(), 1.0);
  // The object form is the same thing.
  CurvePtr o = spectrum(R"({"rgb": [0.2, 0.4, 0.6]})");
  EXPECT_DOUBLE_EQ(o->eval(470.0), c->eval(470.0));
}

TEST(SpectrumValue, RgbEmissionWhiteHasTheShapeOfD65) {
  CurvePtr c = spectrum("[1, 1, 1]", SpectrumRole::Emission);
  ASSERT_NE(dynamic_cast<const RgbIlluminantCurve*>(c.get()), nullptr);
  CurvePtr d65 = namedSpectrum("d65");
  double ratio = c->eval(560.0) / d65->eval(560.0);
  for (double nm : {400.0, 450.0, 600.0, 700.0})
    EXPECT_NEAR(c->eval(nm) / d65->eval(nm), ratio, 1e-9 * ratio) << nm;
  // Emitters are not bounded by 1.
  EXPECT_NO_THROW(spectrum("[3, 0.5, 0]", SpectrumRole::Emission));
}

TEST(SpectrumValue, InlineTableIsPiecewiseLinearAndHeldAtTheEnds) {
  for (const char* text : {"[[400, 0.2], [500, 0.6]]", R"({"table": [[400, 0.2], [500, 0.6]]})"}) {
    CurvePtr c = spectrum(text);
    EXPECT_NEAR(c->eval(450.0), 0.4, 1e-12) << text;
    EXPECT_DOUBLE_EQ(c->eval(300.0), 0.2) << text;
    EXPECT_DOUBLE_EQ(c->eval(800.0), 0.6) << text;
  }
}

TEST(SpectrumValue, BlackbodyNameAndScaleObjects) {
  CurvePtr bb = spectrum(R"({"blackbody": 5000, "scale": 3})", SpectrumRole::Emission);
  BlackbodyCurve reference(5000.0);
  EXPECT_NEAR(bb->eval(480.0), 3.0 * reference.eval(480.0), 1e-12);
  CurvePtr named = spectrum(R"({"name": "d65", "scale": 2})", SpectrumRole::Emission);
  EXPECT_NEAR(named->eval(500.0), 2.0 * namedSpectrum("d65")->eval(500.0), 1e-9);
  CurvePtr rgb = spectrum(R"({"rgb": [0.5, 0.5, 0.5], "scale": 0.5})");
  EXPECT_NEAR(rgb->eval(600.0), 0.25, 1e-9);
}

TEST(SpectrumValue, MissingFileNamesThePathAndIsLocatedAtTheValue) {
  std::string m = spectrumError("\n  \"nothere.spd\"");
  EXPECT_NE(m.find(located(2, 3) + "spectrum file 'nothere.spd' not found"), std::string::npos)
      << m;
  std::string resolved = (std::filesystem::path(kTestDir) / "nothere.spd").lexically_normal();
  EXPECT_NE(m.find("(resolved to " + resolved + ")"), std::string::npos) << m;
  EXPECT_NE(spectrumError(R"({"file": "nothere.csv"})").find(located(1, 10)), std::string::npos);
}

TEST(SpectrumValue, UnknownNameThatIsNoFileSaysItIsNeither) {
  std::string m = spectrumError("\"d66\"");
  EXPECT_NE(m.find(located(1, 1) + "'d66' is neither a known spectrum nor a spectrum file"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("d65"), std::string::npos) << m;  // the known names are listed
  std::string n = spectrumError(R"({"name": "cornell_blue"})");
  EXPECT_NE(n.find(located(1, 10) + "unknown spectrum 'cornell_blue'"), std::string::npos) << n;
}

TEST(SpectrumValue, FileParseErrorKeepsItsLocationAndNamesTheSceneLine) {
  std::string m = spectrumError("\n\n    \"broken.spd\"");
  EXPECT_NE(m.find(kTestDir + "/broken.spd:4:5: error: 'oops' is not a number"), std::string::npos)
      << m;
  EXPECT_NE(m.find("\nreferenced from " + kSceneFile + ":3:5"), std::string::npos) << m;
}

TEST(SpectrumValue, RgbReflectanceAboveOneIsLocatedAtTheComponent) {
  std::string m = spectrumError("[0.5, 1.2, 0.1]");
  EXPECT_NE(m.find(located(1, 7) + "RGB reflectance component 1.2 exceeds 1"), std::string::npos)
      << m;
  EXPECT_NE(spectrumError("[0.5, -0.1, 0.1]", SpectrumRole::Emission).find(located(1, 7)),
            std::string::npos);
}

TEST(SpectrumValue, InlineTableErrorsPointAtTheOffendingElement) {
  std::string order = spectrumError("[[400, 0.1], [400, 0.2]]");
  EXPECT_NE(order.find(located(1, 15) + "wavelength 400 nm does not increase"), std::string::npos)
      << order;
  std::string negative = spectrumError("[[400, 0.1], [500, -0.2]]");
  EXPECT_NE(negative.find(located(1, 20) + "spectrum value -0.2 is negative"), std::string::npos)
      << negative;
  std::string pair = spectrumError("[[400, 0.1], [500]]");
  EXPECT_NE(pair.find(located(1, 14) + "expected a [wavelength, value] pair"), std::string::npos)
      << pair;
  EXPECT_NE(spectrumError("[[400, 0.1], [500, 1e999]]"), "no error");
}

TEST(SpectrumValue, MalformedFormsAreRejectedWithTheAlternatives) {
  EXPECT_NE(spectrumError("[1, 2]").find(located(1, 1) + "expected [r, g, b]"), std::string::npos);
  EXPECT_NE(spectrumError("-1").find(located(1, 1) + "constant spectrum -1"), std::string::npos);
  EXPECT_NE(spectrumError("true").find("expected a spectrum"), std::string::npos);
  std::string two = spectrumError(R"({"rgb": [1, 1, 1], "name": "d65"})");
  EXPECT_NE(two.find(located(1, 20) + "a spectrum object takes one of"), std::string::npos) << two;
  std::string typo = spectrumError(R"({"nam": "d65"})");
  EXPECT_NE(typo.find(located(1, 2) + "unknown key 'nam' in spectrum"), std::string::npos) << typo;
  EXPECT_NE(typo.find("did you mean 'name'?"), std::string::npos) << typo;
}

TEST(SpectrumValue, FileColumnsAreCheckedAgainstTheFile) {
  std::string missing = spectrumError(R"({"file": "two_columns.spd", "column": "c"})");
  EXPECT_NE(missing.find(located(1, 39) + "spectrum file 'two_columns.spd' has no column 'c'; "
                                          "its columns: a, b"),
            std::string::npos)
      << missing;
  std::string ambiguous = spectrumError("\"two_columns.spd\"");
  EXPECT_NE(ambiguous.find(located(1, 1) + "spectrum file 'two_columns.spd' has 2 value columns"),
            std::string::npos)
      << ambiguous;
}

}  // namespace
}  // namespace prisme
