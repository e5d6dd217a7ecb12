// The noise/bias split on synthetic images whose bias and noise are known: the estimator
// must recover both from the two halves alone, give an honest standard error, and call a
// bias "not resolved" where the noise hides it instead of inventing one.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/error_split.h"
#include "spectral/ciede2000.h"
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

Vec3d chartLab(size_t i) {
  return Vec3d(40.0 + 20.0 * (i % 3), -10.0 + 10.0 * (i % 5), 5.0 * (i % 4));
}

Synthetic make(double bias, double sigma, const Vec3d& white, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, sigma);
  Synthetic s{XyzImage(kW, kH), XyzImage(kW, kH), {XyzImage(kW, kH), XyzImage(kW, kH)}};
  for (size_t i = 0; i < s.reference.size(); ++i) {
    Vec3d lab = chartLab(i);
    s.reference.pixels[i] = color::labToXyz(lab, white);
    Vec3d shifted = lab + Vec3d(0.0, 0.0, bias);
    s.clean.pixels[i] = color::labToXyz(shifted, white);
    s.halves.a.pixels[i] = color::labToXyz(shifted + Vec3d(n(rng), n(rng), n(rng)), white);
    s.halves.b.pixels[i] = color::labToXyz(shifted + Vec3d(n(rng), n(rng), n(rng)), white);
  }
  return s;
}

// Colour noise as a spectral renderer makes it: each half is the clean image times
// independent per-channel factors (1 + rel * N(0,1)) in XYZ, with sppA, sppB samples
// (the relative noise of a half scales as 1 / sqrt(spp)).
HalfPair xyzNoise(const XyzImage& clean, double rel, double sppA, double sppB, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  HalfPair h{XyzImage(clean.width, clean.height), XyzImage(clean.width, clean.height), sppA, sppB};
  for (size_t i = 0; i < clean.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      h.a.pixels[i][c] = clean.pixels[i][c] * (1.0 + rel / std::sqrt(sppA) * n(rng));
      h.b.pixels[i][c] = clean.pixels[i][c] * (1.0 + rel / std::sqrt(sppB) * n(rng));
    }
  return h;
}

TEST(ErrorSplit, RecoversBiasAndNoise) {
  const Vec3d white = labWhite(1.0);
  for (double bias : {0.0, 1.0, 3.0})
    for (double sigma : {0.3, 1.0}) {
      Synthetic s = make(bias, sigma, white, 7);
      ErrorSplit e = splitError(s.halves, makeSplitReference(s.reference, white));
      // Truth, from the images the estimator never sees.
      double trueBias = errorStats(deltaE2000Map(s.clean, s.reference, white).values).rms;
      double trueNoise = errorStats(deltaE2000Map(s.halves.mean(), s.clean, white).values).rms;
      EXPECT_NEAR(e.noiseRms, trueNoise, 0.08 * trueNoise) << bias << " " << sigma;
      EXPECT_NEAR(e.biasRms, trueBias, 0.1 * trueNoise + 0.05 * trueBias) << bias << " " << sigma;
      if (bias > 0.0) {
        EXPECT_TRUE(e.biasResolved) << bias << " " << sigma;
      }
      EXPECT_GE(e.total.mean, 0.0);
    }
}

TEST(ErrorSplit, ReferenceNoiseIsRemovedToo) {
  const Vec3d white = labWhite(1.0);
  Synthetic test = make(2.0, 0.2, white, 11);
  // A noisy reference: the halves of a render of the reference itself.
  Synthetic ref = make(0.0, 0.8, white, 12);
  SplitReference noisy = makeSplitReference(ref.halves.mean(), white, &ref.halves);
  SplitReference unknown = makeSplitReference(ref.halves.mean(), white);
  ErrorSplit with = splitError(test.halves, noisy);
  ErrorSplit without = splitError(test.halves, unknown);
  double trueBias = errorStats(deltaE2000Map(test.clean, test.reference, white).values).rms;
  EXPECT_NEAR(with.biasRms, trueBias, 0.1 * trueBias);
  EXPECT_GT(without.biasRms, with.biasRms);
  EXPECT_NEAR(with.referenceNoiseRms, noisy.noiseRms(), 1e-12);
  EXPECT_NEAR(noisy.noiseRms(), pairNoiseRms(ref.halves, white), 1e-12);
}

TEST(ErrorSplit, IdenticalHalvesHaveNoNoise) {
  const Vec3d white = labWhite(1.0);
  Synthetic s = make(1.5, 0.0, white, 3);
  ErrorSplit e = splitError(s.halves, makeSplitReference(s.reference, white));
  EXPECT_NEAR(e.noiseRms, 0.0, 1e-6);
  EXPECT_NEAR(e.biasRms, e.linearRms, 1e-9);
  EXPECT_NEAR(e.biasRms, e.total.rms, 0.02 * e.total.rms);
  EXPECT_TRUE(e.biasResolved);
}

TEST(ErrorSplit, LocalMetricReproducesDeltaE2000ForSmallDifferences) {
  const Vec3d white = labWhite(0.8);
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  for (size_t i = 0; i < 60; ++i) {
    Vec3d x = color::labToXyz(chartLab(i) + Vec3d(0.0, 0.0, -20.0 * (i % 2)), white);
    Metric g = localDeltaE2000Metric(x, white);
    Vec3d d = 2e-4 * Vec3d(n(rng), n(rng), n(rng));
    double de = color::deltaE2000(color::xyzToLab(x, white), color::xyzToLab(x + d, white));
    EXPECT_NEAR(std::sqrt(quadraticForm(g, d)), de, 0.02 * de) << i;
  }
}

// The earlier estimator: dE2000 itself applied to the noisy halves.
double earlierBiasRms(const HalfPair& h, const XyzImage& reference, const Vec3d& white) {
  double total = errorStats(deltaE2000Map(h.mean(), reference, white).values).rms;
  double halves = errorStats(deltaE2000Map(h.a, h.b, white).values).rms / 2.0;
  return std::sqrt(std::max(0.0, total * total - halves * halves));
}

// The property the earlier estimator lacked: an unbiased image with large colour noise
// (hero:4 at a few spp) has no bias to report.
TEST(ErrorSplit, ZeroBiasUnderLargeNoiseIsNotReportedAsBias) {
  const Vec3d white = labWhite(1.0);
  Synthetic s = make(0.0, 0.0, white, 1);
  SplitReference ref = makeSplitReference(s.reference, white);
  std::mt19937 rng(17);
  for (double rel : {0.2, 0.4}) {
    HalfPair h = xyzNoise(s.reference, rel, 4.0, 4.0, rng);
    ErrorSplit e = splitError(h, ref);
    EXPECT_GT(e.noiseRms, 5.0) << rel;  // the regime where the earlier form broke:
    EXPECT_GT(earlierBiasRms(h, s.reference, white), 0.3 * e.noiseRms) << rel;
    EXPECT_FALSE(e.biasResolved) << rel << ": bias " << e.biasRms << " noise " << e.noiseRms;
    // What 4096 pixels can resolve at this noise: about a third of it.
    EXPECT_LT(e.biasRmsUpper, 0.4 * e.noiseRms) << rel;
    EXPECT_LT(e.biasRms, 0.3 * e.noiseRms) << rel;
  }
}

// Halves that differ by +-d around the reference: the mean is exact, so the estimate of
// bias^2 is minus the noise, far below 0. The bound on the bias must still be a bound
// (3 standard errors above 0), never the 0 a negative estimate clamps to.
TEST(ErrorSplit, ABiasEstimateFarBelowZeroStillGivesAPositiveUpperBound) {
  const Vec3d white = labWhite(1.0);
  Synthetic s = make(0.0, 0.0, white, 3);
  SplitReference ref = makeSplitReference(s.reference, white);
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 0.05);
  HalfPair h{XyzImage(kW, kH), XyzImage(kW, kH), 4.0, 4.0};
  for (size_t i = 0; i < s.reference.size(); ++i) {
    Vec3d d(n(rng), n(rng), n(rng));
    h.a.pixels[i] = s.reference.pixels[i] * (Vec3d(1.0) + d);
    h.b.pixels[i] = s.reference.pixels[i] * (Vec3d(1.0) - d);
  }
  ErrorSplit e = splitError(h, ref);
  ASSERT_LT(e.biasSquared, -3.0 * e.biasSquaredStdErr);
  EXPECT_FALSE(e.biasResolved);
  EXPECT_NEAR(e.biasRmsUpper, std::sqrt(3.0 * e.biasSquaredStdErr), 1e-12);
  EXPECT_GT(e.biasRmsUpper, 0.0);
}

// A known bias under large noise: the estimate of bias^2 is unbiased and its standard
// error is the spread it really has over independent repetitions.
TEST(ErrorSplit, KnownBiasIsRecoveredWithinItsStandardError) {
  const Vec3d white = labWhite(1.0);
  Synthetic s = make(2.0, 0.0, white, 2);  // clean: b* + 2 everywhere
  SplitReference ref = makeSplitReference(s.reference, white);
  double trueBias2 = 0.0;
  for (size_t i = 0; i < s.clean.size(); ++i)
    trueBias2 += quadraticForm(ref.metric[i], s.clean.pixels[i] - s.reference.pixels[i]);
  trueBias2 /= static_cast<double>(s.clean.size());
  // The linearised truth is the dE2000 truth at this size of bias.
  double trueDe = errorStats(deltaE2000Map(s.clean, s.reference, white).values).rms;
  EXPECT_NEAR(std::sqrt(trueBias2), trueDe, 0.03 * trueDe);

  std::mt19937 rng(23);
  const int reps = 40;
  double sum = 0.0, sum2 = 0.0, se = 0.0;
  for (int k = 0; k < reps; ++k) {
    // Unequal halves, as a time-budget render ends with: 3 parts against 1.
    HalfPair h = xyzNoise(s.clean, 0.2, 6.0, 2.0, rng);
    ErrorSplit e = splitError(h, ref);
    EXPECT_GT(e.noiseRms, 2.0 * std::sqrt(trueBias2));
    sum += e.biasSquared, sum2 += e.biasSquared * e.biasSquared, se += e.biasSquaredStdErr;
    EXPECT_NEAR(e.biasSquared, trueBias2, 4.0 * e.biasSquaredStdErr) << k;
  }
  double mean = sum / reps, spread = std::sqrt((sum2 - sum * sum / reps) / (reps - 1));
  se /= reps;
  EXPECT_NEAR(mean, trueBias2, 4.0 * se / std::sqrt(double(reps)));
  // The reported standard error may err on the large side (it includes the spread of the
  // per-pixel bias), never on the small one.
  EXPECT_GT(se, 0.75 * spread);
  EXPECT_LT(se, 2.0 * spread);
}

TEST(ErrorSplit, UnequalHalvesWeightTheMeanAndTheNoiseBySampleCount) {
  const Vec3d white = labWhite(1.0);
  Synthetic s = make(0.0, 0.0, white, 4);
  SplitReference ref = makeSplitReference(s.reference, white);
  std::mt19937 rng(29);
  HalfPair h = xyzNoise(s.reference, 0.05, 7.0, 1.0, rng);
  EXPECT_NEAR(h.noiseFactor(), 7.0 / 64.0, 1e-12);
  ErrorSplit e = splitError(h, ref);
  // Truth: the linearised rms of the mean image's noise (the reference is the clean image).
  XyzImage mean = h.mean();
  double truth = 0.0;
  for (size_t i = 0; i < mean.size(); ++i)
    truth += quadraticForm(ref.metric[i], mean.pixels[i] - s.reference.pixels[i]);
  truth = std::sqrt(truth / static_cast<double>(mean.size()));
  EXPECT_NEAR(e.noiseRms, truth, 0.06 * truth);
  EXPECT_NEAR(e.linearRms, truth, 1e-9);
}

}  // namespace
}  // namespace prisme::analysis
