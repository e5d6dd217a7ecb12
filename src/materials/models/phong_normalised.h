#pragma once
// Energy-conserving Phong (Lewis 1994, "Making shaders more physically plausible";
// Lafortune & Willems 1994): f = kd/π + ks (n+2)/(2π) cos^n α, α between wi and the mirror
// direction of wo. The (n+2)/(2π) factor makes the specular albedo exactly ks at normal
// incidence and smaller elsewhere, so kd + ks <= 1 bounds the albedo by 1. Reciprocal: cos α
// is symmetric in (wo, wi).
//
// Sampling: a mixture of cosine-weighted diffuse and the (n+1)/(2π) cos^n α lobe around the
// mirror direction; lobe samples below the horizon are rejected, and pdf() counts them as
// lost (it stays the sampler's true density on the upper hemisphere).
#include "core/warp.h"
#include "materials/models/common.h"

namespace prisme::models {

template <int N>
struct PhongNormalised {
  using Spectrum = SampledSpectrum<N>;
  Spectrum kd{}, ks{};
  float exponent = 1.0f;  // n >= 0

  uint32_t lobes() const {
    uint32_t f = kLobeNone;
    if (!kd.isZero()) f |= kLobeReflection | kLobeDiffuse;
    if (!ks.isZero()) f |= kLobeReflection | kLobeGlossy;
    return f;
  }

  Spectrum evalCos(const Vec3& wo, const Vec3& wi) const {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return Spectrum(0.0f);
    float lobe = (exponent + 2.0f) * kInv2Pi * cosPower(glm::dot(reflectZ(wo), wi), exponent);
    return (kd * kInvPi + ks * lobe) * wi.z;
  }

  float pdf(const Vec3& wo, const Vec3& wi) const {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
    float ps = specularSelectProbability(kd, ks);
    return (1.0f - ps) * wi.z * kInvPi +
           ps * powerCosineLobePdf(glm::dot(reflectZ(wo), wi), exponent);
  }

  std::optional<BsdfSample<N>> sample(const Vec3& wo, float uLobe, Vec2 u) const {
    if (wo.z <= 0.0f || lobes() == kLobeNone) return std::nullopt;
    float ps = specularSelectProbability(kd, ks);
    bool glossy = uLobe < ps;
    Vec3 wi = glossy ? samplePowerCosineLobe(reflectZ(wo), exponent, u)
                     : warp::squareToCosineHemisphere(u);
    return makeSample<N>(wi, evalCos(wo, wi), pdf(wo, wi),
                         kLobeReflection | (glossy ? kLobeGlossy : kLobeDiffuse));
  }
};

}  // namespace prisme::models
