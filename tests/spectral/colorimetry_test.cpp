#include "spectral/colorimetry.h"

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace prisme::color {
namespace {

void expectVecNear(const Vec3d& actual, const Vec3d& expected, double tol) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], tol) << "component " << i;
}

// Compares against a matrix written row by row, as printed in the sources.
void expectMatrixNear(const Mat3d& actual, const std::array<std::array<double, 3>, 3>& rows,
                      double tol) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(actual[c][r], rows[r][c], tol) << "row " << r << " column " << c;
    }
  }
}

void expectIdentity(const Mat3d& m, double tol) {
  expectMatrixNear(m, {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, tol);
}

const std::array<Vec3d, 4> kWhites{kWhiteD65, kWhiteA, kWhiteD50, kWhiteD60Aces};

// Rows of numbers from a spectra/*.spd file (format in spectra/README.md). Parsed here rather
// than through the spectral module so this test checks the constants against the raw data.
std::vector<std::vector<double>> readSpd(const std::string& name) {
  std::ifstream in(std::string(PRISME_SOURCE_DIR) + "/spectra/" + name);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::vector<double> row;
    for (double v; fields >> v;) row.push_back(v);
    rows.push_back(row);
  }
  return rows;
}

// Linear between samples, held at the end values outside, as spectra/README.md specifies.
double sampleAt(const std::vector<std::vector<double>>& rows, double nm) {
  if (nm <= rows.front()[0]) return rows.front()[1];
  if (nm >= rows.back()[0]) return rows.back()[1];
  std::size_t i = 1;
  while (rows[i][0] < nm) ++i;
  const double t = (nm - rows[i - 1][0]) / (rows[i][0] - rows[i - 1][0]);
  return rows[i - 1][1] + t * (rows[i][1] - rows[i - 1][1]);
}

// White point XYZ (Y = 1) of an illuminant summed on the CIE 1931 table's own 5 nm grid.
Vec3d whiteFromProjectTables(const std::string& illuminant) {
  const auto cmf = readSpd("cie1931_2deg.spd");
  const auto spd = readSpd(illuminant);
  if (cmf.empty() || spd.empty()) {
    ADD_FAILURE() << "cannot read spectra/" << illuminant << " or spectra/cie1931_2deg.spd";
    return Vec3d(0.0);
  }
  Vec3d xyz(0.0);
  for (const auto& row : cmf) xyz += sampleAt(spd, row[0]) * Vec3d(row[1], row[2], row[3]);
  return xyz / xyz.y;
}

TEST(Colorimetry, MatrixFromRowsMultipliesVectorsAsTheWrittenRows) {
  const Mat3d m = matrixFromRows(Vec3d(1, 2, 3), Vec3d(4, 5, 6), Vec3d(7, 8, 10));
  expectVecNear(m * Vec3d(1, 0, 0), Vec3d(1, 4, 7), 0.0);
  expectVecNear(m * Vec3d(0, 1, 1), Vec3d(5, 11, 18), 0.0);
  EXPECT_EQ(m[0][1], 4.0);  // glm indexes [column][row]
}

TEST(Colorimetry, XyyRoundTripRecoversXyz) {
  for (const Vec3d& xyz : {Vec3d(0.2, 0.3, 0.4), Vec3d(0.95, 1.0, 1.09), Vec3d(1e-6, 2e-6, 0.5)}) {
    expectVecNear(xyyToXyz(xyzToXyy(xyz)), xyz, 1e-12);
  }
  const Xyy c = xyzToXyy(Vec3d(0.2, 0.3, 0.5));
  EXPECT_DOUBLE_EQ(c.x, 0.2);
  EXPECT_DOUBLE_EQ(c.y, 0.3);
  EXPECT_DOUBLE_EQ(c.Y, 0.3);
}

TEST(Colorimetry, XyyOfBlackIsD65ChromaticityWithZeroLuminance) {
  const Xyy black = xyzToXyy(Vec3d(0.0));
  const double sum = kWhiteD65.x + kWhiteD65.y + kWhiteD65.z;
  EXPECT_DOUBLE_EQ(black.x, kWhiteD65.x / sum);
  EXPECT_DOUBLE_EQ(black.y, kWhiteD65.y / sum);
  EXPECT_EQ(black.Y, 0.0);
  // The chromaticity of D65 computed from the CIE 1931 tables, about (0.3127, 0.3290).
  EXPECT_NEAR(black.x, 0.3127, 1e-4);
  EXPECT_NEAR(black.y, 0.3290, 1e-4);
}

TEST(Colorimetry, XyyWithZeroYIsBlackNotInfinite) {
  expectVecNear(xyyToXyz({0.3, 0.0, 0.5}), Vec3d(0.0), 0.0);
}

TEST(Colorimetry, WhitePointsHaveUnitLuminanceAndAcesChromaticity) {
  for (const Vec3d& w : kWhites) EXPECT_EQ(w.y, 1.0);
  const Xyy aces = xyzToXyy(kWhiteD60Aces);
  EXPECT_NEAR(aces.x, 0.32168, 1e-12);
  EXPECT_NEAR(aces.y, 0.33767, 1e-12);
}

TEST(Colorimetry, NamedWhitePointsAreTheProjectTablesIntegratedToFiveDecimals) {
  expectVecNear(whiteFromProjectTables("d65.spd"), kWhiteD65, 5e-6);
  expectVecNear(whiteFromProjectTables("a.spd"), kWhiteA, 5e-6);
  expectVecNear(whiteFromProjectTables("d50.spd"), kWhiteD50, 5e-6);
}

TEST(Colorimetry, XyyOfNegativeSumIsFinite) {
  const Xyy c = xyzToXyy(Vec3d(-0.01, 0.0, -0.02));
  EXPECT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.Y));
}

TEST(Colorimetry, LabOfTheWhiteIsL100AndNeutral) {
  for (const Vec3d& w : kWhites) expectVecNear(xyzToLab(w, w), Vec3d(100.0, 0.0, 0.0), 1e-12);
  expectVecNear(xyzToLab(Vec3d(0.0), kWhiteD65), Vec3d(0.0), 1e-12);
}

TEST(Colorimetry, LabUsesTheExactCieConstantsOnBothBranches) {
  // Cube-root branch: 18% grey is L* = 116 * 0.18^(1/3) - 16.
  EXPECT_NEAR(xyzToLab(0.18 * kWhiteD65, kWhiteD65).x, 49.49610, 1e-5);
  // Linear branch: L* = (24389 / 27) * Y.
  EXPECT_NEAR(xyzToLab(0.001 * kWhiteD65, kWhiteD65).x, 24389.0 / 27.0 * 0.001, 1e-12);
  // The exact constants make L* continuous at Y = 216 / 24389, where it is 8.
  const double eps = 216.0 / 24389.0;
  const double below = xyzToLab(std::nextafter(eps, 0.0) * kWhiteD65, kWhiteD65).x;
  const double above = xyzToLab(std::nextafter(eps, 1.0) * kWhiteD65, kWhiteD65).x;
  EXPECT_NEAR(below, 8.0, 1e-9);
  EXPECT_NEAR(above, 8.0, 1e-9);
}

TEST(Colorimetry, LabRoundTripRecoversXyzOnBothBranches) {
  const std::array<Vec3d, 5> samples{Vec3d(0.4, 0.3, 0.2), Vec3d(0.002, 0.001, 0.004),
                                     Vec3d(0.9, 0.05, 0.01), Vec3d(0.01, 0.5, 1.2),
                                     Vec3d(1.5, 1.2, 0.9)};
  for (const Vec3d& w : kWhites) {
    for (const Vec3d& xyz : samples) expectVecNear(labToXyz(xyzToLab(xyz, w), w), xyz, 1e-12);
  }
}

TEST(Colorimetry, RgbToXyzFromPrimariesReproducesPublishedAp1Matrix) {
  // AP1 -> XYZ as printed in Academy S-2014-004 (ACEScg), section 4.1.
  expectMatrixNear(
      rgbToXyzFromPrimaries(0.713, 0.293, 0.165, 0.830, 0.128, 0.044, 0.32168, 0.33767),
      {{{0.6624541811, 0.1340042065, 0.1561876870},
        {0.2722287168, 0.6740817658, 0.0536895174},
        {-0.0055746495, 0.0040607335, 1.0103391003}}},
      1e-9);
}

TEST(Colorimetry, SrgbMatricesMatchLindbloomPublishedTo1e6) {
  // brucelindbloom.com, "RGB/XYZ Matrices", sRGB row.
  expectMatrixNear(xyzToLinearSrgb(),
                   {{{3.2404542, -1.5371385, -0.4985314},
                     {-0.9692660, 1.8760108, 0.0415560},
                     {0.0556434, -0.2040259, 1.0572252}}},
                   1e-6);
  expectMatrixNear(linearSrgbToXyz(),
                   {{{0.4124564, 0.3575761, 0.1804375},
                     {0.2126729, 0.7151522, 0.0721750},
                     {0.0193339, 0.1191920, 0.9503041}}},
                   1e-6);
}

TEST(Colorimetry, SrgbToXyzToSrgbIsIdentity) {
  expectIdentity(xyzToLinearSrgb() * linearSrgbToXyz(), 1e-12);
  const Vec3d rgb(0.25, 0.5, 0.75);
  expectVecNear(xyzToLinearSrgb() * (linearSrgbToXyz() * rgb), rgb, 1e-12);
}

TEST(Colorimetry, SrgbWhiteHasUnitLuminanceAndIsCloseToTheSpectralD65) {
  const Vec3d white = linearSrgbToXyz() * Vec3d(1.0);
  EXPECT_NEAR(white.y, 1.0, 1e-12);
  // Lindbloom's D65 and the one integrated from the project's tables differ only by
  // rounding in the CIE tables (1.4e-4 in Z).
  expectVecNear(white, kWhiteD65, 2e-4);
}

TEST(Colorimetry, BradfordMapsTheSourceWhiteOntoTheDestinationWhite) {
  for (const Vec3d& src : kWhites) {
    for (const Vec3d& dst : kWhites) {
      expectVecNear(bradfordAdaptation(src, dst) * src, dst, 1e-9);
    }
  }
}

TEST(Colorimetry, BradfordToTheSameWhiteIsIdentityAndReversesExactly) {
  expectIdentity(bradfordAdaptation(kWhiteA, kWhiteA), 1e-12);
  expectIdentity(bradfordAdaptation(kWhiteD65, kWhiteA) * bradfordAdaptation(kWhiteA, kWhiteD65),
                 1e-12);
}

// Mapping white to white holds for any diagonal scaling in any cone space; the published
// D65 -> D50 matrix checks that the cone matrix really is Bradford's.
TEST(Colorimetry, BradfordD65ToD50MatchesLindbloomPublishedMatrix) {
  // brucelindbloom.com, "Chromatic Adaptation", computed with his whites (ASTM E308).
  expectMatrixNear(bradfordAdaptation(Vec3d(0.95047, 1.0, 1.08883), Vec3d(0.96422, 1.0, 0.82521)),
                   {{{1.0478112, 0.0228866, -0.0501270},
                     {0.0295424, 0.9904844, -0.0170491},
                     {-0.0092345, 0.0150436, 0.7521316}}},
                   1e-6);
}

// The renderer's XYZ is relative to D65 and ACEScg's neutral is the ACES white. Because
// xyzD65ToAcescg first adapts kWhiteD65 onto kWhiteD60Aces with Bradford, and AP1 RGB
// (1, 1, 1) is by construction the ACES white, a D65-lit white surface must come out as
// ACEScg (1, 1, 1). Without the adaptation it would come out bluish, about (0.98, 1.00, 1.08).
TEST(Colorimetry, AcescgMapsD65WhiteToUnitRgbBecauseOfTheBradfordAdaptation) {
  expectVecNear(xyzD65ToAcescg() * kWhiteD65, Vec3d(1.0), 1e-12);
  expectVecNear(acescgToXyzD65() * Vec3d(1.0), kWhiteD65, 1e-12);
}

TEST(Colorimetry, AcescgMatricesAreInverses) {
  expectIdentity(xyzD65ToAcescg() * acescgToXyzD65(), 1e-12);
}

TEST(Colorimetry, LinearSrgbToAcescgMatchesThePublishedBradfordMatrix) {
  // sRGB -> ACEScg with Bradford as computed by colour-science and shipped in MaterialX's
  // mx_srgb_texture_to_acescg. They use D65 = (0.3127, 0.3290) throughout, we use two
  // slightly different D65s (see kSrgbWhiteX in colorimetry.cpp), hence 3e-4 rather than 1e-6; a
  // missing or different adaptation would be off by 1e-2.
  expectMatrixNear(xyzD65ToAcescg() * linearSrgbToXyz(),
                   {{{0.61309740, 0.33952315, 0.04737945},
                     {0.07019372, 0.91635388, 0.01345240},
                     {0.02061559, 0.10956977, 0.86981463}}},
                   3e-4);
}

TEST(Colorimetry, SrgbTransferCurveMatchesIec61966KnownValues) {
  EXPECT_DOUBLE_EQ(linearToSrgbEncoded(0.0), 0.0);
  EXPECT_NEAR(linearToSrgbEncoded(1.0), 1.0, 1e-15);
  EXPECT_NEAR(linearToSrgbEncoded(0.0031308), 0.04045, 1e-6);
  // Both breakpoints still belong to the linear segment.
  EXPECT_DOUBLE_EQ(linearToSrgbEncoded(0.0031308), 12.92 * 0.0031308);
  EXPECT_DOUBLE_EQ(srgbEncodedToLinear(0.04045), 0.04045 / 12.92);
  EXPECT_NEAR(linearToSrgbEncoded(0.5), 0.7353569830, 1e-9);
  EXPECT_NEAR(srgbEncodedToLinear(0.5), 0.2140411405, 1e-9);
  EXPECT_NEAR(srgbEncodedToLinear(0.02), 0.02 / 12.92, 1e-15);
  expectVecNear(linearToSrgbEncoded(Vec3d(0.0, 0.5, 1.0)), Vec3d(0.0, 0.7353569830, 1.0), 1e-9);
}

TEST(Colorimetry, SrgbTransferCurveRoundTripsIncludingOutOfRangeValues) {
  for (double v = -0.25; v <= 1.5; v += 1.0 / 1024.0) {
    EXPECT_NEAR(srgbEncodedToLinear(linearToSrgbEncoded(v)), v, 1e-9) << "v = " << v;
  }
  const Vec3d rgb(0.001, 0.2, 0.9);
  expectVecNear(srgbEncodedToLinear(linearToSrgbEncoded(rgb)), rgb, 1e-12);
}

}  // namespace
}  // namespace prisme::color
