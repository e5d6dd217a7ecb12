#pragma once
// The reflectance of filtered spectral texels in one representation: what R::project gives
// for the texel's piecewise-linear curve, so a texture whose texels all hold one curve
// renders as that curve given as a constant.
//
// project() is linear in the curve for reflectances (point samples, bin means, the colour
// under D65), and every texel's curve is a combination of the same K "hat" curves (1 at
// one knot, 0 at the others). Projecting the hats once gives a channels x K matrix; a
// channel is then a dot product with the texel's samples. The matrix is sparse for point
// samples (2 entries a channel: meyer's 4 wavelengths), bin means (the knots a bin spans:
// full:STEP, which averages over a bin exactly when the knots are finer than the bins, as
// for any other table) and dense only for rgb (3 x K). hero's wavelengths change per path,
// so it interpolates between the two knots around each.
#include <algorithm>
#include <memory>
#include <vector>

#include "spectral/representation.h"
#include "textures/spectral_image.h"

namespace prisme {

template <class R>
class SpectralTexelParam {
 public:
  using Spectrum = typename R::Spectrum;

  SpectralTexelParam() = default;
  SpectralTexelParam(const R& repr, const SpectralImage& image) {
    if constexpr (R::kFixedWavelengths) {
      const int k = image.wavelengthCount();
      const Wavelengths<R::kCapacity> wl = repr.sampleWavelengths(0.5f);
      std::vector<std::vector<std::pair<int, float>>> rows(R::kCapacity);
      std::vector<double> hat(static_cast<size_t>(k), 0.0);
      for (int i = 0; i < k; ++i) {
        hat[static_cast<size_t>(i)] = 1.0;
        PiecewiseLinearCurve curve(image.wavelengths(), hat, "spectral texel basis");
        hat[static_cast<size_t>(i)] = 0.0;
        Spectrum s = repr.project(curve, CurveRole::Reflectance, wl);
        for (int j = 0; j < R::kCapacity; ++j)
          if (s[j] != 0.0f) rows[static_cast<size_t>(j)].emplace_back(i, s[j]);
      }
      for (int j = 0; j < R::kCapacity; ++j) {
        rowStart_[j] = static_cast<int>(entries_.size());
        entries_.insert(entries_.end(), rows[static_cast<size_t>(j)].begin(),
                        rows[static_cast<size_t>(j)].end());
      }
      rowStart_[R::kCapacity] = static_cast<int>(entries_.size());
    } else {
      (void)repr;
      (void)image;
    }
  }

  // The weighted sum of the taps' reflectances.
  Spectrum operator()(const SpectralImage& image, const TexelTaps& taps,
                      const Wavelengths<R::kCapacity>& wl) const {
    Spectrum out(0.0f);
    if constexpr (R::kFixedWavelengths) {
      (void)wl;
      for (int t = 0; t < taps.count; ++t) {
        const float* v = image.texel(taps.level[t], taps.texel[t]);
        const float w = taps.weight[t];
        for (int j = 0; j < R::kCapacity; ++j) {
          float sum = 0.0f;
          for (int e = rowStart_[j]; e < rowStart_[j + 1]; ++e)
            sum +=
                entries_[static_cast<size_t>(e)].second * v[entries_[static_cast<size_t>(e)].first];
          out[j] += w * sum;
        }
      }
    } else {
      // The two knots around each wavelength and the weight of the upper one; beyond the
      // ends the curve is constant (PiecewiseLinearCurve::eval).
      const std::vector<float>& nm = image.wavelengthsFloat();
      const int last = static_cast<int>(nm.size()) - 1;
      int lo[R::kCapacity];
      float f[R::kCapacity];
      for (int j = 0; j < R::kCapacity; ++j) {
        const float x = wl.nm[j];
        if (!(x > nm.front())) {
          lo[j] = 0, f[j] = 0.0f;
        } else if (x >= nm.back()) {
          lo[j] = last - 1, f[j] = 1.0f;
        } else {
          int i = static_cast<int>(std::upper_bound(nm.begin(), nm.end(), x) - nm.begin());
          lo[j] = i - 1;
          f[j] = (x - nm[static_cast<size_t>(i - 1)]) /
                 (nm[static_cast<size_t>(i)] - nm[static_cast<size_t>(i - 1)]);
        }
      }
      for (int t = 0; t < taps.count; ++t) {
        const float* v = image.texel(taps.level[t], taps.texel[t]);
        const float w = taps.weight[t];
        for (int j = 0; j < R::kCapacity; ++j)
          out[j] += w * (v[lo[j]] + f[j] * (v[lo[j] + 1] - v[lo[j]]));
      }
    }
    return out;
  }

 private:
  // Channel j's entries (knot, weight) are entries_[rowStart_[j] .. rowStart_[j + 1]).
  int rowStart_[R::kCapacity + 1] = {};
  std::vector<std::pair<int, float>> entries_;
};

}  // namespace prisme
