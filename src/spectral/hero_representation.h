#pragma once
// hero:N: N stochastic wavelengths per path (Wilkie, Nawaz, Droske, Weidlich, Hanika,
// "Hero Wavelength Spectral Sampling", EGSR 2014). Every wavelength is importance sampled
// with pbrt-v4's visible-range warp, at the hero's number rotated by j/N (u + j/N mod 1,
// pbrt-v4's SampledWavelengths::SampleVisible): the N wavelengths are stratified in the
// warp's distribution, one in each of its N equal-probability parts, and each is weighted by
// its own pdf, 1 / (N p(λ_j)). Rotating the wavelength itself by Λ/N instead (the paper's
// form) puts the rotations where the warp would not: with the hero near 550 nm, hero:2's
// second wavelength falls past 780 nm, where the eye sees nothing, and hero:2 was noisier
// than hero:1.
#include <algorithm>

#include "spectral/cie.h"
#include "spectral/representation.h"

namespace prisme {

// pbrt-v4's visible-wavelength warp: pdf ∝ 1/cosh²(0.0072 (λ - 538)) on [360, 830].
float sampleVisibleWavelength(float u);
float visibleWavelengthPdf(float nm);

// The warp's sample for u and its pdf there. With λ = 538 - atanh(x) / 0.0072 and x linear
// in u, the pdf c / cosh²(0.0072 (λ - 538)) is c (1 - x²): no exp, no division.
struct WarpSample {
  float nm;
  double pdf;
};
WarpSample sampleVisibleWarp(float u);

template <int N>
class HeroRepresentation {
 public:
  static constexpr int kCapacity = N;
  static constexpr bool kFixedWavelengths = false;
  using Spectrum = SampledSpectrum<N>;

  explicit HeroRepresentation(int count = N) : count_(count) {}

  std::string name() const { return "hero:" + std::to_string(count_); }
  int channelCount() const { return count_; }

  Wavelengths<N> sampleWavelengths(float u) const {
    Wavelengths<N> wl;
    wl.count = count_;
    for (int j = 0; j < count_; ++j) {
      // In double: u + j/N in float can round onto the next part (0.99999994 + 0.5 is 1.5).
      double uj = u + static_cast<double>(j) / count_;
      if (uj >= 1.0) uj -= 1.0;
      const WarpSample w = sampleVisibleWarp(std::min(static_cast<float>(uj), 0x1.fffffep-1f));
      wl.nm[j] = wl.observed[j] = w.nm;
      wl.weight[j] = static_cast<float>(1.0 / (count_ * w.pdf));
    }
    return wl;
  }

  Spectrum project(const SpectralCurve& curve, CurveRole, const Wavelengths<N>& wl) const {
    Spectrum out;
    for (int j = 0; j < wl.count; ++j) out[j] = static_cast<float>(curve.eval(wl.nm[j]));
    return out;
  }

  Vec3d toXyz(const Spectrum& s, const Wavelengths<N>& wl) const {
    const Observer& obs = cie1931();
    Vec3d xyz(0.0);
    for (int j = 0; j < wl.count; ++j)
      if (wl.weight[j] != 0.0f)
        xyz += obs.eval(wl.observed[j]) * static_cast<double>(s[j] * wl.weight[j]);
    return xyz / obs.yIntegral;
  }

  // Dispersion: only the hero continues, as a single-wavelength estimator.
  float terminateSecondary(Wavelengths<N>& wl, float) const {
    if (wl.keptChannel >= 0) return 1.0f;
    wl.keptChannel = 0;
    wl.weight[0] = 1.0f / visibleWavelengthPdf(wl.observed[0]);
    for (int j = 1; j < N; ++j) wl.weight[j] = 0.0f;
    return 1.0f;
  }

  std::optional<ChannelMatrix<N>> projectReradiation(const BispectralFunction&,
                                                     std::string& why) const {
    // No matrix: hero samples an excitation wavelength per channel at a fluorescent vertex
    // instead (materials/reradiation_sampler.h).
    why = "hero samples reradiation per wavelength instead of projecting a matrix";
    return std::nullopt;
  }

 private:
  int count_;
};

}  // namespace prisme
