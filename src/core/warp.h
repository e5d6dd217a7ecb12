#pragma once
// Sample warps: maps from the unit square to directions or points, each with its pdf.
// Kept as pure functions so the chi-square tests can check them one by one.
#include <bit>
#include <cstdint>

#include "core/math.h"

namespace prisme::warp {

// sin and cos of |x| <= pi/4 by the minimax polynomials of Cephes' sinf and cosf (Moshier,
// "Methods and Programs for Mathematical Functions", 1989), within 2 float ulps there.
// Inline and branch-free: the library's sincosf was most of the cosine warp's cost, which
// every diffuse bounce pays.
inline Vec2 cosSinQuarterTurn(float x) {
  float z = x * x;
  float s = ((-1.9515295891e-4f * z + 8.3321608736e-3f) * z - 1.6666654611e-1f) * z * x + x;
  float c =
      ((2.443315711809948e-5f * z - 1.388731625493765e-3f) * z + 4.166664568298827e-2f) * z * z -
      0.5f * z + 1.0f;
  return {c, s};
}

inline Vec2 squareToUniformDisk(Vec2 u) {
  // Shirley-Chiu concentric map: area preserving, low distortion. The angle is pi/4 times
  // the smaller coordinate's ratio to the larger, plus pi/2 in the upper and lower wedges,
  // where cos(pi/2 - x) = sin x and sin(pi/2 - x) = cos x.
  // Both wedges in one branch-free pass: u is random, so a branch on the wedge would be
  // mispredicted half the time.
  float a = 2.0f * u.x - 1.0f, b = 2.0f * u.y - 1.0f;
  if (a == 0.0f && b == 0.0f) return Vec2(0.0f);
  // A bit mask, not a conditional: GCC turns a float select into a branch.
  const uint32_t wide = 0u - static_cast<uint32_t>(a * a > b * b);
  const auto pick = [wide](float x, float y) {
    return std::bit_cast<float>((std::bit_cast<uint32_t>(x) & wide) |
                                (std::bit_cast<uint32_t>(y) & ~wide));
  };
  const float r = pick(a, b);
  Vec2 cs = cosSinQuarterTurn((kPi / 4.0f) * (pick(b, a) / r));
  return {r * pick(cs.x, cs.y), r * pick(cs.y, cs.x)};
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
