#pragma once
// Blinn-Phong (Blinn 1977, "Models of light reflection for computer synthesized pictures"),
// normalised as a microfacet model: the Blinn distribution D(h) = (n+2)/(2π) cos^n θh obeys
// ∫ D cos θh dω = 1, and with the implicit geometry term G = cos θi cos θo and F = 1
// (Hoffman 2010, "Physics and math of shading"; Akenine-Möller et al., RTR4 §9.8)
//     f = kd/π + ks D(h) / 4 = kd/π + ks (n+2)/(8π) cos^n θh.
// Reciprocal (h is symmetric). The specular albedo is < 1 at every angle and tends to cos²θo
// as n → ∞ (the implicit G darkens grazing angles: the price of dropping a real G);
// kd + ks <= 1 bounds the total albedo by 1. n = 0 gives the constant ks/(4π).
//
// Sampling: h with density D(h) cos θh (cos θh = u^{1/(n+2)}), wi = reflect(wo, h), so
// pdf(wi) = D(h) cos θh / (4 wo·h) (Walter et al. 2007's reflection Jacobian), mixed with
// cosine-weighted diffuse. The exponent is a plain float: no threshold is needed, since
// cos^n is evaluated as exp(n log c) and its ratio to the pdf stays bounded as n → ∞.
#include "core/warp.h"
#include "materials/models/common.h"

namespace prisme::models {

template <int N>
struct BlinnPhong {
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
    auto h = halfVector(wo, wi);
    return (kd * kInvPi + ks * (h ? 0.25f * distribution(h->h.z) : 0.0f)) * wi.z;
  }

  float pdf(const Vec3& wo, const Vec3& wi) const {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
    auto h = halfVector(wo, wi);
    return pdfWith(wi, h ? *h : HalfVector{Vec3(0.0f), 0.0f});
  }

  std::optional<BsdfSample<N>> sample(const Vec3& wo, float uLobe, Vec2 u) const {
    if (wo.z <= 0.0f || lobes() == kLobeNone) return std::nullopt;
    float ps = specularSelectProbability(kd, ks);
    if (uLobe >= ps) {
      Vec3 wi = warp::squareToCosineHemisphere(u);
      return makeSample<N>(wi, evalCos(wo, wi), pdf(wo, wi), kLobeReflection | kLobeDiffuse);
    }
    Vec3 h = samplePowerCosineLobe(Vec3(0, 0, 1), exponent + 1.0f, u);
    if (glm::dot(wo, h) <= 0.0f) return std::nullopt;
    Vec3 wi = reflectAbout(wo, h);
    if (wi.z <= 0.0f) return std::nullopt;
    // Evaluated with the sampled h, not one rebuilt from wo + wi: the two differ by
    // rounding, which matters for narrow lobes at grazing angles.
    Spectrum fCos = (kd * kInvPi + ks * (0.25f * distribution(h.z))) * wi.z;
    return makeSample<N>(wi, fCos, pdfWith(wi, HalfVector{h, glm::dot(wo, h)}),
                         kLobeReflection | kLobeGlossy);
  }

 private:
  float distribution(float cosH) const {
    return (exponent + 2.0f) * kInv2Pi * cosPower(cosH, exponent);
  }
  float pdfWith(const Vec3& wi, const HalfVector& hv) const {
    const Vec3& h = hv.h;
    float ps = specularSelectProbability(kd, ks);
    float p = (1.0f - ps) * wi.z * kInvPi;
    float oh = hv.cosOH;
    if (oh > 0.0f && h.z > 0.0f) p += ps * distribution(h.z) * h.z / (4.0f * oh);
    return p;
  }
};

}  // namespace prisme::models
