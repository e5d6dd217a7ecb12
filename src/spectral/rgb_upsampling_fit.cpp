#include "spectral/rgb_upsampling_fit.h"

#include <cmath>
#include <limits>

namespace prisme {
namespace {

constexpr double kRange = kLambdaMax - kLambdaMin;

// CIE 015:2004 CIELAB constants as exact ratios, as in colorimetry.cpp; repeated here because
// the Jacobian needs the derivative of the same piecewise function.
constexpr double kLabEpsilon = 216.0 / 24389.0;
constexpr double kLabKappa = 24389.0 / 27.0;

double labF(double t) {
  return t > kLabEpsilon ? std::cbrt(t) : (kLabKappa * t + 16.0) / 116.0;
}

double labFDerivative(double t) {
  if (t > kLabEpsilon) {
    const double c = std::cbrt(t);
    return 1.0 / (3.0 * c * c);
  }
  return kLabKappa / 116.0;
}

Vec3d xyzToLab(const Vec3d& xyz, const Vec3d& white) {
  const double fx = labF(xyz.x / white.x), fy = labF(xyz.y / white.y), fz = labF(xyz.z / white.z);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

bool isFiniteVec(const Vec3d& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

double inverseSigmoid(double y) {
  // From x / sqrt(1 + x²) = 2y - 1; the division by zero at y = 0 or 1 is the wanted ±inf.
  if (y <= 0.0) return -std::numeric_limits<double>::infinity();
  if (y >= 1.0) return std::numeric_limits<double>::infinity();
  return (2.0 * y - 1.0) / (2.0 * std::sqrt(y * (1.0 - y)));
}

double SigmoidPolynomial::maxValue() const {
  // S is increasing, so the maximum is where the quadratic is largest: an end of the range,
  // or the vertex of a downward parabola.
  const auto poly = [this](double nm) { return (c0 * nm + c1) * nm + c2; };
  double best = std::max(poly(kLambdaMinUv), poly(kLambdaMax));
  if (c0 < 0.0) {
    const double vertex = -c1 / (2.0 * c0);
    if (vertex > kLambdaMinUv && vertex < kLambdaMax) best = std::max(best, poly(vertex));
  }
  return sigmoid(best);
}

SigmoidPolynomial polynomialFromNormalised(const Vec3d& a) {
  constexpr double l = kLambdaMin, d = kRange;
  return {a.x / (d * d), a.y / d - 2.0 * a.x * l / (d * d),
          a.x * l * l / (d * d) - a.y * l / d + a.z};
}

Vec3d normalisedFromPolynomial(const SigmoidPolynomial& p) {
  constexpr double l = kLambdaMin, d = kRange;
  return {p.c0 * d * d, d * (2.0 * p.c0 * l + p.c1), (p.c0 * l + p.c1) * l + p.c2};
}

RgbUpsamplingFit::RgbUpsamplingFit(const Observer& observer, const SpectralCurve& illuminant,
                                   const Mat3d& rgbToXyz, double stepNm)
    : rgbToXyz_(rgbToXyz), whiteXyz_(rgbToXyz * Vec3d(1.0)) {
  // Same grid, trapezoid weights and white normalisation as reflectanceToXyz(), so the table
  // reproduces exactly what the renderer and the tests measure.
  const int n = static_cast<int>(std::round(kRange / stepNm));
  double white = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double nm = kLambdaMin + kRange * i / n;
    const double w = (i == 0 || i == n) ? 0.5 : 1.0;
    u_.push_back((nm - kLambdaMin) / kRange);
    weights_.push_back(w * illuminant.eval(nm) * observer.eval(nm));
    white += weights_.back().y;
  }
  for (Vec3d& w : weights_) w /= white;
}

Vec3d RgbUpsamplingFit::reflectanceXyz(const SigmoidPolynomial& poly) const {
  const Vec3d a = normalisedFromPolynomial(poly);
  Vec3d xyz(0.0);
  for (size_t i = 0; i < u_.size(); ++i)
    xyz += weights_[i] * sigmoid((a.x * u_[i] + a.y) * u_[i] + a.z);
  return xyz;
}

Vec3d RgbUpsamplingFit::rgbToLab(const Vec3d& rgb) const {
  return xyzToLab(rgbToXyz_ * rgb, whiteXyz_);
}

RgbUpsamplingFit::Evaluation RgbUpsamplingFit::evaluate(const Vec3d& a, bool withJacobian) const {
  Vec3d xyz(0.0);
  Mat3d dXyz(0.0);  // column k: d xyz / d a_k
  for (size_t i = 0; i < u_.size(); ++i) {
    const double u = u_[i];
    const double x = (a.x * u + a.y) * u + a.z;
    xyz += weights_[i] * sigmoid(x);
    if (withJacobian) {
      const double q = std::sqrt(1.0 + x * x);
      const Vec3d dw = weights_[i] * (0.5 / (q * q * q));  // S'(x) = 1 / (2 (1 + x²)^1.5)
      dXyz[0] += dw * (u * u);
      dXyz[1] += dw * u;
      dXyz[2] += dw;
    }
  }
  Evaluation e{xyzToLab(xyz, whiteXyz_), Mat3d(0.0)};
  if (withJacobian) {
    const double fx = labFDerivative(xyz.x / whiteXyz_.x) / whiteXyz_.x;
    const double fy = labFDerivative(xyz.y / whiteXyz_.y) / whiteXyz_.y;
    const double fz = labFDerivative(xyz.z / whiteXyz_.z) / whiteXyz_.z;
    // GLM is column-major: column j holds d(L, a, b) / d(X, Y, Z)_j.
    const Mat3d dLab(Vec3d(0.0, 500.0 * fx, 0.0), Vec3d(116.0 * fy, -500.0 * fy, 200.0 * fy),
                     Vec3d(0.0, 0.0, -200.0 * fz));
    e.jacobian = dLab * dXyz;
  }
  return e;
}

UpsamplingFitResult RgbUpsamplingFit::fit(const Vec3d& rgb, const SigmoidPolynomial& start,
                                          double tolerance, int maxIterations) const {
  const Vec3d target = rgbToLab(rgb);
  Vec3d a = normalisedFromPolynomial(start);
  // Constant 0 and 1 have infinite coefficients; the nearest finite start is grey.
  if (!isFiniteVec(a)) a = Vec3d(0.0);
  Evaluation e = evaluate(a, true);
  double error = glm::length(target - e.lab);
  int iteration = 0;
  for (; iteration < maxIterations && error > tolerance; ++iteration) {
    // Three residuals, three unknowns: the Gauss-Newton step is the Newton step J d = r.
    const Vec3d delta = glm::inverse(e.jacobian) * (target - e.lab);
    if (!isFiniteVec(delta)) break;  // singular: every wavelength saturated
    // Halving the step keeps the iteration descending where the sigmoid is strongly
    // nonlinear (far from the warm start, or near the edge of the gamut).
    bool improved = false;
    for (double step = 1.0; step > 1e-3 && !improved; step *= 0.5) {
      const Vec3d trial = a + step * delta;
      Evaluation te = evaluate(trial, true);
      const double trialError = glm::length(target - te.lab);
      if (trialError < error) {
        a = trial;
        e = te;
        error = trialError;
        improved = true;
      }
    }
    if (!improved) break;
  }
  return {polynomialFromNormalised(a), error, iteration};
}

}  // namespace prisme
