#include "spectral/rgb_upsampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

#include "core/error.h"
#include "spectral/cie.h"
#include "spectral/colorimetry.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

// XYZ -> linear sRGB as published by B. Lindbloom, written out so the round trip does not
// depend on the code under test.
Vec3d xyzToSrgb(const Vec3d& xyz) {
  return {3.2404542 * xyz.x - 1.5371385 * xyz.y - 0.4985314 * xyz.z,
          -0.9692660 * xyz.x + 1.8760108 * xyz.y + 0.0415560 * xyz.z,
          0.0556434 * xyz.x - 0.2040259 * xyz.y + 1.0572252 * xyz.z};
}

double maxAbsDiff(const Vec3d& a, const Vec3d& b) {
  const Vec3d d = glm::abs(a - b);
  return std::max(d.x, std::max(d.y, d.z));
}

// The 11^3 grid (corners, edges and faces of the cube included) plus random interior points.
std::vector<Vec3d> gamutSamples() {
  std::vector<Vec3d> out;
  for (int r = 0; r <= 10; ++r)
    for (int g = 0; g <= 10; ++g)
      for (int b = 0; b <= 10; ++b) out.emplace_back(r / 10.0, g / 10.0, b / 10.0);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 1000; ++i) out.emplace_back(u(rng), u(rng), u(rng));
  return out;
}

TEST(SigmoidPolynomial, HugeAndInfiniteArgumentsSaturateWithoutNaN) {
  EXPECT_EQ(sigmoid(std::numeric_limits<double>::infinity()), 1.0);
  EXPECT_EQ(sigmoid(-std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_EQ(sigmoid(1e200), 1.0);
  EXPECT_EQ(sigmoid(-1e200), 0.0);
  EXPECT_EQ((SigmoidPolynomial{1e300, 1e300, 1e300}.eval(550.0)), 1.0);
  EXPECT_EQ((SigmoidPolynomial{-1e300, -1e300, -1e300}.eval(550.0)), 0.0);
  const double mixed = SigmoidPolynomial{1e300, -1e303, 1e300}.eval(400.0);
  EXPECT_TRUE(mixed >= 0.0 && mixed <= 1.0) << mixed;
}

TEST(SigmoidPolynomial, MatchesTheTextbookFormulaAndItsInverse) {
  for (double x = -50.0; x <= 50.0; x += 0.37) {
    EXPECT_NEAR(sigmoid(x), 0.5 + x / (2.0 * std::sqrt(1.0 + x * x)), 1e-15) << x;
    EXPECT_NEAR(inverseSigmoid(sigmoid(x)), x, 1e-9 * std::max(1.0, x * x * std::abs(x))) << x;
  }
}

TEST(SigmoidPolynomial, MaxValueBoundsAndReachesTheSampledMaximum) {
  const SigmoidPolynomial polys[] = {
      {-1e-4, 0.11, -30.0}, {2e-5, -0.02, 4.0}, {0.0, 0.01, -5.0}, {0.0, -0.01, 5.0}};
  for (const SigmoidPolynomial& p : polys) {
    double sampled = 0.0;
    for (double nm = kLambdaMinUv; nm <= kLambdaMax; nm += 0.25)
      sampled = std::max(sampled, p.eval(nm));
    EXPECT_GE(p.maxValue(), sampled);
    EXPECT_NEAR(p.maxValue(), sampled, 1e-6);
  }
}

TEST(RgbUpsamplingFit, ConvergesBelowOneThousandthDeltaEFromScratch) {
  const Mat3d toXyz = color::linearSrgbToXyz();
  const RgbUpsamplingFit fitter(cie1931(), *namedSpectrum("d65"), toXyz);
  const Vec3d colours[] = {{0.5, 0.2, 0.1},        {0.1, 0.6, 0.3},  {0.05, 0.05, 0.8},
                           {0.9, 0.9, 0.1},        {0.18, 0.3, 0.5}, {0.7, 0.05, 0.05},
                           {0.001, 0.002, 0.0005}, {0.95, 0.6, 0.9}};
  for (const Vec3d& rgb : colours) {
    const UpsamplingFitResult r = fitter.fit(rgb);
    EXPECT_LT(r.residual, 1e-3) << rgb.x << " " << rgb.y << " " << rgb.z;
    // The residual is the fitter's own claim; check it against the XYZ it implies.
    EXPECT_LT(maxAbsDiff(fitter.reflectanceXyz(r.poly), toXyz * rgb), 1e-5);
  }
}

TEST(RgbUpsamplingFit, NanometreAndNormalisedCoefficientsConvertBothWays) {
  const SigmoidPolynomial p{-3e-4, 0.31, -75.0};
  const SigmoidPolynomial q = polynomialFromNormalised(normalisedFromPolynomial(p));
  for (double nm = kLambdaMin; nm <= kLambdaMax; nm += 10.0)
    EXPECT_NEAR(p.eval(nm), q.eval(nm), 1e-12);
}

TEST(RgbUpsampling, SrgbRoundTripStaysWithinOneHundredthOverTheGamut) {
  const CurvePtr d65 = namedSpectrum("d65");
  double worst = 0.0;
  Vec3d worstRgb(0.0);
  for (const Vec3d& rgb : gamutSamples()) {
    const double err = maxAbsDiff(xyzToSrgb(reflectanceToXyz(RgbAlbedoCurve(rgb), *d65)), rgb);
    if (err > worst) {
      worst = err;
      worstRgb = rgb;
    }
  }
  std::cout << "worst sRGB round-trip error " << worst << " at rgb(" << worstRgb.x << ", "
            << worstRgb.y << ", " << worstRgb.z << ")\n";
  RecordProperty("worst_round_trip_error", std::to_string(worst));
  EXPECT_LT(worst, 0.01);
}

TEST(RgbUpsampling, GreyGivesAnExactlyConstantSpectrum) {
  for (double grey : {0.0, 0.18, 0.5, 1.0}) {
    const RgbAlbedoCurve curve{Vec3d(grey)};
    for (double nm = kLambdaMinUv; nm <= kLambdaMax; nm += 0.5)
      ASSERT_NEAR(curve.eval(nm), grey, 1e-12) << grey << " at " << nm << " nm";
    EXPECT_NEAR(curve.maxValue(), grey, 1e-12);
  }
  EXPECT_EQ(RgbAlbedoCurve(Vec3d(0.0)).eval(555.0), 0.0);
  EXPECT_EQ(RgbAlbedoCurve(Vec3d(1.0)).eval(555.0), 1.0);
}

TEST(RgbUpsampling, FittedReflectanceStaysInTheUnitInterval) {
  for (const Vec3d& rgb : gamutSamples()) {
    const RgbAlbedoCurve curve(rgb);
    EXPECT_LE(curve.maxValue(), 1.0);
    for (double nm = kLambdaMinUv; nm <= kLambdaMax; nm += 1.0) {
      const double v = curve.eval(nm);
      ASSERT_TRUE(v >= 0.0 && v <= 1.0) << curve.describe() << " at " << nm << " nm: " << v;
    }
  }
}

TEST(RgbUpsampling, ReflectanceOutsideTheUnitCubeIsAnError) {
  const Vec3d bad[] = {{1.2, 0.5, 0.1}, {-0.1, 0.5, 0.5}, {0.5, 0.5, std::nan("")}};
  for (const Vec3d& rgb : bad) {
    try {
      RgbAlbedoCurve curve(rgb);
      ADD_FAILURE() << "accepted " << curve.describe();
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("is outside [0, 1]"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("'unbounded'"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(RgbUnboundedCurve(Vec3d(2.0, -0.1, 1.0)), Error);
  EXPECT_THROW(RgbIlluminantCurve(Vec3d(-1.0, 1.0, 1.0)), Error);
}

TEST(RgbUpsampling, DescribeAndSourceRgbReportTheTriplet) {
  const RgbAlbedoCurve curve(Vec3d(0.5, 0.2, 0.1));
  EXPECT_EQ(curve.describe(), "rgb(0.5, 0.2, 0.1)");
  ASSERT_TRUE(curve.sourceRgb().has_value());
  EXPECT_EQ(*curve.sourceRgb(), Vec3d(0.5, 0.2, 0.1));
  EXPECT_EQ(*RgbIlluminantCurve(Vec3d(4.0, 2.0, 1.0)).sourceRgb(), Vec3d(4.0, 2.0, 1.0));
}

TEST(RgbUpsampling, UnboundedCurveReproducesRgbAboveOne) {
  const CurvePtr d65 = namedSpectrum("d65");
  for (const Vec3d& rgb : {Vec3d(4.0, 2.0, 1.0), Vec3d(0.2, 3.0, 0.5), Vec3d(1.5, 0.0, 2.5)}) {
    const RgbUnboundedCurve curve(rgb);
    EXPECT_LT(maxAbsDiff(xyzToSrgb(reflectanceToXyz(curve, *d65)), rgb), 0.01 * 4.0);
  }
  const RgbUnboundedCurve grey(Vec3d(3.0));
  for (double nm = kLambdaMin; nm <= kLambdaMax; nm += 5.0) EXPECT_EQ(grey.eval(nm), 3.0);
}

TEST(RgbUpsampling, IlluminantXyzMatchesTheSrgbMatrixWithinOnePercent) {
  const Mat3d toXyz = color::linearSrgbToXyz();
  const Vec3d colours[] = {{1.0, 1.0, 1.0}, {0.5, 0.2, 0.1}, {10.0, 5.0, 1.0}, {1.0, 0.0, 0.0},
                           {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}, {0.3, 0.9, 2.0}};
  for (const Vec3d& rgb : colours) {
    const Vec3d want = toXyz * rgb;
    const Vec3d got = spectrumToXyz(RgbIlluminantCurve(rgb));
    const double scale = std::max(want.x, std::max(want.y, want.z));
    EXPECT_LT(maxAbsDiff(got, want) / scale, 0.01)
        << rgb.x << " " << rgb.y << " " << rgb.z << " -> " << got.x << " " << got.y << " " << got.z;
  }
  EXPECT_NEAR(spectrumToXyz(RgbIlluminantCurve(Vec3d(1.0))).y, 1.0, 1e-9);
}

// A resolution-2 table whose coefficient c2 at each entry is its own index.
std::vector<std::byte> fakeTable() {
  constexpr int res = 2;
  std::vector<std::byte> bytes(rgb2spec::fileSize(res));
  rgb2spec::Header h{};
  std::memcpy(h.magic, rgb2spec::kMagic, sizeof(h.magic));
  h.version = rgb2spec::kVersion;
  h.resolution = res;
  std::memcpy(bytes.data(), &h, sizeof(h));
  std::vector<float> floats = {0.0f, 1.0f};
  for (size_t i = 0; i < rgb2spec::coefficientIndex(3, 0, 0, 0, res); ++i)
    floats.push_back(i % 3 == 2 ? static_cast<float>(i / 3) : 0.0f);
  std::memcpy(bytes.data() + sizeof(h), floats.data(), floats.size() * sizeof(float));
  return bytes;
}

TEST(RgbUpsampling, TableLoaderReadsAWellFormedBuffer) {
  const RgbToSpectrumTable table = RgbToSpectrumTable::fromBytes(fakeTable());
  EXPECT_EQ(table.resolution(), 2);
  // Green largest (channel 1), z = 1, x = blue / green = 0, y = red / green = 1.
  const auto entry = [](int c, int z, int y, int x) {
    return static_cast<double>(rgb2spec::coefficientIndex(c, z, y, x, 2) / 3);
  };
  EXPECT_NEAR(table.lookup(Vec3d(0.999, 1.0, 0.0)).c2, entry(1, 1, 1, 0), 0.01);
  // Red and blue tie, so red counts as largest (x = green / red = 0, y = blue / red = 1);
  // z = 0.5 is half way between the two brightness slices.
  EXPECT_NEAR(table.lookup(Vec3d(0.5, 0.0, 0.5)).c2, 0.5 * (entry(0, 0, 1, 0) + entry(0, 1, 1, 0)),
              1e-9);
  EXPECT_EQ(RgbToSpectrumTable::srgb().lookup(Vec3d(0.0)).eval(500.0), 0.0);
}

TEST(RgbUpsampling, TableLoaderRejectsACorruptedBuffer) {
  ASSERT_NO_THROW(RgbToSpectrumTable::fromBytes(fakeTable()));
  const auto corrupt = [](size_t offset, std::uint32_t value) {
    std::vector<std::byte> b = fakeTable();
    std::memcpy(b.data() + offset, &value, sizeof(value));
    return b;
  };
  EXPECT_THROW(RgbToSpectrumTable::fromBytes(corrupt(0, 0x21444142)), Error);  // magic
  EXPECT_THROW(RgbToSpectrumTable::fromBytes(corrupt(8, rgb2spec::kVersion + 1)), Error);
  EXPECT_THROW(RgbToSpectrumTable::fromBytes(corrupt(12, 0)), Error);  // resolution
  EXPECT_THROW(RgbToSpectrumTable::fromBytes(corrupt(12, 3)), Error);  // size mismatch
  EXPECT_THROW(RgbToSpectrumTable::fromBytes(corrupt(12, 1u << 31)), Error);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::uint32_t nanBits;
  std::memcpy(&nanBits, &nan, sizeof(nan));
  EXPECT_THROW(RgbToSpectrumTable::fromBytes(corrupt(16 + 8 + 20, nanBits)), Error);
  std::vector<std::byte> truncated = fakeTable();
  truncated.pop_back();
  EXPECT_THROW(RgbToSpectrumTable::fromBytes(truncated), Error);
  EXPECT_THROW(RgbToSpectrumTable::fromBytes(std::span<const std::byte>(truncated).first(10)),
               Error);
}

}  // namespace
}  // namespace prisme
