// Fresnel equations; see fresnel.h for the sources.
#include "materials/fresnel.h"

#include <algorithm>
#include <bit>
#include <cstdint>

namespace prisme {
namespace {

// cos²θt by Snell's law, 1 - (1 - cos²θi)/η² rearranged as (cos²θi + (η - 1)(η + 1)) / η²:
// no 1 - (1 - x) cancellation, so an index-matched interface gives cosθt = cosθi exactly and
// grazing incidence keeps its precision. <= 0 means total internal reflection.
float cos2Transmitted(float cosI, float eta) {
  return (cosI * cosI + (eta - 1.0f) * (eta + 1.0f)) / (eta * eta);
}

}  // namespace

float fresnelDielectric(float cosThetaI, float eta) {
  if (eta == 1.0f) return 0.0f;
  float cosI = std::clamp(cosThetaI, -1.0f, 1.0f);
  if (cosI < 0.0f) {
    eta = 1.0f / eta;
    cosI = -cosI;
  }
  float cos2T = cos2Transmitted(cosI, eta);
  if (cos2T <= 0.0f) return 1.0f;
  float cosT = std::sqrt(cos2T);
  // Both denominators are > 0 here: cosT > 0 outside TIR and eta > 0.
  float rParallel = (eta * cosI - cosT) / (eta * cosI + cosT);
  float rPerpendicular = (cosI - eta * cosT) / (cosI + eta * cosT);
  return 0.5f * (rParallel * rParallel + rPerpendicular * rPerpendicular);
}

// Born & Wolf §14.2 in real arithmetic (the form of pbrt-v3's FrConductor, Pharr, Jakob &
// Humphreys 2016, §8.2.1): with t0 = n² - k² - sin²θ, a² + b² = √(t0² + 4n²k²) = |η² - sin²θ|
// and a = Re √(η² - sin²θ),
//   Rs = (a² + b² + cos²θ - 2a cosθ) / (a² + b² + cos²θ + 2a cosθ),
//   Rp = Rs (t3 - t4) / (t3 + t4), t3 = cos²θ (a² + b²) + sin⁴θ, t4 = 2a cosθ sin²θ,
//   R = (Rs + Rp) / 2 = Rs t3 / (t3 + t4): one division.
// It replaces per-channel std::complex<double> arithmetic, whose division is a libgcc call
// with NaN checks (__divdc3) that no compiler vectorises: for 96 channels that was most of a
// metal's shading time. Two steps cancel, and are arranged so that they do not:
//   - t0 for n ≈ 1 at grazing angles or small n, k (n² - 1 + cos²θ - k²): computed in double
//     from the float inputs, where n², k² and sin²θ = (1 - cos)(1 + cos) are exact, so t0 is
//     correctly rounded to float;
//   - a² = (a² + b² + t0) / 2 for t0 < 0, the common case for metals (k > n): taken there as
//     2n²k² / (a² + b² - t0), the same value without cancellation.
// The rest runs in float. Against a long double evaluation of the complex form the result is
// within 3e-7 (a few float ulps of 1) over n in (0, 4], k in (0, 10] and all angles
// (tests/materials/fresnel_test.cpp); the float rounding of R itself is 6e-8.
//
// Channels with k = 0 take the dielectric form instead, with the same operations as
// fresnelDielectric (so bit-identical to it), selected per channel; that second loop runs
// only when some channel has k = 0 (measured metals have none).
//
// Every quantity is computed for every channel and the choices are selects: no branch in
// the loops. GCC would still not vectorise them under its defaults, for two reasons that do
// not touch the values computed: std::sqrt may set errno (a call path per element), and
// under -ftrapping-math a division that might raise an exception is never executed
// speculatively. This file is therefore compiled with -fno-math-errno -fno-trapping-math
// (CMakeLists.txt); nothing reads errno or the floating-point exception flags. The loops then
// compile to packed SSE2 (sqrtps, divps; checked with -fopt-info-vec-optimized).
namespace {

template <bool kDielectricChannels>
void fresnelConductorLoop(float cosThetaI, const float* __restrict n, const float* __restrict k,
                          float* __restrict out, int count) {
  const double cd = std::clamp(static_cast<double>(cosThetaI), 0.0, 1.0);
  const double sin2d = (1.0 - cd) * (1.0 + cd);
  const float c = std::clamp(cosThetaI, 0.0f, 1.0f), c2 = c * c;
  const float sin2 = static_cast<float>(sin2d), sin4 = sin2 * sin2;
  for (int i = 0; i < count; ++i) {
    const float t0 = static_cast<float>(double(n[i]) * n[i] - double(k[i]) * k[i] - sin2d);
    const float nk4 = 4.0f * (n[i] * n[i]) * (k[i] * k[i]);
    const float a2b2 = std::sqrt(t0 * t0 + nk4);
    const float a2 = t0 >= 0.0f ? 0.5f * (a2b2 + t0) : 0.5f * nk4 / (a2b2 - t0);
    const float a = std::sqrt(a2);
    const float t1 = a2b2 + c2, t2 = 2.0f * c * a;
    const float t3 = c2 * a2b2 + sin4, t4 = t2 * sin2;
    const float conductor = (t1 - t2) * t3 / ((t1 + t2) * (t3 + t4));
    if constexpr (kDielectricChannels) {
      // fresnelDielectric(c, n[i]) for c in [0, 1], branch-free: the same expressions.
      const float eta = n[i];
      const float cos2T = (c * c + (eta - 1.0f) * (eta + 1.0f)) / (eta * eta);
      const float cosT = std::sqrt(std::max(cos2T, 0.0f));
      const float rParallel = (eta * c - cosT) / (eta * c + cosT);
      const float rPerpendicular = (c - eta * cosT) / (c + eta * cosT);
      const float fresnel = 0.5f * (rParallel * rParallel + rPerpendicular * rPerpendicular);
      const float dielectric = eta == 1.0f ? 0.0f : (cos2T <= 0.0f ? 1.0f : fresnel);
      out[i] = k[i] == 0.0f ? dielectric : conductor;
    } else {
      out[i] = conductor;
    }
  }
}

}  // namespace

void fresnelConductor(float cosThetaI, const float* n, const float* k, float* out, int count) {
  // Integer test of k == 0 (+0 and -0), branch-free so that it vectorises too.
  uint32_t anyZero = 0;
  for (int i = 0; i < count; ++i)
    anyZero |= (std::bit_cast<uint32_t>(k[i]) & 0x7fffffffu) == 0 ? 1u : 0u;
  if (anyZero)
    fresnelConductorLoop<true>(cosThetaI, n, k, out, count);
  else
    fresnelConductorLoop<false>(cosThetaI, n, k, out, count);
}

float fresnelConductor(float cosThetaI, float n, float k) {
  float r;
  fresnelConductor(cosThetaI, &n, &k, &r, 1);
  return r;
}

std::optional<Vec3> refract(const Vec3& w, float eta) {
  float cosI = w.z;
  Vec3 n(0.0f, 0.0f, 1.0f);
  if (cosI < 0.0f) {
    eta = 1.0f / eta;
    cosI = -cosI;
    n = -n;
  }
  float cos2T = cos2Transmitted(cosI, eta);
  if (cos2T <= 0.0f) return std::nullopt;
  float cosT = std::sqrt(cos2T);
  // pbrt-v4 §9.3.2: wt = -w/η + (cosθi/η - cosθt) n.
  return glm::normalize(-w / eta + (cosI / eta - cosT) * n);
}

}  // namespace prisme
