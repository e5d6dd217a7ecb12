#pragma once
// A material bound to a representation: it turns its spectral parameters into channel
// values at the path's wavelengths and returns the BSDF for one hit.
#include "materials/bsdf.h"
#include "scene/scene_description.h"
#include "spectral/spectrum_param.h"

namespace prisme {

template <class R>
class Material {
 public:
  using Spectrum = typename R::Spectrum;

  Material(const R& repr, const MaterialDescription& d) : type_(d.type), exponent_(d.exponent) {
    kd_ = SpectrumParam<R>(repr, d.kd, CurveRole::Reflectance);
    if (d.type == MaterialType::Phong) ks_ = SpectrumParam<R>(repr, d.ks, CurveRole::Reflectance);
    if (d.ka) ka_ = SpectrumParam<R>(repr, d.ka, CurveRole::Reflectance);
    if constexpr (R::kFixedWavelengths) {
      auto wl = repr.sampleWavelengths(0.5f);
      specularProbability_ = Bsdf<R::kCapacity>::specularProbabilityOf(
          kd_.valid() ? kd_(repr, wl) : Spectrum(0.0f), ks_.valid() ? ks_(repr, wl) : Spectrum(0.0f));
    }
  }

  Bsdf<R::kCapacity> bsdf(const R& repr, const Wavelengths<R::kCapacity>& wl) const {
    Spectrum kd = kd_.valid() ? kd_(repr, wl) : Spectrum(0.0f);
    if (!ks_.valid()) return Bsdf<R::kCapacity>(kd, Spectrum(0.0f), exponent_, 0.0f);
    Spectrum ks = ks_(repr, wl);
    float p = R::kFixedWavelengths ? specularProbability_
                                   : Bsdf<R::kCapacity>::specularProbabilityOf(kd, ks);
    return Bsdf<R::kCapacity>(kd, ks, exponent_, p);
  }

  // The ambient coefficient ka, used only by the local illumination model.
  Spectrum ambient(const R& repr, const Wavelengths<R::kCapacity>& wl) const {
    return ka_.valid() ? ka_(repr, wl) : Spectrum(0.0f);
  }

 private:
  MaterialType type_;
  float exponent_;
  float specularProbability_ = 0.0f;
  SpectrumParam<R> kd_, ks_, ka_;
};

}  // namespace prisme
