// hero:N is an unbiased estimator of XYZ, for smooth and for spiky spectra.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "core/rng.h"
#include "core/sampler.h"
#include "spectral/hero_representation.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

TEST(VisibleWavelengthWarp, PdfIntegratesToOneOverTheVisibleRange) {
  double sum = 0.0;
  for (double nm = 360.0; nm < 830.0; nm += 0.01)
    sum += visibleWavelengthPdf(static_cast<float>(nm + 0.005)) * 0.01;
  EXPECT_NEAR(sum, 1.0, 2e-3);
}

// hero samples wavelengths continuously, so it estimates the integral of the curves as
// the renderer evaluates them (linear between table entries): `continuous` below. The
// reference `prisme compare` measures against is the CIE 015 summation at the data's
// tabulation interval (5 nm for the CIE tables, full:5; 0.5 nm for the modelled mercury
// lines): `reference`. The check is against the reference, allowing exactly the
// interpolation term |continuous - reference|, which is itself bounded (0.4% of the
// channel for the spiky F11, the largest among the CIE illuminants) and printed: hero is
// unbiased for the continuous integral, and that integral is the reference up to that term.
//
// The wavelength numbers come from `u(i)`: by default an independent stream; the render
// loop's sampler dimension is checked too (EstimatorIsUnbiasedThroughTheRenderSampler). For
// stratified numbers the sample standard error overstates the true one, so the bound is
// conservative there.
using UniformDraw = std::function<float(int)>;
UniformDraw independentStream() {
  auto rng = std::make_shared<Rng>(7, 11);
  return [rng](int) { return rng->nextFloat(); };
}

template <int N>
void expectUnbiased(const HeroRepresentation<N>& hero, const SpectralCurve& s, int n,
                    double tableStep, const UniformDraw& u = independentStream()) {
  Vec3d reference = spectrumToXyz(s, cie1931(), tableStep);
  Vec3d continuous = spectrumToXyz(s, cie1931(), 0.1);
  Vec3d sum(0.0), sum2(0.0);
  for (int i = 0; i < n; ++i) {
    auto wl = hero.sampleWavelengths(u(i));
    Vec3d v = hero.toXyz(hero.project(s, CurveRole::Emission, wl), wl);
    sum += v;
    sum2 += v * v;
  }
  Vec3d mean = sum / double(n);
  for (int c = 0; c < 3; ++c) {
    double var = sum2[c] / n - mean[c] * mean[c];
    double stderror = std::sqrt(var / n);
    double interpolation = std::abs(continuous[c] - reference[c]);
    EXPECT_LE(interpolation, 0.004 * reference[c]) << s.describe() << " channel " << c;
    // 5 standard errors: a false alarm has probability ~6e-7 per check.
    EXPECT_NEAR(mean[c], reference[c],
                5.0 * stderror + interpolation + 1e-4 * std::abs(reference[c]))
        << hero.name() << " channel " << c << " " << s.describe() << ": standard error " << stderror
        << ", interpolation term " << interpolation;
  }
}

TEST(Hero, EstimatorIsUnbiasedForSmoothD65) {
  expectUnbiased(HeroRepresentation<4>(4), *namedSpectrum("d65"), 200000, 5.0);
  expectUnbiased(HeroRepresentation<1>(1), *namedSpectrum("d65"), 200000, 5.0);
}

TEST(Hero, EstimatorIsUnbiasedForSpikyF11) {
  expectUnbiased(HeroRepresentation<4>(4), *namedSpectrum("f11"), 400000, 5.0);
  expectUnbiased(HeroRepresentation<16>(16), *namedSpectrum("f11"), 100000, 5.0);
}

TEST(Hero, EstimatorIsUnbiasedForANarrowMercuryLine) {
  // Tabulated every 0.5 nm: its CIE summation is at that interval (full:5 would miss lines).
  expectUnbiased(HeroRepresentation<4>(4), *namedSpectrum("blacklight_365"), 400000, 0.5);
}

// The render loop's wavelength dimension (core/sampler.h), as a render uses it: many
// pixels with a few samples each (16 per pixel), and one pixel with many samples.
TEST(Hero, EstimatorIsUnbiasedThroughTheRenderSampler) {
  for (SamplerKind kind : {SamplerKind::Sobol, SamplerKind::Independent}) {
    UniformDraw manyPixels = [kind](int i) {
      return Sampler(kind, 5, static_cast<uint64_t>(i / 16), static_cast<uint32_t>(i % 16))
          .get1D(sample_dim::kWavelength);
    };
    UniformDraw onePixel = [kind](int i) {
      return Sampler(kind, 5, 12345, static_cast<uint32_t>(i)).get1D(sample_dim::kWavelength);
    };
    expectUnbiased(HeroRepresentation<4>(4), *namedSpectrum("f11"), 200000, 5.0, manyPixels);
    expectUnbiased(HeroRepresentation<4>(4), *namedSpectrum("f11"), 200000, 5.0, onePixel);
    expectUnbiased(HeroRepresentation<4>(4), *namedSpectrum("blacklight_365"), 200000, 0.5,
                   manyPixels);
  }
}

TEST(Hero, TerminatedSecondaryWavelengthsLeaveAnUnbiasedSingleWavelengthEstimator) {
  HeroRepresentation<4> hero(4);
  CurvePtr d65 = namedSpectrum("d65");
  Vec3d ref = spectrumToXyz(*d65, cie1931(), 5.0);  // the reference quantity, as above
  Rng rng(3, 5);
  Vec3d sum(0.0);
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    auto wl = hero.sampleWavelengths(rng.nextFloat());
    EXPECT_EQ(hero.terminateSecondary(wl, 0.3f), 1.0f);
    EXPECT_EQ(wl.keptChannel, 0);
    EXPECT_EQ(wl.weight[1], 0.0f);
    sum += hero.toXyz(hero.project(*d65, CurveRole::Emission, wl), wl);
  }
  EXPECT_NEAR(sum.y / n, ref.y, 0.01 * ref.y);
}

// Wavelength j is the warp of the hero's number rotated by j/N: one wavelength in each of
// the warp's N equal-probability parts, all in range.
TEST(Hero, RotatedNumbersPutOneWavelengthInEachEqualProbabilityPartOfTheWarp) {
  for (int count : {2, 3, 4}) {
    HeroRepresentation<4> hero(count);
    for (float u : {0.0f, 0.3f, 0.7f, 0.99999994f}) {
      auto wl = hero.sampleWavelengths(u);
      std::vector<bool> part(count, false);
      for (int j = 0; j < count; ++j) {
        double uj = u + static_cast<double>(j) / count;
        if (uj >= 1.0) uj -= 1.0;
        EXPECT_EQ(wl.nm[j], sampleVisibleWavelength(static_cast<float>(uj)))
            << "hero:" << count << " u = " << u;
        EXPECT_GE(wl.nm[j], 360.0f);
        EXPECT_LE(wl.nm[j], 830.0f);
        part[std::min(count - 1, static_cast<int>(uj * count))] = true;
      }
      EXPECT_EQ(std::count(part.begin(), part.end(), true), count) << "hero:" << count;
    }
  }
}

// Each added wavelength lowers the estimator's variance: for the luminance of D65 and of a
// saturated reflectance under it, hero:2 has at most 0.6 times hero:1's variance and hero:4 at
// most 0.6 times hero:2's (exact variances over a fine grid of u). Rotating the wavelength
// itself by Λ/N left hero:2's second wavelength mostly past 780 nm, where it sees nothing:
// hero:2 was about as noisy as hero:1.
TEST(Hero, EveryAddedWavelengthLowersTheVariance) {
  const CurvePtr d65 = namedSpectrum("d65");
  const auto blueish = [&](double nm) { return d65->eval(nm) * (nm < 500.0 ? 0.9 : 0.05); };
  for (int which = 0; which < 2; ++which) {
    const auto variance = [&](auto hero) {
      constexpr int kGrid = 200000;
      double sum = 0.0, sum2 = 0.0;
      for (int i = 0; i < kGrid; ++i) {
        auto wl = hero.sampleWavelengths((i + 0.5f) / kGrid);
        decltype(hero.project(*d65, CurveRole::Emission, wl)) s;
        for (int j = 0; j < wl.count; ++j)
          s[j] = static_cast<float>(which == 0 ? d65->eval(wl.nm[j]) : blueish(wl.nm[j]));
        const double y = hero.toXyz(s, wl).y;
        sum += y;
        sum2 += y * y;
      }
      return sum2 / kGrid - sqr(sum / kGrid);
    };
    const double v1 = variance(HeroRepresentation<1>(1)), v2 = variance(HeroRepresentation<2>(2)),
                 v4 = variance(HeroRepresentation<4>(4));
    EXPECT_LT(v2, 0.6 * v1) << (which == 0 ? "d65" : "blue under d65") << ": " << v1 << " " << v2;
    EXPECT_LT(v4, 0.6 * v2) << (which == 0 ? "d65" : "blue under d65") << ": " << v2 << " " << v4;
  }
}

// sampleWavelengths takes the warp's pdf from e = exp(2 · 0.0072 (λ - 538)) = (1 - x) / (1 + x)
// and atanh from a double log: both must agree with the definitions (atanh,
// visibleWavelengthPdf) to float rounding, at every u including the ends of [0, 1).
TEST(Hero, WarpWavelengthIsTheAtanhFormToFloatRounding) {
  for (int i = 0; i <= 100000; ++i) {
    const float u = std::min(static_cast<float>(i) / 100000.0f, 0.99999994f);
    const long double x = 0.85691062f - 1.82750197f * u;
    const long double exact = 538.0L - static_cast<long double>(138.888889f) * atanhl(x);
    // 3 float ulps of 830 nm: the float rounding of atanh, of the product and of the sum.
    ASSERT_NEAR(sampleVisibleWavelength(u), static_cast<double>(exact), 2e-4) << "u = " << u;
  }
}

TEST(Hero, EachWeightIsOneOverNTimesItsWavelengthsPdf) {
  for (int count : {1, 3, 4}) {
    HeroRepresentation<4> hero(count);
    for (int i = 0; i <= 20000; ++i) {
      const float u = std::min(static_cast<float>(i) / 20000.0f, 0.99999994f);
      auto wl = hero.sampleWavelengths(u);
      for (int j = 0; j < count; ++j)
        ASSERT_NEAR(wl.weight[j] * count * visibleWavelengthPdf(wl.nm[j]), 1.0, 2e-6)
            << "hero:" << count << " u = " << u;
      for (int j = count; j < 4; ++j) ASSERT_EQ(wl.weight[j], 0.0f);
    }
  }
}

}  // namespace
}  // namespace prisme
