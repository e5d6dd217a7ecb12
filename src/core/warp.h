#pragma once
// Sample warps: maps from the unit square to directions or points, each with its pdf.
// Kept as pure functions so the chi-square tests can check them one by one.
#include "core/math.h"

namespace prisme::warp {

inline Vec2 squareToUniformDisk(Vec2 u) {
  // Shirley-Chiu concentric map: area preserving, low distortion.
  float a = 2.0f * u.x - 1.0f, b = 2.0f * u.y - 1.0f;
  if (a == 0.0f && b == 0.0f) return Vec2(0.0f);
  float r, phi;
  if (a * a > b * b) {
    r = a;
    phi = (kPi / 4.0f) * (b / a);
  } else {
    r = b;
    phi = (kPi / 2.0f) - (kPi / 4.0f) * (a / b);
  }
  return {r * std::cos(phi), r * std::sin(phi)};
}

inline Vec3 squareToCosineHemisphere(Vec2 u) {
  Vec2 d = squareToUniformDisk(u);
  float z = safeSqrt(1.0f - d.x * d.x - d.y * d.y);
  return {d.x, d.y, z};
}
inline float cosineHemispherePdf(const Vec3& v) {
  return v.z > 0.0f ? v.z * kInvPi : 0.0f;
}

inline Vec3 squareToUniformSphere(Vec2 u) {
  float z = 1.0f - 2.0f * u.x;
  float r = safeSqrt(1.0f - z * z);
  float phi = 2.0f * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}
inline constexpr float uniformSpherePdf() {
  return kInv4Pi;
}

inline Vec3 squareToUniformHemisphere(Vec2 u) {
  float z = u.x;
  float r = safeSqrt(1.0f - z * z);
  float phi = 2.0f * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}
inline constexpr float uniformHemispherePdf() {
  return kInv2Pi;
}

// Uniform direction inside a cone of half-angle acos(cosMax) around +z.
inline Vec3 squareToUniformCone(Vec2 u, float cosMax) {
  float z = 1.0f - u.x * (1.0f - cosMax);
  float r = safeSqrt(1.0f - z * z);
  float phi = 2.0f * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}
inline float uniformConePdf(float cosMax) {
  return 1.0f / (2.0f * kPi * (1.0f - cosMax));
}

// Barycentric coordinates (b1, b2) uniform over a triangle (Heitz 2019 low-distortion map).
inline Vec2 squareToUniformTriangle(Vec2 u) {
  float b0, b1;
  if (u.x < u.y) {
    b0 = u.x / 2.0f;
    b1 = u.y - b0;
  } else {
    b1 = u.y / 2.0f;
    b0 = u.x - b1;
  }
  return {b0, b1};
}

}  // namespace prisme::warp
