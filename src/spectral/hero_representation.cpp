#include "spectral/hero_representation.h"

#include <bit>
#include <cmath>
#include <cstdint>

namespace prisme {

namespace {

// log x for a positive normal float, branch-free: x = m 2^e with m in [sqrt(1/2), sqrt(2)),
// and log(m) by the minimax polynomial of Cephes' logf (Moshier, "Methods and Programs for
// Mathematical Functions", 1989), within 2 float ulps. Every hero wavelength takes one; the
// library's log was most of the warp's cost.
float logPositive(float x) {
  const uint32_t bits = std::bit_cast<uint32_t>(x);
  int e = static_cast<int>((bits >> 23) & 0xffu) - 126;
  float m = std::bit_cast<float>((bits & 0x007fffffu) | 0x3f000000u);  // in [0.5, 1)
  const bool low = m < 0.70710678f;
  e -= low ? 1 : 0;
  m = low ? m + m - 1.0f : m - 1.0f;
  const float z = m * m;
  float y = ((((((((7.0376836292e-2f * m - 1.1514610310e-1f) * m + 1.1676998740e-1f) * m -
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
  const float fe = static_cast<float>(e);
  y += -2.12194440e-4f * fe;
  y += -0.5f * z;
  return m + y + 0.693359375f * fe;
}

}  // namespace

// Constants from pbrt-v4 (SampleVisibleWavelengths / VisibleWavelengthsPDF), a fit of the
// CIE Y curve that keeps the pdf positive over the whole visible range.
WarpSample sampleVisibleWarp(float u) {
  // atanh(x) = log((1 + x) / (1 - x)) / 2, the ratio in double (|x| <= 0.971, so 1 - x
  // never cancels) and its log in float: within 1.3e-7 of the exact atanh for every x of u
  // in [0, 1), as atanhf, at a fraction of its cost.
  const double x = 0.85691062f - 1.82750197f * u;
  const double ratio = (1.0 + x) / (1.0 - x);
  const float atanhX = 0.5f * logPositive(static_cast<float>(ratio));
  const float nm = 538.0f - 138.888889f * atanhX;
  const float clamped =
      std::clamp(nm, static_cast<float>(kLambdaMin), static_cast<float>(kLambdaMax));
  // 138.888889 · 0.0072 = 1 to 1e-9, so 1/cosh² of the pdf's argument is 1/cosh²(atanh x)
  // = 1 - x². u in [0, 1) stays inside [360, 830] (360.1 to 829.9 nm); a clamped u
  // (outside) takes the pdf at the clamped wavelength.
  if (clamped != nm) return {clamped, visibleWavelengthPdf(clamped)};
  return {nm, 0.0039398042 * (1.0 - x * x)};
}

float sampleVisibleWavelength(float u) {
  return sampleVisibleWarp(u).nm;
}

float visibleWavelengthPdf(float nm) {
  if (nm < kLambdaMin || nm > kLambdaMax) return 0.0f;
  // 1/cosh²(x) = 4e/(e + 1)² with e = exp(2x): one exp instead of a cosh.
  float e = std::exp(2.0f * 0.0072f * (nm - 538.0f));
  return 0.0039398042f * 4.0f * e / sqr(e + 1.0f);
}

}  // namespace prisme
