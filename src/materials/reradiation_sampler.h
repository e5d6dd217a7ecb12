#pragma once
// Fluorescence for hero wavelengths (after Mojzík, Fichet, Wilkie 2018, "Handling
// fluorescence in a uni-directional spectral path tracer"): a camera path carries each
// channel at an emission wavelength λo; at a fluorescent vertex the channel continues at an
// excitation wavelength λi drawn from M(λo, ·), so the light found further along the path
// is the light that excites the emission.
//
// Two strategies, combined by one-sample MIS with the balance heuristic (the estimator
// divides by the mixture of both densities, so either may miss what the other finds):
// - by the matrix: the diagonal (ordinary reflection, λi = λo) with probability r / (r + R),
//   R = ∫ M(λo, λi) dλi; otherwise λi from the row's density;
// - by the matrix times the scene's light spectrum E: the diagonal with probability
//   r E(λo) / (r E(λo) + ∫ M E), otherwise λi ∝ M(λo, λi) E(λi). Under a black light, whose
//   power is all in a few UV lines, this draws the lines instead of the visible diagonal
//   and the dark parts of the excitation band, where the matrix alone would.
// Rows are tabulated every 1 nm over 300-830 nm; weights are M / pdf.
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
  static constexpr double kLo = 300.0, kStep = 1.0;
  static constexpr int kRows = 531;  // 300-830 nm

  // `lightSpectrum`: the scene's emitted power per nm at 300 + k nm (any scale), or empty
  // for the matrix strategy alone.
  explicit ReradiationSampler(const BispectralFunction& m,
                              const std::vector<float>& lightSpectrum = {});
  // `uChoice` decides the strategy and diagonal or reradiation, `uNm` the excitation
  // wavelength.
  ReradiationSample sample(float emissionNm, float uChoice, float uNm) const;

 private:
  // One strategy's tables per emission row k (λo = 300 + k nm): the diagonal's mass, the
  // reradiation total, and the cumulative distribution over excitation cells
  // [300 + i, 301 + i) for i < k.
  struct Strategy {
    std::vector<float> diagonal, total;
    std::vector<std::vector<float>> cdf;
    float pDiagonal(int k) const;
    float cellMass(int k, size_t cell) const;
  };
  static Strategy tabulate(const BispectralFunction& m, const std::vector<float>& weight);

  const BispectralFunction* m_;  // outlives the sampler (the scene description holds it)
  Strategy byMatrix_, byLight_;
  bool light_ = false;
};

}  // namespace prisme
