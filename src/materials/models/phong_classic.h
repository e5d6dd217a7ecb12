#pragma once
// The lecture's Phong model (Phong 1975, "Illumination for computer generated pictures", as on
// the slides "Illumination et ombrage"): I = Ip (kd cos θi + ks cos^n α), α between the
// mirror direction of the light and the viewer. Here evalCos(wo, wi) returns exactly the
// bracket, so the local integrator computes I = Ip · evalCos. Kept for that integrator and
// for comparison, and deliberately not physical:
//   - kd carries no 1/π (the diffuse albedo is π kd);
//   - the specular term has no cos θi, i.e. f = ks cos^n α / cos θi, which is not reciprocal
//     (f(wo, wi) ≠ f(wi, wo) off the mirror configuration) and not energy conserving;
//   - evalCos nevertheless stays finite everywhere, including cos θi → 0.
// Sampling uses the same mixture as PhongNormalised (cosine + power-cosine lobe), so
// weight = evalCos / pdf is exact; weights can exceed 1.
#include "core/warp.h"
#include "materials/models/common.h"

namespace prisme::models {

template <int N>
struct PhongClassic {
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
    return kd * wi.z + ks * cosPower(glm::dot(reflectZ(wo), wi), exponent);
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
