#pragma once
// Indices of refraction as functions of wavelength: Cauchy's and Sellmeier's dispersion
// laws, and the two glasses users ask for first.
#include <array>
#include <cmath>

#include "spectral/spectral_curve.h"

namespace prisme {

// n(λ) = A + B/λ² + C/λ⁴, λ in µm (Cauchy 1836).
class CauchyCurve final : public SpectralCurve {
 public:
  CauchyCurve(double a, double b, double c = 0.0) : a_(a), b_(b), c_(c) {}
  double eval(double nm) const override {
    double l2 = sqr(nm * 1e-3);
    return a_ + b_ / l2 + c_ / (l2 * l2);
  }
  std::string describe() const override;
  double maxValue() const override { return eval(kLambdaMinUv); }  // decreasing in λ

 private:
  double a_, b_, c_;
};

// n²(λ) = 1 + Σ Bᵢ λ² / (λ² - Cᵢ), λ in µm, Cᵢ in µm² (Sellmeier 1871).
class SellmeierCurve final : public SpectralCurve {
 public:
  SellmeierCurve(std::array<double, 3> b, std::array<double, 3> c, std::string name = "")
      : b_(b), c_(c), name_(std::move(name)) {}
  double eval(double nm) const override {
    double l2 = sqr(nm * 1e-3);
    double n2 = 1.0;
    for (int i = 0; i < 3; ++i) n2 += b_[i] * l2 / (l2 - c_[i]);
    return std::sqrt(std::max(n2, 1e-12));
  }
  std::string describe() const override;
  double maxValue() const override { return eval(kLambdaMinUv); }

 private:
  std::array<double, 3> b_, c_;
  std::string name_;
};

// Schott N-BK7 (Schott optical glass data sheet) and fused silica (I. H. Malitson,
// "Interspecimen comparison of the refractive index of fused silica", JOSA 55, 1965).
CurvePtr glassBk7();
CurvePtr glassFusedSilica();

// True when the curve changes by more than `tolerance` over [lo, hi] nm: a dielectric with
// such an index splits white light, so only one wavelength may continue a refracted path.
bool isDispersive(const SpectralCurve& ior, double lo = kLambdaMinUv, double hi = kLambdaMax,
                  double tolerance = 1e-6);

}  // namespace prisme
