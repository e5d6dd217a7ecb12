#include "materials/reradiation_sampler.h"

#include <algorithm>
#include <cmath>

namespace prisme {

ReradiationSampler::Strategy ReradiationSampler::tabulate(const BispectralFunction& m,
                                                          const std::vector<float>& weight) {
  auto w = [&](double cell) {  // the weight at a fractional grid index, linear in between
    if (weight.empty()) return 1.0;
    int i = std::clamp(static_cast<int>(cell), 0, kRows - 2);
    double t = std::clamp(cell - i, 0.0, 1.0);
    return (1.0 - t) * weight[i] + t * weight[i + 1];
  };
  Strategy s;
  s.diagonal.resize(kRows);
  s.total.resize(kRows);
  s.cdf.resize(kRows);
  for (int k = 0; k < kRows; ++k) {
    const double o = kLo + kStep * k;
    s.diagonal[k] = static_cast<float>(std::max(0.0, m.eval(o, o)) * w(k));
    double run = 0.0;
    s.cdf[k].reserve(k);
    // Cell i covers excitation [300 + i, 301 + i); its mass is read at the cell centre.
    for (int i = 0; i < k; ++i) {
      run += std::max(0.0, m.eval(o, kLo + kStep * (i + 0.5))) * w(i + 0.5) * kStep;
      s.cdf[k].push_back(static_cast<float>(run));
    }
    s.total[k] = static_cast<float>(run);
  }
  return s;
}

float ReradiationSampler::Strategy::pDiagonal(int k) const {
  const float d = diagonal[k], r = total[k];
  return r > 0.0f ? d / (d + r) : 1.0f;
}

float ReradiationSampler::Strategy::cellMass(int k, size_t cell) const {
  const std::vector<float>& c = cdf[k];
  return c[cell] - (cell == 0 ? 0.0f : c[cell - 1]);
}

ReradiationSampler::ReradiationSampler(const BispectralFunction& m,
                                       const std::vector<float>& lightSpectrum)
    : m_(&m), byMatrix_(tabulate(m, {})) {
  if (lightSpectrum.size() == static_cast<size_t>(kRows)) {
    byLight_ = tabulate(m, lightSpectrum);
    light_ = true;
  }
}

ReradiationSample ReradiationSampler::sample(float emissionNm, float uChoice, float uNm) const {
  // The row at or above λo: its cells cover every excitation below λo.
  const int k = std::clamp(static_cast<int>(std::ceil((emissionNm - kLo) / kStep)), 0, kRows - 1);
  // The light strategy joins only where the light reaches this row at all.
  const bool mix = light_ && byLight_.diagonal[k] + byLight_.total[k] > 0.0f;
  const Strategy* chosen = &byMatrix_;
  if (mix) {
    chosen = uChoice < 0.5f ? &byMatrix_ : &byLight_;
    uChoice = uChoice < 0.5f ? 2.0f * uChoice : 2.0f * uChoice - 1.0f;
  }
  const float pA = byMatrix_.pDiagonal(k), pB = mix ? byLight_.pDiagonal(k) : pA;
  const float pDiagonal = mix ? 0.5f * (pA + pB) : pA;
  const float r = static_cast<float>(std::max(0.0, m_->eval(emissionNm, emissionNm)));
  if (uChoice < chosen->pDiagonal(k) || chosen->total[k] <= 0.0f)
    return {emissionNm, pDiagonal > 0.0f ? r / pDiagonal : 0.0f};

  const std::vector<float>& cdf = chosen->cdf[k];
  const float target = uNm * chosen->total[k];
  size_t cell = static_cast<size_t>(std::upper_bound(cdf.begin(), cdf.end(), target) - cdf.begin());
  cell = std::min(cell, cdf.size() - 1);
  const float mass = chosen->cellMass(k, cell);
  if (!(mass > 0.0f)) return {emissionNm, 0.0f};
  const float before = cdf[cell] - mass;
  const float within = std::clamp((target - before) / mass, 0.0f, 1.0f);
  const float nm = static_cast<float>(kLo + kStep * (static_cast<double>(cell) + within));
  if (nm >= emissionNm) return {emissionNm, 0.0f};  // above λo: no Stokes emission there
  // Each strategy's density at λi: (1 - P(diagonal)) · cell mass / (row total · step).
  auto density = [&](const Strategy& s) {
    return s.total[k] > 0.0f ? (1.0f - s.pDiagonal(k)) * s.cellMass(k, cell) /
                                   (s.total[k] * static_cast<float>(kStep))
                             : 0.0f;
  };
  const float pdf = mix ? 0.5f * (density(byMatrix_) + density(byLight_)) : density(byMatrix_);
  const float f = static_cast<float>(std::max(0.0, m_->eval(emissionNm, nm)));
  return {nm, pdf > 0.0f ? f / pdf : 0.0f};
}

}  // namespace prisme
