#pragma once
// Chi-square goodness-of-fit test of a direction sampler against the density it claims, in
// the style of pbrt-v4's bsdfs_test.cpp and Nori's warptest: a (θ, φ) histogram of sampled
// directions over the whole sphere is compared with the expected counts obtained by
// integrating the pdf over each bin (nested adaptive Simpson). Bins expecting fewer than
// minExpected samples are pooled (Cochran's rule), and the significance level is Šidák
// corrected for the number of tests in the suite, so a suite of K tests fails by chance
// with probability `significance` in total.
//
// Samples the sampler rejects (nullopt) count as lost mass: the expected counts use the
// total number of attempts, so a pdf that claims more (or less) than is actually sampled
// fails, as does one with the right total but the wrong shape.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "core/math.h"
#include "core/rng.h"

namespace prisme::stats {

struct ChiSquareOptions {
  int thetaBins = 40;  // even, so the horizon θ = π/2 is a bin edge
  int phiBins = 80;
  int64_t samples = 1000000;
  double minExpected = 5.0;
  double significance = 0.01;
  int testCount = 1;  // Šidák correction: this test is one of testCount
  uint64_t seed = 0x5eed;
};

struct ChiSquareResult {
  bool passed = false;
  double statistic = 0.0;
  int dof = 0;
  double pValue = 0.0;
  double threshold = 0.0;    // the Šidák-corrected significance the p-value must reach
  double pdfIntegral = 0.0;  // ∫ pdf over the sphere, by the same quadrature
  int64_t validSamples = 0;  // samples that returned a direction
  std::string message;       // what was compared and, on failure, the worst bins
};

using DirectionSampler = std::function<std::optional<Vec3>(Rng&)>;
using DirectionPdf = std::function<double(const Vec3&)>;

ChiSquareResult chiSquareTest(const DirectionSampler& sample, const DirectionPdf& pdf,
                              const ChiSquareOptions& options = {});

// Per-test level such that K independent tests reject a true hypothesis with probability α.
double sidakSignificance(double alpha, int testCount);
// P(X >= x) for X ~ χ²(dof).
double chiSquareSurvival(double x, double dof);
// Regularised upper incomplete gamma Q(a, x), by series or continued fraction (Press et al.,
// "Numerical Recipes" §6.2 formulas).
double regularizedGammaQ(double a, double x);

}  // namespace prisme::stats
