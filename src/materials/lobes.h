#pragma once
// Reflection lobes as pure functions of local directions (z = normal), after Yocto/GL:
// each model is eval / sample / pdf, testable one by one. Callers guarantee wo.z > 0.
#include "core/math.h"
#include "core/warp.h"

namespace prisme::lobes {

// Lambert: f = 1/π (times kd), cosine-weighted sampling.
inline float lambertEval() { return kInvPi; }
inline float lambertPdf(const Vec3& wi) { return wi.z > 0.0f ? wi.z * kInvPi : 0.0f; }
inline Vec3 lambertSample(Vec2 u) { return warp::squareToCosineHemisphere(u); }

inline Vec3 reflect(const Vec3& wo) { return {-wo.x, -wo.y, wo.z}; }

// cos^n evaluated as exp(n log c): no underflow surprise for n up to 1e6, and exactly 1
// for n = 0 (where pow(0, 0) conventions differ).
inline float cosPower(float c, float n) {
  if (n == 0.0f) return 1.0f;
  if (c <= 0.0f) return 0.0f;
  return std::exp(n * std::log(std::min(c, 1.0f)));
}

// Normalised (energy-conserving) Phong, Lafortune & Willems 1994:
// f = (n+2)/(2π) cos^n α, α between wi and the mirror direction of wo.
inline float phongEval(const Vec3& wo, const Vec3& wi, float n) {
  float c = glm::dot(reflect(wo), wi);
  return (n + 2.0f) * kInv2Pi * cosPower(c, n);
}
inline float phongPdf(const Vec3& wo, const Vec3& wi, float n) {
  float c = glm::dot(reflect(wo), wi);
  return (n + 1.0f) * kInv2Pi * cosPower(c, n);
}
// cos α = u^(1/(n+1)) around the mirror direction; the result may point below the
// surface, which the caller rejects (the pdf above still counts those directions).
inline Vec3 phongSample(const Vec3& wo, Vec2 u, float n) {
  float cosA = std::pow(u.x, 1.0f / (n + 1.0f));
  float sinA = safeSqrt(1.0f - cosA * cosA);
  float phi = 2.0f * kPi * u.y;
  Vec3 local(sinA * std::cos(phi), sinA * std::sin(phi), cosA);
  Vec3 r = reflect(wo);
  // Build the lobe frame around r (Duff et al. 2017 basis).
  float sign = std::copysign(1.0f, r.z);
  float a = -1.0f / (sign + r.z);
  float b = r.x * r.y * a;
  Vec3 s(1.0f + sign * r.x * r.x * a, sign * b, -sign * r.x);
  Vec3 t(b, sign + r.y * r.y * a, -r.y);
  return s * local.x + t * local.y + r * local.z;
}

}  // namespace prisme::lobes
