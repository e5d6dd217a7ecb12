// Spectrum files: the format, and bad data refused with file and line.
#include <gtest/gtest.h>

#include "core/error.h"
#include "spectral/spectrum_file.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseSpectrumTable(text, "bad.spd");
  } catch (const Error& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SpectrumFile, ParsesHeaderColumnsAndValues) {
  SpectrumTable t = parseSpectrumTable(
      "# source: test\n# columns: wavelength_nm x y\n400 1 2\n\n410 3 4\n", "t.spd");
  EXPECT_EQ(t.header.at("source"), "test");
  ASSERT_EQ(t.wavelengths.size(), 2u);
  EXPECT_EQ(t.column("y")[1], 4.0);
}

TEST(SpectrumFile, AcceptsCommaSeparatedValues) {
  SpectrumTable t = parseSpectrumTable("400,0.5\n500,0.25\r\n", "t.csv");
  EXPECT_EQ(t.column("")[1], 0.25);
}

TEST(SpectrumFile, RefusesNonIncreasingWavelengthsNamingFileAndLine) {
  std::string e = errorOf("# c\n400 1\n410 1\n405 1\n");
  EXPECT_NE(e.find("bad.spd:4:1: error: wavelength 405 nm does not increase (previous 410 nm)"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("\n  405 1\n  ^"), std::string::npos) << e;
  EXPECT_NE(errorOf("400 1\n400 2\n").find("bad.spd:2:1"), std::string::npos);
}

TEST(SpectrumFile, RefusesAMissingValue) {
  std::string e = errorOf("400 1 2\n410 3\n");
  EXPECT_NE(e.find("bad.spd:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("expected 2 value(s) after the wavelength, found 1"), std::string::npos) << e;
  EXPECT_NE(errorOf("400 1\n410\n").find("bad.spd:2:4: error: missing value"), std::string::npos);
}

TEST(SpectrumFile, RefusesNanAndInfinity) {
  std::string e = errorOf("400 1\n410 nan\n");
  EXPECT_NE(e.find("bad.spd:2:5: error: value 'nan' is not finite"), std::string::npos) << e;
  EXPECT_NE(errorOf("400 inf\n").find("bad.spd:1:5"), std::string::npos);
}

TEST(SpectrumFile, RefusesANegativeWavelength) {
  EXPECT_NE(errorOf("-400 1\n").find("bad.spd:1:1: error: negative wavelength -400"),
            std::string::npos);
}

TEST(SpectrumFile, RefusesGarbageAndEmptyFiles) {
  EXPECT_NE(errorOf("400 0.5x\n").find("bad.spd:1:5: error: '0.5x' is not a number"),
            std::string::npos);
  EXPECT_NE(errorOf("# only a header\n").find("no spectral data"), std::string::npos);
}

TEST(SpectrumFile, MissingFileIsNamed) {
  try {
    loadSpectrumTable("/nonexistent/x.spd");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.spd"), std::string::npos);
  }
}

TEST(SpectrumLibrary, EveryEmbeddedFileNamesItsSourceAndUnits) {
  for (const std::string& name : namedSpectrumList()) {
    const SpectrumTable& t = embeddedTable(name);
    EXPECT_TRUE(t.header.count("source")) << name;
    EXPECT_TRUE(t.header.count("units")) << name;
  }
  EXPECT_GE(namedSpectrumList().size(), 40u);
}

TEST(SpectrumLibrary, CurvesInterpolateLinearlyAndHoldTheirEnds) {
  CurvePtr light = namedSpectrum("Cornell_Light");
  EXPECT_DOUBLE_EQ(light->eval(450.0), 4.0);
  EXPECT_DOUBLE_EQ(light->eval(300.0), 0.0);
  EXPECT_DOUBLE_EQ(light->eval(800.0), 18.4);
}

}  // namespace
}  // namespace prisme
