#include "materials/reradiation_sampler.h"

#include <algorithm>
#include <cmath>

namespace prisme {

ReradiationSampler::ReradiationSampler(const BispectralFunction& m) : m_(&m) {
  diagonal_.resize(kRows);
  total_.resize(kRows);
  cdf_.resize(kRows);
  for (int k = 0; k < kRows; ++k) {
    const double o = kLo + kStep * k;
    diagonal_[k] = static_cast<float>(std::max(0.0, m.eval(o, o)));
    double run = 0.0;
    cdf_[k].reserve(k);
    // Cell i covers excitation [300 + i, 301 + i); its mass is read at the cell centre.
    for (int i = 0; i < k; ++i) {
      run += std::max(0.0, m.eval(o, kLo + kStep * (i + 0.5))) * kStep;
      cdf_[k].push_back(static_cast<float>(run));
    }
    total_[k] = static_cast<float>(run);
  }
}

ReradiationSample ReradiationSampler::sample(float emissionNm, float uChoice, float uNm) const {
  // The row at or above λo: its cells cover every excitation below λo.
  int k = std::clamp(static_cast<int>(std::ceil((emissionNm - kLo) / kStep)), 0, kRows - 1);
  const float r = static_cast<float>(std::max(0.0, m_->eval(emissionNm, emissionNm)));
  const float rowR = total_[k], rowD = diagonal_[k];
  const float pDiagonal = rowR > 0.0f ? (rowD + rowR > 0.0f ? rowD / (rowD + rowR) : 1.0f) : 1.0f;
  if (uChoice < pDiagonal) return {emissionNm, pDiagonal > 0.0f ? r / pDiagonal : 0.0f};
  const std::vector<float>& cdf = cdf_[k];
  float target = uNm * rowR;
  size_t cell = static_cast<size_t>(std::upper_bound(cdf.begin(), cdf.end(), target) - cdf.begin());
  cell = std::min(cell, cdf.size() - 1);
  float before = cell == 0 ? 0.0f : cdf[cell - 1];
  float mass = cdf[cell] - before;
  if (!(mass > 0.0f)) return {emissionNm, 0.0f};
  float within = std::clamp((target - before) / mass, 0.0f, 1.0f);
  float nm = static_cast<float>(kLo + kStep * (static_cast<double>(cell) + within));
  if (nm >= emissionNm) return {emissionNm, 0.0f};  // above λo: no Stokes emission there
  // pdf(λi) = (1 - pDiagonal) · mass / (rowR · kStep); weight = M(λo, λi) / pdf.
  float pdf = (1.0f - pDiagonal) * mass / (rowR * static_cast<float>(kStep));
  float f = static_cast<float>(std::max(0.0, m_->eval(emissionNm, nm)));
  return {nm, pdf > 0.0f ? f / pdf : 0.0f};
}

}  // namespace prisme
