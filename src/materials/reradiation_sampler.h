#pragma once
// Fluorescence for hero wavelengths (after Mojzík, Fichet, Wilkie 2018, "Handling
// fluorescence in a uni-directional spectral path tracer"): a camera path carries each
// channel at an emission wavelength λo; at a fluorescent vertex the channel continues at an
// excitation wavelength λi drawn from M(λo, ·), so the light found further along the path
// is the light that excites the emission. The diagonal (ordinary reflection, λi = λo) is
// chosen with probability r / (r + R), with R = ∫ M(λo, λi) dλi the reradiation into λo;
// otherwise λi is drawn from the row's density, tabulated every 1 nm over 300-830 nm. The
// weight is M / pdf, which is r + R where the table is exact.
#include <memory>
#include <vector>

#include "spectral/representation.h"

namespace prisme {

struct ReradiationSample {
  float nm;      // the wavelength the channel carries from here on
  float weight;  // M(λo, λi) / pdf, or r / P(diagonal)
};

class ReradiationSampler {
 public:
  explicit ReradiationSampler(const BispectralFunction& m);
  // `uChoice` decides diagonal or reradiation, `uNm` the excitation wavelength.
  ReradiationSample sample(float emissionNm, float uChoice, float uNm) const;

 private:
  static constexpr double kLo = 300.0, kStep = 1.0;
  static constexpr int kRows = 531;  // 300-830 nm
  const BispectralFunction* m_;      // outlives the sampler (the scene description holds it)
  // Per emission row k (λo = 300 + k nm): diagonal r, reradiation total R, and the
  // cumulative distribution over excitation cells [300 + i, 301 + i) for i < k.
  std::vector<float> diagonal_, total_;
  std::vector<std::vector<float>> cdf_;
};

}  // namespace prisme
