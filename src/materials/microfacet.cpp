// Beckmann distribution, Smith and V-cavity terms; formulas and sources in microfacet.h.
#include "materials/microfacet.h"

#include <limits>

namespace prisme {

Beckmann::Beckmann(float alphaX, float alphaY)
    : ax_(std::max(alphaX, kBeckmannMinAlpha)), ay_(std::max(alphaY, kBeckmannMinAlpha)) {}

float Beckmann::D(const Vec3& m) const {
  if (!(m.z > 0.0f)) return 0.0f;
  // Double inside: cos⁴θ underflows float for cos θ < 1e-10 while the exponential has not
  // yet reached 0, which would give 0/0. tan²θ comes from the x, y components, not from
  // 1 - cos²θ, so it stays accurate at the tiny slopes of very smooth surfaces.
  double z2 = double(m.z) * m.z;
  double e = (sqr(double(m.x) / ax_) + sqr(double(m.y) / ay_)) / z2;
  if (e > 700.0) return 0.0f;
  return static_cast<float>(std::exp(-e) / (double(kPi) * ax_ * ay_ * z2 * z2));
}

float Beckmann::lambdaArgument(const Vec3& w) const {
  // α(φ) tan θ = √((α_x w_x)² + (α_y w_y)²) / w_z (Heitz 2014).
  float t = std::sqrt(sqr(ax_ * w.x) + sqr(ay_ * w.y));
  if (t == 0.0f) return std::numeric_limits<float>::infinity();
  return std::abs(w.z) / t;
}

float Beckmann::lambda(const Vec3& w) const {
  float a = lambdaArgument(w);
  if (std::isinf(a)) return 0.0f;
  return std::min(beckmannLambdaExact(a), kLambdaMax);
}

float Beckmann::lambdaRational(const Vec3& w) const {
  float a = lambdaArgument(w);
  if (std::isinf(a)) return 0.0f;
  return std::min(beckmannLambdaRational(a), kLambdaMax);
}

float beckmannLambdaExact(double a) {
  if (a <= 0.0) return Beckmann::kLambdaMax;
  // For a > 26 both terms underflow; Λ is 0 to double precision long before.
  if (a > 26.0) return 0.0f;
  constexpr double kInvSqrtPi = 0.56418958354775628695;
  return static_cast<float>(0.5 * (std::exp(-a * a) * kInvSqrtPi / a - std::erfc(a)));
}

float beckmannLambdaRational(float a) {
  if (a <= 0.0f) return Beckmann::kLambdaMax;
  if (a >= 1.6f) return 0.0f;
  return (1.0f - 1.259f * a + 0.396f * a * a) / (3.535f * a + 2.181f * a * a);
}

Vec3 Beckmann::sampleNormal(Vec2 u) const {
  // Slopes (x̃, ỹ) have density exp(-(x̃²/αx² + ỹ²/αy²)) / (π αx αy): a Gaussian sampled by a
  // Box-Muller radius √(-log(1-u)) scaled per axis. 1 - u > 0 for u in [0, 1).
  float r = std::sqrt(-std::log1p(-std::min(u.x, 0x1.fffffep-1f)));
  float phi = 2.0f * kPi * u.y;
  float sx = ax_ * r * std::cos(phi), sy = ay_ * r * std::sin(phi);
  return glm::normalize(Vec3(-sx, -sy, 1.0f));
}

float torranceSparrowG(const Vec3& wo, const Vec3& wi, const Vec3& h) {
  float oh = glm::dot(wo, h), ih = glm::dot(wi, h);
  if (oh <= 0.0f || ih <= 0.0f || h.z <= 0.0f) return 0.0f;
  float go = 2.0f * h.z * std::max(wo.z, 0.0f) / oh;
  float gi = 2.0f * h.z * std::max(wi.z, 0.0f) / ih;
  return std::min(1.0f, std::min(go, gi));
}

float torranceSparrowG(float cosO, float cosI, float cosH, float cosOH) {
  if (cosOH <= 0.0f || cosH <= 0.0f) return 0.0f;
  float k = 2.0f * cosH / cosOH;
  return std::min(1.0f, k * std::max(std::min(cosO, cosI), 0.0f));
}

}  // namespace prisme
