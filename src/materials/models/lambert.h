#pragma once
// Lambert 1760 diffuse reflection: f = kd / π, cosine-weighted sampling (Malley's method).
// Reciprocal; albedo = kd, so kd <= 1 keeps it energy conserving.
#include "core/warp.h"
#include "materials/models/common.h"

namespace prisme::models {

template <int N>
struct Lambert {
  using Spectrum = SampledSpectrum<N>;
  Spectrum kd{};

  uint32_t lobes() const { return kd.isZero() ? kLobeNone : (kLobeReflection | kLobeDiffuse); }

  Spectrum evalCos(const Vec3& wo, const Vec3& wi) const {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return Spectrum(0.0f);
    return kd * (kInvPi * wi.z);
  }

  float pdf(const Vec3& wo, const Vec3& wi) const {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
    return wi.z * kInvPi;
  }

  static constexpr bool kReadsLobeNumber = false;  // one lobe: sample() ignores uLobe
  std::optional<BsdfSample<N>> sample(const Vec3& wo, float /*uLobe*/, Vec2 u) const {
    if (wo.z <= 0.0f || kd.isZero()) return std::nullopt;
    Vec3 wi = warp::squareToCosineHemisphere(u);
    float p = pdf(wo, wi);
    if (!(p > 0.0f)) return std::nullopt;
    // f·cos/pdf is exactly kd for cosine sampling: no division, no rounding.
    BsdfSample<N> s;
    s.wi = wi;
    s.pdf = p;
    s.weight = kd;
    s.lobe = kLobeReflection | kLobeDiffuse;
    return s;
  }
};

}  // namespace prisme::models
