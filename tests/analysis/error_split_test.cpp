// The noise/bias split on synthetic images whose bias and noise are known: the estimator
// must recover both from the two halves alone.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/error_split.h"
#include "spectral/colorimetry.h"

namespace prisme::analysis {
namespace {

constexpr int kW = 64, kH = 64;

// Reference: a few Lab colours; the test is shifted by `bias` in b* and each half carries
// independent Gaussian noise of `sigma` in each Lab coordinate.
struct Synthetic {
  XyzImage reference, clean;
  HalfPair halves;
};

Synthetic make(double bias, double sigma, const Vec3d& white, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, sigma);
  Synthetic s{XyzImage(kW, kH), XyzImage(kW, kH), {XyzImage(kW, kH), XyzImage(kW, kH)}};
  for (size_t i = 0; i < s.reference.size(); ++i) {
    Vec3d lab(40.0 + 20.0 * (i % 3), -10.0 + 10.0 * (i % 5), 5.0 * (i % 4));
    s.reference.pixels[i] = color::labToXyz(lab, white);
    Vec3d shifted = lab + Vec3d(0.0, 0.0, bias);
    s.clean.pixels[i] = color::labToXyz(shifted, white);
    s.halves.a.pixels[i] = color::labToXyz(shifted + Vec3d(n(rng), n(rng), n(rng)), white);
    s.halves.b.pixels[i] = color::labToXyz(shifted + Vec3d(n(rng), n(rng), n(rng)), white);
  }
  return s;
}

TEST(ErrorSplit, RecoversBiasAndNoise) {
  const Vec3d white = labWhite(1.0);
  for (double bias : {0.0, 1.0, 3.0})
    for (double sigma : {0.3, 1.0}) {
      Synthetic s = make(bias, sigma, white, 7);
      ErrorSplit e = splitError(s.halves, s.reference, 0.0, white);
      // Truth, from the images the estimator never sees.
      double trueBias = errorStats(deltaE2000Map(s.clean, s.reference, white).values).rms;
      double trueNoise = errorStats(deltaE2000Map(s.halves.mean(), s.clean, white).values).rms;
      EXPECT_NEAR(e.noiseRms, trueNoise, 0.08 * trueNoise) << bias << " " << sigma;
      EXPECT_NEAR(e.biasRms, trueBias, 0.1 * trueNoise + 0.05 * trueBias) << bias << " " << sigma;
      EXPECT_GE(e.total.mean, 0.0);
    }
}

TEST(ErrorSplit, ReferenceNoiseIsRemovedToo) {
  const Vec3d white = labWhite(1.0);
  Synthetic test = make(2.0, 0.2, white, 11);
  // A noisy reference: the halves of a render of the reference itself.
  Synthetic ref = make(0.0, 0.8, white, 12);
  double refNoise = pairNoiseRms(ref.halves, white);
  ErrorSplit with = splitError(test.halves, ref.halves.mean(), refNoise, white);
  ErrorSplit without = splitError(test.halves, ref.halves.mean(), 0.0, white);
  double trueBias = errorStats(deltaE2000Map(test.clean, test.reference, white).values).rms;
  EXPECT_NEAR(with.biasRms, trueBias, 0.1 * trueBias);
  EXPECT_GT(without.biasRms, with.biasRms);
  EXPECT_NEAR(with.referenceNoiseRms, refNoise, 0.0);
}

TEST(ErrorSplit, IdenticalHalvesHaveNoNoise) {
  const Vec3d white = labWhite(1.0);
  Synthetic s = make(1.5, 0.0, white, 3);
  ErrorSplit e = splitError(s.halves, s.reference, 0.0, white);
  EXPECT_NEAR(e.noiseRms, 0.0, 1e-6);
  EXPECT_NEAR(e.biasRms, e.total.rms, 1e-9);
}

}  // namespace
}  // namespace prisme::analysis
