#pragma once
// A fluorescent material described by curves instead of a measured matrix (the model of
// Wilkie et al. 2006 for diffuse fluorescent surfaces):
//   M(λo, λi) = r(λo) on the diagonal,
//   M(λo, λi) = Φ a(λi) ê(λo) λi / λo  for λo > λi (Stokes), 0 otherwise,
// with r the ordinary reflectance, a the fraction of the light at λi that is absorbed to be
// reradiated, Φ the quantum yield (emitted photons per absorbed photon), ê the emission
// band normalised to one photon (∫ ê dλ = 1), and λi / λo the energy of an emitted photon
// relative to an absorbed one. Photons are conserved by construction (Φ ≤ 1); energy too
// when r + a ≤ 1 at every wavelength, which validation checks. Emission below the exciting
// wavelength (anti-Stokes) is never produced: the part of ê below λi is simply not emitted.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spectral/representation.h"
#include "spectral/spectral_curve.h"

namespace prisme {

class ParametricReradiation final : public BispectralFunction {
 public:
  ParametricReradiation(CurvePtr reflectance, CurvePtr excitation, CurvePtr emission,
                        double quantumYield);

  double eval(double emissionNm, double excitationNm) const override;
  bool excitedBelow(double nm) const override;

  // Why the model is not physical, or nullopt: Φ outside [0, 1], r + a above 1 or a curve
  // negative somewhere in 300-830 nm (1 nm grid and every knot), an emission band with no
  // power, or peaking at a shorter wavelength than the excitation band (anti-Stokes).
  std::optional<std::string> problem() const;

  const CurvePtr& reflectance() const { return r_; }
  const CurvePtr& excitation() const { return a_; }
  const CurvePtr& emission() const { return e_; }
  double quantumYield() const { return phi_; }

 private:
  CurvePtr r_, a_, e_;
  double phi_;
  double emissionNorm_ = 0.0;  // 1 / ∫ e dλ over 300-830 nm
};

// Named presets, each with its source in parametric_reradiation.cpp: "optical_brightener"
// (white paper with a stilbene brightener), "highlighter_yellow" (a fluorescein/pyranine
// highlighter ink), "chlorophyll" (chlorophyll a). nullptr for other names.
std::shared_ptr<const ParametricReradiation> reradiationPreset(const std::string& name);
std::vector<std::string> reradiationPresetNames();

}  // namespace prisme
