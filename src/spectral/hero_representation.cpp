#include "spectral/hero_representation.h"

#include <cmath>

namespace prisme {

// Constants from pbrt-v4 (SampleVisibleWavelengths / VisibleWavelengthsPDF), a fit of the
// CIE Y curve that keeps the pdf positive over the whole visible range.
float sampleVisibleWavelength(float u) {
  float nm = 538.0f - 138.888889f * std::atanh(0.85691062f - 1.82750197f * u);
  return std::clamp(nm, static_cast<float>(kLambdaMin), static_cast<float>(kLambdaMax));
}

float visibleWavelengthPdf(float nm) {
  if (nm < kLambdaMin || nm > kLambdaMax) return 0.0f;
  // 1/cosh²(x) = 4e/(e + 1)² with e = exp(2x): one exp instead of a cosh.
  float e = std::exp(2.0f * 0.0072f * (nm - 538.0f));
  return 0.0039398042f * 4.0f * e / sqr(e + 1.0f);
}

}  // namespace prisme
