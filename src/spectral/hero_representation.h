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
#include <bit>
#include <cstdint>

#include "spectral/cie.h"
#include "spectral/representation.h"

namespace prisme {

// pbrt-v4's visible-wavelength warp: pdf ∝ 1/cosh²(0.0072 (λ - 538)) on [360, 830].
float sampleVisibleWavelength(float u);
float visibleWavelengthPdf(float nm);

// The warp's pdf at 360 and at 830 nm, for a u whose wavelength rounds outside the range.
extern const float kVisibleWarpPdfAtEnds[2];

namespace detail {
// Four floats (ints) in one SIMD register: GCC's and clang's vector extensions, so the
// four lanes' arithmetic is one instruction each on any x86-64 (SSE2) or ARM (NEON).
typedef float Float4 __attribute__((vector_size(16)));
typedef int32_t Int4 __attribute__((vector_size(16)));

inline Float4 select(Int4 mask, Float4 a, Float4 b) {
  return (Float4)((mask & (Int4)a) | (~mask & (Int4)b));
}

// log x for positive normal floats, branch-free: x = m 2^e with m in [sqrt(1/2), sqrt(2)),
// and log(m) by the minimax polynomial of Cephes' logf (Moshier, "Methods and Programs for
// Mathematical Functions", 1989), within 2 float ulps. The library's log was most of the
// warp's cost.
inline Float4 logPositive(Float4 x) {
  const Int4 bits = (Int4)x;
  Int4 e = ((bits >> 23) & 0xff) - 126;
  Float4 m = (Float4)((bits & 0x007fffff) | 0x3f000000);  // in [0.5, 1)
  const Int4 low = m < 0.70710678f;                       // -1 where true
  e += low;
  m = select(low, m + m - 1.0f, m - 1.0f);
  const Float4 z = m * m;
  Float4 y = ((((((((7.0376836292e-2f * m - 1.1514610310e-1f) * m + 1.1676998740e-1f) * m -
                   1.2420140846e-1f) *
                      m +
                  1.4249322787e-1f) *
                     m -
                 1.6668057665e-1f) *
                    m +
                2.0000714765e-1f) *
                   m -
               2.4999993993e-1f) *
                  m +
              3.3333331174e-1f) *
             m * z;
  const Float4 fe = __builtin_convertvector(e, Float4);
  y += -2.12194440e-4f * fe;
  y += -0.5f * z;
  return m + y + 0.693359375f * fe;
}

// The warp of four numbers at once (below).
inline void sampleVisibleWarp4(const float* u, float* nm, float* pdf) {
  Float4 uv;
  __builtin_memcpy(&uv, u, sizeof uv);
  // atanh(x) = log((1 + x) / (1 - x)) / 2 with |x| <= 0.971: 1 ± x are exact or within
  // half an ulp, and atanh is within 2.5e-7 of the exact value at every u in [0, 1).
  const Float4 x = 0.85691062f - 1.82750197f * uv;
  const Float4 w = 538.0f - 138.888889f * (0.5f * logPositive((1.0f + x) / (1.0f - x)));
  const Float4 lo = Float4{} + static_cast<float>(kLambdaMin);
  const Float4 hi = Float4{} + static_cast<float>(kLambdaMax);
  const Int4 below = w<lo, above = w> hi;
  const Float4 clamped = select(below, lo, select(above, hi, w));
  // 138.888889 · 0.0072 = 1 to 1e-9, so 1/cosh² of the pdf's argument is 1/cosh²(atanh x)
  // = 1 - x². A wavelength clamped at an end takes the pdf there.
  const Float4 inside = 0.0039398042f * (1.0f - x * x);
  const Float4 p = select(below, Float4{} + kVisibleWarpPdfAtEnds[0],
                          select(above, Float4{} + kVisibleWarpPdfAtEnds[1], inside));
  __builtin_memcpy(nm, &clamped, sizeof clamped);
  __builtin_memcpy(pdf, &p, sizeof p);
}
}  // namespace detail

// The warp's sample for each of N numbers u and its pdf there. With λ = 538 - atanh(x) /
// 0.0072 and x linear in u, the pdf c / cosh²(0.0072 (λ - 538)) is c (1 - x²): no exp.
// Four at a time in SIMD lanes: one after another, their chains of dependent operations
// (a division and a degree-9 polynomial) were a tenth of a hero:4 render's time. Every
// lane computes the same operations, so a number gives the same wavelength in any lane.
// Constants from pbrt-v4 (SampleVisibleWavelengths / VisibleWavelengthsPDF), a fit of the
// CIE Y curve that keeps the pdf positive over the whole visible range.
template <int N>
inline void sampleVisibleWarps(const float* u, float* nm, float* pdf) {
  constexpr int kChunks = (N + 3) / 4;
  float uPadded[4 * kChunks] = {}, nmPadded[4 * kChunks], pdfPadded[4 * kChunks];
  for (int j = 0; j < N; ++j) uPadded[j] = u[j];
  for (int c = 0; c < kChunks; ++c)
    detail::sampleVisibleWarp4(uPadded + 4 * c, nmPadded + 4 * c, pdfPadded + 4 * c);
  for (int j = 0; j < N; ++j) {
    nm[j] = nmPadded[j];
    pdf[j] = pdfPadded[j];
  }
}

struct WarpSample {
  float nm;
  float pdf;
};
WarpSample sampleVisibleWarp(float u);

template <int N>
class HeroRepresentation {
 public:
  static constexpr int kCapacity = N;
  static constexpr bool kFixedWavelengths = false;
  using Spectrum = SampledSpectrum<N>;

  explicit HeroRepresentation(int count = N) : count_(count) {
    for (int j = 0; j < N; ++j) offsets_[j] = static_cast<double>(j) / count_;
  }

  std::string name() const { return "hero:" + std::to_string(count_); }
  int channelCount() const { return count_; }

  Wavelengths<N> sampleWavelengths(float u) const {
    // In double: u + j/N in float can round onto the next part (0.99999994 + 0.5 is 1.5).
    // All N lanes are warped (the unused ones harmlessly), so the loops vectorise.
    float uj[N], nm[N], pdf[N];
    for (int j = 0; j < N; ++j) {
      double v = u + offsets_[j];
      v = v >= 1.0 ? v - 1.0 : v;
      uj[j] = std::min(static_cast<float>(v), 0x1.fffffep-1f);
    }
    sampleVisibleWarps<N>(uj, nm, pdf);
    Wavelengths<N> wl;
    wl.count = count_;
    for (int j = 0; j < N; ++j) {
      wl.nm[j] = wl.observed[j] = j < count_ ? nm[j] : 0.0f;
      wl.weight[j] = j < count_ ? 1.0f / (static_cast<float>(count_) * pdf[j]) : 0.0f;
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
        // In double: the weight, up to ~4e3, would take a finite radiance above ~1e35 past
        // float's range.
        xyz += obs.eval(wl.observed[j]) * (static_cast<double>(s[j]) * wl.weight[j]);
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
  double offsets_[N] = {};  // j / count_, the rotation of wavelength j's number
};

}  // namespace prisme
