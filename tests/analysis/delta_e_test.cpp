// dE2000 maps and their statistics against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/delta_e.h"
#include "core/error.h"
#include "spectral/colorimetry.h"

namespace prisme::analysis {
namespace {

// An image whose every pixel has the given Lab colour under `white`.
XyzImage uniformLab(const Vec3d& lab, const Vec3d& white, int w = 7, int h = 5) {
  XyzImage img(w, h);
  for (Vec3d& p : img.pixels) p = color::labToXyz(lab, white);
  return img;
}

TEST(DeltaEMap, IdenticalImagesGiveZeroEverywhere) {
  XyzImage img(6, 4);
  for (size_t i = 0; i < img.size(); ++i) img.pixels[i] = Vec3d(0.1 * i, 0.05 * i + 0.01, 0.2);
  DeltaEMap m = deltaE2000Map(img, img, labWhite(1.0));
  ASSERT_EQ(m.values.size(), img.size());
  for (float v : m.values) EXPECT_EQ(v, 0.0f);
  ErrorStats s = errorStats(m.values);
  EXPECT_EQ(s.mean, 0.0);
  EXPECT_EQ(s.max, 0.0);
}

// Lab (50, 0, 0) against (50, 0, 3). With a1 = a2 = 0, G does not matter (a' = a (1 + G) = 0),
// so C'1 = 0, C'2 = 3 and the hue difference is 0 because C'1 C'2 = 0 (Sharma et al.); dL' = 0.
// Only the chroma term remains: dE = dC' / S_C with S_C = 1 + 0.045 * mean C' = 1 + 0.045 * 1.5.
TEST(DeltaEMap, UniformBShiftGivesTheAnalyticValue) {
  const Vec3d white = labWhite(0.8);
  DeltaEMap m = deltaE2000Map(uniformLab({50, 0, 3}, white), uniformLab({50, 0, 0}, white), white);
  const double expected = 3.0 / (1.0 + 0.045 * 1.5);
  for (float v : m.values) EXPECT_NEAR(v, expected, 1e-5);
  ErrorStats s = errorStats(m.values);
  EXPECT_NEAR(s.mean, expected, 1e-5);
  EXPECT_NEAR(s.p95, expected, 1e-5);
  EXPECT_NEAR(s.max, expected, 1e-5);
}

// Lab (50, 0, 0) against (52, 0, 0): only the lightness term, S_L = 1 + 0.015 (L-50)^2 /
// sqrt(20 + (L-50)^2) at the mean lightness L = 51.
TEST(DeltaEMap, UniformLightnessShiftGivesTheAnalyticValue) {
  const Vec3d white = labWhite(1.0);
  DeltaEMap m = deltaE2000Map(uniformLab({52, 0, 0}, white), uniformLab({50, 0, 0}, white), white);
  const double expected = 2.0 / (1.0 + 0.015 / std::sqrt(21.0));
  for (float v : m.values) EXPECT_NEAR(v, expected, 1e-5);
}

TEST(DeltaEMap, DifferentSizesAreRefused) {
  EXPECT_THROW(deltaE2000Map(XyzImage(2, 2), XyzImage(2, 3), labWhite(1.0)), Error);
}

TEST(ErrorStats, MeanPercentileMaxRms) {
  std::vector<float> v;
  for (int k = 100; k >= 1; --k) v.push_back(static_cast<float>(k));
  ErrorStats s = errorStats(v);
  EXPECT_DOUBLE_EQ(s.mean, 50.5);
  EXPECT_DOUBLE_EQ(s.p95, 95.0);  // nearest rank: 95 of the 100 values are <= 95
  EXPECT_DOUBLE_EQ(s.max, 100.0);
  EXPECT_NEAR(s.rms, std::sqrt(100.0 * 101.0 * 201.0 / 6.0 / 100.0), 1e-9);
  EXPECT_EQ(errorStats({}).mean, 0.0);
}

TEST(WhiteLuminance, IsThe99thPercentileOfY) {
  XyzImage img(10, 20);
  for (size_t i = 0; i < img.size(); ++i) img.pixels[i] = Vec3d(0.0, 0.01 * (i + 1), 0.0);
  // 200 pixels: Y = 0.01 .. 2.00; nearest rank 198 -> 1.98.
  EXPECT_NEAR(whiteLuminance(img), 1.98, 1e-6);    // Y is ranked in float
  EXPECT_EQ(whiteLuminance(XyzImage(3, 3)), 1.0);  // black: fall back to 1
  // Reports name the fallback as such, not as the percentile it is not.
  EXPECT_FALSE(whiteLuminanceFallsBack(img));
  EXPECT_TRUE(whiteLuminanceFallsBack(XyzImage(3, 3)));
  XyzImage negative(2, 2);
  for (Vec3d& p : negative.pixels) p = Vec3d(0.0, -1.0, 0.0);
  EXPECT_TRUE(whiteLuminanceFallsBack(negative));
  EXPECT_EQ(whiteLuminance(negative), 1.0);
  Vec3d w = labWhite(2.0);
  EXPECT_NEAR(w.y, 2.0, 1e-12);
  EXPECT_NEAR(w.x / w.y, color::kWhiteD65.x, 1e-12);
}

TEST(XyzImageExr, RgbChannelsAreLinearRec709AndXyzWins) {
  XyzImage img(3, 2);
  for (size_t i = 0; i < img.size(); ++i) img.pixels[i] = Vec3d(0.2 + 0.1 * i, 0.3, 0.1 * i);
  ExrImage exr = toExr(img);  // R, G, B and X, Y, Z
  XyzImage viaXyz = fromExr(exr);
  ExrImage rgbOnly = exr;
  rgbOnly.channelNames.resize(3);
  rgbOnly.channels.resize(3);
  XyzImage viaRgb = fromExr(rgbOnly);
  for (size_t i = 0; i < img.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(viaXyz.pixels[i][c], img.pixels[i][c], 1e-6);
      EXPECT_NEAR(viaRgb.pixels[i][c], img.pixels[i][c], 1e-6);
    }
  rgbOnly.channelNames = {"A", "B", "C"};
  EXPECT_THROW(fromExr(rgbOnly), Error);
}

}  // namespace
}  // namespace prisme::analysis
