#pragma once
// Jakob & Hanika 2019, "A Low-Dimensional Function Space for Efficient Spectral Upsampling":
// a reflectance R(λ) = S(c0 λ² + c1 λ + c2) per RGB value, S(x) = 1/2 + x / (2 sqrt(1 + x²)).
// This header holds the curve form and the fit of one RGB value; the table of fits and the
// curve classes built on it are in rgb_upsampling.h. It depends on nothing but the CIE data,
// so the build-time table generator can use it without linking the whole library.
#include <cmath>
#include <vector>

#include "core/math.h"
#include "spectral/cie.h"
#include "spectral/spectral_curve.h"

namespace prisme {

// S(x). Written without cancellation or overflow: S(-inf) is exactly 0, S(+inf) exactly 1,
// and huge finite x (coefficients grow without bound towards the gamut boundary) saturate
// instead of giving inf / inf. Inline: hero evaluates it per channel at every hit.
inline double sigmoid(double x) {
  // For x <= 0, 1/2 - |x| / (2 q) with q = sqrt(1 + x²) equals 1 / (2 q (q + |x|)): no
  // cancellation for very negative x (dark colours) and an overflowing q just gives 0.
  const double ax = std::abs(x);
  const double q = std::sqrt(1.0 + ax * ax);
  const double lower = 1.0 / (2.0 * q * (q + ax));
  return x < 0.0 ? lower : 1.0 - lower;
}
// S^-1(y) for y in [0, 1]; gives -inf for 0 and +inf for 1 so that S(S^-1(y)) == y there.
double inverseSigmoid(double y);

// Coefficients for λ in nanometres.
struct SigmoidPolynomial {
  double c0 = 0.0, c1 = 0.0, c2 = 0.0;

  double eval(double nm) const { return sigmoid((c0 * nm + c1) * nm + c2); }
  // Largest value over [kLambdaMinUv, kLambdaMax], every wavelength the renderer evaluates.
  double maxValue() const;
  // Exactly `value` at every wavelength (value in [0, 1]).
  static SigmoidPolynomial constant(double value) { return {0.0, 0.0, inverseSigmoid(value)}; }
};

struct UpsamplingFitResult {
  SigmoidPolynomial poly;
  double residual = 0.0;  // CIE76 ΔE*ab between the target and the fitted reflectance
  int iterations = 0;
};

// Gauss-Newton on the CIELAB difference between a target RGB and the RGB of the reflectance,
// seen by `observer` under `illuminant` with colourimetric normalisation (R = 1 gives the
// illuminant's white with Y = 1), integrated exactly like reflectanceToXyz() with `stepNm`.
class RgbUpsamplingFit {
 public:
  // rgbToXyz maps the colour space's RGB to XYZ; Lab is taken relative to rgbToXyz * (1,1,1).
  RgbUpsamplingFit(const Observer& observer, const SpectralCurve& illuminant, const Mat3d& rgbToXyz,
                   double stepNm = 1.0);

  // Starts from `start` (a neighbour's solution converges in a few iterations; the zero
  // polynomial, grey 0.5, works from scratch) and stops at `tolerance` ΔE or when no step
  // reduces the residual any more, which happens for colours the curve family only reaches
  // in the limit of infinite coefficients.
  UpsamplingFitResult fit(const Vec3d& rgb, const SigmoidPolynomial& start = {},
                          double tolerance = 1e-8, int maxIterations = 64) const;

  Vec3d reflectanceXyz(const SigmoidPolynomial& poly) const;
  Vec3d rgbToLab(const Vec3d& rgb) const;

 private:
  // The optimiser works on u = (λ - kLambdaMin) / (kLambdaMax - kLambdaMin) in [0, 1]:
  // coefficients in nm differ by five orders of magnitude, which makes the Jacobian
  // needlessly ill-conditioned.
  struct Evaluation {
    Vec3d lab;
    Mat3d jacobian;  // d lab / d (a0, a1, a2), columns per coefficient
  };
  Evaluation evaluate(const Vec3d& a, bool withJacobian) const;

  std::vector<double> u_;
  std::vector<Vec3d> weights_;  // quadrature weight * illuminant * cmf / white Y
  Mat3d rgbToXyz_;
  Vec3d whiteXyz_;
};

// Conversions between coefficients in u (see above) and in nanometres.
SigmoidPolynomial polynomialFromNormalised(const Vec3d& a);
Vec3d normalisedFromPolynomial(const SigmoidPolynomial& p);

}  // namespace prisme
