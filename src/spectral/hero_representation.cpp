#include "spectral/hero_representation.h"

#include <cmath>

namespace prisme {

// Constants from pbrt-v4 (SampleVisibleWavelengths / VisibleWavelengthsPDF), a fit of the
// CIE Y curve that keeps the pdf positive over the whole visible range.
WarpSample sampleVisibleWarp(float u) {
  // atanh(x) = log((1 + x) / (1 - x)) / 2, in double: as accurate as atanhf (within 1.3e-7
  // of the exact value for every x of u in [0, 1)) at half its cost, whose log1pf was the
  // largest single item of hero's per-sample work. |x| <= 0.971, so 1 - x never cancels.
  const double x = 0.85691062f - 1.82750197f * u;
  const double ratio = (1.0 + x) / (1.0 - x);
  const float atanhX = static_cast<float>(0.5 * std::log(ratio));
  const float nm = 538.0f - 138.888889f * atanhX;
  const float clamped =
      std::clamp(nm, static_cast<float>(kLambdaMin), static_cast<float>(kLambdaMax));
  // 138.888889 · 0.0072 = 1 to 1e-9, so e = exp(-2 atanh x) = 1 / ratio. u in [0, 1) stays
  // inside [360, 830] (360.1 to 829.9 nm); a clamped u (outside) takes the exp.
  if (clamped != nm) return {clamped, std::exp(2.0 * 0.0072 * (clamped - 538.0))};
  return {nm, 1.0 / ratio};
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
