#pragma once
// A spectral curve bound to one representation. Representations with fixed wavelengths
// (rgb, meyer, full) project the curve once, at scene preparation; hero projects it at
// each path's wavelengths, which is the cost hero pays for its flexibility.
#include "spectral/representation.h"
#include "spectral/rgb_upsampling.h"

namespace prisme {

template <class R>
class SpectrumParam {
 public:
  using Spectrum = typename R::Spectrum;

  SpectrumParam() = default;
  SpectrumParam(const R& repr, CurvePtr curve, CurveRole role)
      : curve_(std::move(curve)), role_(role) {
    if constexpr (R::kFixedWavelengths) {
      if (curve_) cached_ = repr.project(*curve_, role_, repr.sampleWavelengths(0.5f));
    } else {
      if (curve_) curve_ = makeFastCurve(curve_);
      grid_ = dynamic_cast<const GridCurve*>(curve_.get());
      albedo_ = dynamic_cast<const RgbAlbedoCurve*>(curve_.get());
      table_ = dynamic_cast<const PiecewiseLinearCurve*>(curve_.get());
      // A constant is the same at every wavelength: projected once, as for the fixed
      // representations (hero's project fills the first channelCount() channels, so any
      // path's wavelengths give these values).
      if (dynamic_cast<const ConstantCurve*>(curve_.get())) {
        constant_ = true;
        cached_ = repr.project(*curve_, role_, repr.sampleWavelengths(0.5f));
      }
    }
  }

  bool valid() const { return curve_ != nullptr; }
  const SpectralCurve* curve() const { return curve_.get(); }

  // A reference to the cached values where they are fixed (no copy), a value for hero.
  decltype(auto) operator()(const R& repr, const Wavelengths<R::kCapacity>& wl) const {
    if constexpr (R::kFixedWavelengths) {
      (void)repr;
      (void)wl;
      return static_cast<const Spectrum&>(cached_);
    } else {
      if (constant_) return Spectrum(cached_);
      // Hero point-samples every role; the common kinds of curve are evaluated here
      // without a virtual call per channel (the same arithmetic as their eval()).
      if (grid_) {
        Spectrum out;
        for (int j = 0; j < wl.count; ++j) out[j] = grid_->lookup(wl.nm[j]);
        return out;
      }
      if (table_) {
        Spectrum out;
        for (int j = 0; j < wl.count; ++j) out[j] = static_cast<float>(table_->lookup(wl.nm[j]));
        return out;
      }
      if (albedo_) {
        const SigmoidPolynomial& poly = albedo_->polynomial();
        Spectrum out;
        for (int j = 0; j < wl.count; ++j) out[j] = static_cast<float>(poly.eval(wl.nm[j]));
        return out;
      }
      return curve_ ? repr.project(*curve_, role_, wl) : Spectrum(0.0f);
    }
  }

 private:
  CurvePtr curve_;
  const GridCurve* grid_ = nullptr;              // curve_ itself when it is a grid (hero only)
  const RgbAlbedoCurve* albedo_ = nullptr;       // ... when it is an upsampled rgb (hero only)
  const PiecewiseLinearCurve* table_ = nullptr;  // ... a table off the grid (measured metals)
  bool constant_ = false;                        // hero: a ConstantCurve, cached_ holds it
  CurveRole role_ = CurveRole::Reflectance;
  Spectrum cached_{};
};

}  // namespace prisme
