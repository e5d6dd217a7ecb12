#pragma once
// hero:N: N stochastic wavelengths per path (Wilkie, Nawaz, Droske, Weidlich, Hanika,
// "Hero Wavelength Spectral Sampling", EGSR 2014). The hero wavelength is importance
// sampled with pbrt-v4's visible-range warp; the others are rotations of it by multiples
// of Λ/N over [360, 830] nm. Every channel is weighted by the balance heuristic over the
// N rotation techniques, which for rotations reduces to 1 / Σ_i p(λ_i) for every channel.
#include "spectral/cie.h"
#include "spectral/representation.h"

namespace prisme {

// pbrt-v4's visible-wavelength warp: pdf ∝ 1/cosh²(0.0072 (λ - 538)) on [360, 830].
float sampleVisibleWavelength(float u);
float visibleWavelengthPdf(float nm);

// The warp's sample for u with e = exp(2 · 0.0072 (λ - 538)) at it, the quantity its pdf is
// made of (pdf = c 4e / (e + 1)²), obtained without an exp: λ = 538 - atanh(x) / 0.0072
// with x linear in u, and exp(-2 atanh(x)) = (1 - x) / (1 + x).
struct WarpSample {
  float nm;
  double e;
};
WarpSample sampleVisibleWarp(float u);
// c 4e / (e + 1)², the pdf at the wavelength whose e is given (0 outside [360, 830] is the
// caller's to decide).
inline double visibleWarpPdfFromExp(double e) {
  return 0.0039398042 * 4.0 * e / ((e + 1.0) * (e + 1.0));
}
// exp(2 · 0.0072 · shiftNm): how e scales when the wavelength moves by shiftNm.
double visibleWarpExpFactor(double shiftNm);

template <int N>
class HeroRepresentation {
 public:
  static constexpr int kCapacity = N;
  static constexpr bool kFixedWavelengths = false;
  using Spectrum = SampledSpectrum<N>;

  explicit HeroRepresentation(int count = N) : count_(count) {
    // Channel j is the hero moved by j Λ/N, or by j Λ/N - Λ where that leaves the range:
    // its e is the hero's times one of these two constants (no exp per channel).
    const double range = kLambdaMax - kLambdaMin;
    for (int j = 0; j < count_; ++j) {
      const double shift = range * j / count_;
      rotationExp_[j] = visibleWarpExpFactor(shift);
      wrappedExp_[j] = visibleWarpExpFactor(shift - range);
    }
  }

  std::string name() const { return "hero:" + std::to_string(count_); }
  int channelCount() const { return count_; }

  Wavelengths<N> sampleWavelengths(float u) const {
    Wavelengths<N> wl;
    wl.count = count_;
    const float range = static_cast<float>(kLambdaMax - kLambdaMin);
    const WarpSample hero = sampleVisibleWarp(u);
    double pdfSum = 0.0;
    for (int j = 0; j < count_; ++j) {
      float nm = hero.nm + range * static_cast<float>(j) / static_cast<float>(count_);
      const bool wrapped = nm > static_cast<float>(kLambdaMax);
      if (wrapped) nm -= range;
      wl.nm[j] = wl.observed[j] = nm;
      pdfSum += visibleWarpPdfFromExp(hero.e * (wrapped ? wrappedExp_[j] : rotationExp_[j]));
    }
    const float weight = static_cast<float>(1.0 / pdfSum);
    for (int j = 0; j < count_; ++j) wl.weight[j] = weight;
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
  std::array<double, N> rotationExp_{}, wrappedExp_{};
};

}  // namespace prisme
