#include "spectral/parametric_reradiation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "spectral/cie.h"

namespace prisme {
namespace {

// The grid on which validation and normalisation run: 1 nm over the whole spectral range,
// plus every knot of tabulated curves, so that nothing between samples escapes the check.
std::vector<double> checkPoints(const std::vector<const SpectralCurve*>& curves) {
  std::vector<double> nm;
  for (double x = kLambdaMinUv; x <= kLambdaMax + 1e-9; x += 1.0) nm.push_back(x);
  for (const SpectralCurve* c : curves)
    if (auto knots = c->linearKnots())
      for (double k : *knots)
        if (k >= kLambdaMinUv && k <= kLambdaMax) nm.push_back(k);
  std::sort(nm.begin(), nm.end());
  return nm;
}

std::string number(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

}  // namespace

ParametricReradiation::ParametricReradiation(CurvePtr reflectance, CurvePtr excitation,
                                             CurvePtr emission, double quantumYield)
    : r_(std::move(reflectance)),
      a_(std::move(excitation)),
      e_(std::move(emission)),
      phi_(quantumYield) {
  double total = integrateProduct(*e_, ConstantCurve(1.0), kLambdaMinUv, kLambdaMax, 0.25);
  emissionNorm_ = total > 0.0 ? 1.0 / total : 0.0;
}

double ParametricReradiation::eval(double o, double i) const {
  if (std::abs(o - i) < 1e-9) return r_->eval(o);
  if (o < i) return 0.0;
  return phi_ * a_->eval(i) * e_->eval(o) * emissionNorm_ * i / o;
}

bool ParametricReradiation::excitedBelow(double nm) const {
  if (phi_ <= 0.0 || emissionNorm_ <= 0.0) return false;
  // A Gaussian's tail never reaches zero: absorbing less than 1e-4 of the light is not
  // worth the bins it would cost.
  for (double x = kLambdaMinUv; x < nm; x += 1.0)
    if (a_->eval(x) > 1e-4) return true;
  return false;
}

std::optional<std::string> ParametricReradiation::problem() const {
  if (!(phi_ >= 0.0 && phi_ <= 1.0))
    return "quantum yield " + number(phi_) +
           " must be in [0, 1]: a surface cannot emit more photons than it absorbs";
  if (emissionNorm_ <= 0.0) return std::string("the emission band has no power in 300-830 nm");
  double peakA = 0.0, peakE = 0.0, maxA = -1.0, maxE = -1.0;
  for (double nm : checkPoints({r_.get(), a_.get(), e_.get()})) {
    double r = r_->eval(nm), a = a_->eval(nm), e = e_->eval(nm);
    if (r < 0.0 || a < 0.0 || e < 0.0)
      return std::string(r < 0.0   ? "reflectance"
                         : a < 0.0 ? "excitation"
                                   : "emission") +
             " is negative at " + number(nm) + " nm";
    if (r + a > 1.0 + 1e-9)
      return "reflectance + excitation is " + number(r + a) + " at " + number(nm) +
             " nm: a surface cannot reflect and absorb more than it receives (at most 1)";
    if (a > maxA) maxA = a, peakA = nm;
    if (e > maxE) maxE = e, peakE = nm;
  }
  if (maxA > 0.0 && peakE <= peakA)
    return "the emission band peaks at " + number(peakE) +
           " nm, not above the excitation peak at " + number(peakA) +
           " nm: fluorescence emits at longer wavelengths than it absorbs (anti-Stokes emission is "
           "not physical here)";
  // The band is normalised over the rendered range: one still strong at its end (an
  // infrared band) would have its light beyond 830 nm put into the last visible bins.
  if (e_->eval(kLambdaMax) > 0.1 * maxE)
    return "the emission band is still " + number(e_->eval(kLambdaMax) / maxE) +
           " of its peak at " + number(kLambdaMax) +
           " nm, where the rendered spectrum ends: normalised over 300-830 nm, the light it "
           "emits beyond would appear below 830 nm (give a band that falls off before 830 nm)";
  return std::nullopt;
}

namespace {

CurvePtr gaussian(double peak, double fwhm, double height) {
  return std::make_shared<ScaledCurve>(std::make_shared<GaussianCurve>(peak, fwhm), height);
}

// a(λ) = sum of bands, r(λ) = base - a(λ): what is absorbed is not reflected.
struct Bands final : SpectralCurve {
  std::vector<CurvePtr> bands;
  double base = 0.0;
  bool complement = false;
  double eval(double nm) const override {
    double a = 0.0;
    for (const CurvePtr& b : bands) a += b->eval(nm);
    return complement ? std::max(0.0, base - a) : a;
  }
  std::string describe() const override { return complement ? "reflectance" : "excitation"; }
  double maxValue() const override {
    if (complement) return base;
    double m = 0.0;
    for (const CurvePtr& b : bands) m += b->maxValue();
    return m;
  }
};

std::shared_ptr<const ParametricReradiation> make(std::vector<CurvePtr> absorption,
                                                  double whiteness, CurvePtr emission, double phi) {
  auto a = std::make_shared<Bands>();
  a->bands = absorption;
  auto r = std::make_shared<Bands>();
  r->bands = std::move(absorption);
  r->base = whiteness;
  r->complement = true;
  return std::make_shared<ParametricReradiation>(r, a, std::move(emission), phi);
}

}  // namespace

std::shared_ptr<const ParametricReradiation> reradiationPreset(const std::string& name) {
  if (name == "optical_brightener") {
    // Stilbene optical brighteners in white paper absorb at about 340-370 nm and emit blue
    // at about 420-470 nm, the bands usually reported for them; the yield of 0.7 on paper
    // is an assumption of this preset, not a measurement.
    return make({gaussian(350.0, 50.0, 0.8)}, 0.9, gaussian(435.0, 60.0, 1.0), 0.7);
  }
  if (name == "highlighter_yellow") {
    // Yellow-green highlighter inks use pyranine or fluorescein-type dyes: absorption near
    // 455 nm, emission near 515 nm, quantum yield near 0.9 (Sjöback, Nygren, Kubista 1995,
    // fluorescein in basic solution, Φ 0.93).
    return make({gaussian(455.0, 60.0, 0.85)}, 0.92, gaussian(515.0, 40.0, 1.0), 0.9);
  }
  if (name == "chlorophyll") {
    // Chlorophyll a: absorption bands near 430 nm (Soret) and 662 nm (Q), emission near
    // 670 nm, quantum yield 0.32 in ether (Weber and Teale 1957).
    return make({gaussian(430.0, 30.0, 0.85), gaussian(662.0, 20.0, 0.6)}, 0.9,
                gaussian(672.0, 20.0, 1.0), 0.32);
  }
  return nullptr;
}

std::vector<std::string> reradiationPresetNames() {
  return {"optical_brightener", "highlighter_yellow", "chlorophyll"};
}

}  // namespace prisme
