#pragma once
// Channel values carried along a path: N floats whose meaning (RGB, Meyer samples, hero
// wavelengths, fixed bins) is given by the representation. Capacity N is a compile-time
// constant so the arithmetic vectorises; a representation may use fewer channels and
// keeps the rest at zero.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace prisme {

template <int N>
struct SampledSpectrum {
  std::array<float, N> c{};

  SampledSpectrum() = default;
  explicit SampledSpectrum(float v) { c.fill(v); }

  float& operator[](int i) { return c[i]; }
  float operator[](int i) const { return c[i]; }

#define PRISME_SPECTRUM_OP(op)                                                      \
  SampledSpectrum& operator op##=(const SampledSpectrum& o) {                       \
    for (int i = 0; i < N; ++i) c[i] op## = o.c[i];                                 \
    return *this;                                                                   \
  }                                                                                 \
  SampledSpectrum& operator op##=(float s) {                                        \
    for (int i = 0; i < N; ++i) c[i] op## = s;                                      \
    return *this;                                                                   \
  }                                                                                 \
  friend SampledSpectrum operator op(SampledSpectrum a, const SampledSpectrum& b) { \
    return a op## = b;                                                              \
  }                                                                                 \
  friend SampledSpectrum operator op(SampledSpectrum a, float s) {                  \
    return a op## = s;                                                              \
  }
  PRISME_SPECTRUM_OP(+)
  PRISME_SPECTRUM_OP(-)
  PRISME_SPECTRUM_OP(*)
#undef PRISME_SPECTRUM_OP

  friend SampledSpectrum operator*(float s, SampledSpectrum a) {
    return a *= s;
  }
  SampledSpectrum& operator/=(float s) {
    return *this *= (1.0f / s);
  }
  friend SampledSpectrum operator/(SampledSpectrum a, float s) {
    return a /= s;
  }

  // this += a * b * c * s in one pass (the next-event estimation update of a path).
  void addProduct(const SampledSpectrum& a, const SampledSpectrum& b, const SampledSpectrum& d,
                  float s) {
    for (int i = 0; i < N; ++i) c[i] += a.c[i] * b.c[i] * d.c[i] * s;
  }

  // Channel-wise a / b that yields 0 where b is 0 (padding channels, zero pdfs).
  friend SampledSpectrum safeDiv(const SampledSpectrum& a, const SampledSpectrum& b) {
    SampledSpectrum r;
    for (int i = 0; i < N; ++i) r.c[i] = b.c[i] != 0.0f ? a.c[i] / b.c[i] : 0.0f;
    return r;
  }

  // Reductions are written branch-free with four partial results so that GCC vectorises
  // them (a scalar max/early-exit loop was a visible cost for 96-channel spectra).
  // Integer forms (GCC 12 does not vectorise the float comparisons): |x| bits all zero,
  // for +0 and -0 alike; NaN is not zero.
  bool isZero() const {
    uint32_t bits = 0;
    for (int i = 0; i < N; ++i) bits |= std::bit_cast<uint32_t>(c[i]) & 0x7fffffffu;
    return bits == 0;
  }
  float maxValue() const {
    if constexpr (N % 4 == 0) {
      float m[4] = {c[0], c[1], c[2], c[3]};
      for (int i = 4; i < N; i += 4)
        for (int k = 0; k < 4; ++k) m[k] = m[k] > c[i + k] ? m[k] : c[i + k];
      float a = m[0] > m[1] ? m[0] : m[1], b = m[2] > m[3] ? m[2] : m[3];
      return a > b ? a : b;
    } else {
      float m = c[0];
      for (float v : c) m = v > m ? v : m;
      return m;
    }
  }
  float sum() const {
    float s = 0.0f;
    for (float v : c) s += v;
    return s;
  }
  // An exponent field of all ones (Inf, NaN) carries into the sign bit after adding one
  // exponent step; branch-free over integer bits, so it vectorises.
  bool allFinite() const {
    uint32_t bad = 0;
    for (int i = 0; i < N; ++i)
      bad |= ((std::bit_cast<uint32_t>(c[i]) & 0x7f800000u) + 0x00800000u) & 0x80000000u;
    return bad == 0;
  }
};

}  // namespace prisme
