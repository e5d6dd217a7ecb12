#pragma once
// Rough dielectric interface (frosted glass, etched or ground surfaces): the microfacet BSDF
// of Walter et al. 2007, "Microfacet models for refraction through rough surfaces", with a
// Beckmann or GGX distribution. Two-sided and with the conventions of the smooth
// Dielectric (dielectric.h): eta = η_inside / η_outside, wo.z < 0 means the path is inside,
// η' = η_t/η_i of the crossing from wo's side to wi's side, radiance scaled by 1/η'².
//
// With m the microfacet normal that turns wo into wi, oriented to +z:
//   reflection (wo, wi on one side), m ∝ wo + wi:
//     f = F(wo·m) D(m) G / (4 |cos θo cos θi|);
//   refraction (opposite sides), m ∝ wo + η' wi (Walter's generalised half vector):
//     f = (1 - F(wo·m)) D(m) G |wi·m| |wo·m| / (|cos θo cos θi| (wi·m + wo·m / η')²),
//     divided by η'² in TransportMode::Radiance (Veach 1997 §5.2);
// zero when either direction sees m from behind. G = 1 / (1 + Λo + Λi), the height-correlated
// reflection form (Heitz 2014), used for refraction too as pbrt-v4 does.
//
// Sampling follows the smooth model: a normal m from the distribution's sampler for the view
// from wo's side (GGX: the visible normals; Beckmann: D cos θm, whose facets that wo sees
// from behind are rejected), then reflection about m with probability F(wo·m), else
// refraction through m (Walter 2007), so the pdf is D_wo(m) F / (4 |wo·m|) or
// D_wo(m) (1 - F) |wi·m| / (wi·m + wo·m / η')². A single eta serves every channel, as in the
// smooth model (a dispersive material keeps one wavelength before this is built).
//
// Below kSpecularRoughnessThreshold on both axes, and for eta = 1 (an index-matched interface
// bends no light whatever its facets), it is the smooth Dielectric, delta lobes included.
#include "core/frame.h"
#include "materials/fresnel.h"
#include "materials/microfacet_distribution.h"
#include "materials/models/common.h"
#include "materials/models/dielectric.h"

namespace prisme::models {

template <int N>
struct RoughDielectric {
  using Spectrum = SampledSpectrum<N>;
  float eta = 1.5f;  // > 0
  float alphaX = 0.1f, alphaY = 0.1f;
  MicrofacetDistribution ndf = MicrofacetDistribution::Beckmann;
  TransportMode mode = TransportMode::Radiance;

  // Within 1e-3 of an index of 1 the surface is all but invisible (it reflects
  // ((η - 1) / (η + 1))² < 2.5e-7 and bends light by under a milliradian): it is the smooth
  // interface. The rough lobes' generalised half vector wo + η wi cancels there to rounding,
  // and their density and samples were lost (23% of the light at 1 + 1e-7, 7% at 1 + 1e-5).
  static constexpr float kIndexMatchedTolerance = 1e-3f;
  bool isSpecular() const {
    return std::max(alphaX, alphaY) < kSpecularRoughnessThreshold ||
           std::abs(eta - 1.0f) < kIndexMatchedTolerance;
  }
  Dielectric<N> smooth() const { return {eta, mode}; }

  uint32_t lobes() const {
    return isSpecular() ? smooth().lobes() : (kLobeReflection | kLobeTransmission | kLobeGlossy);
  }
  float etaRatio(const Vec3& wo, const Vec3& wi) const { return smooth().etaRatio(wo, wi); }

  SampledSpectrum<N> evalCos(const Vec3& wo, const Vec3& wi) const {
    Pair p = pair(wo, wi);
    return p.valid ? Spectrum(value(wo, wi, p)) : Spectrum(0.0f);
  }

  float pdf(const Vec3& wo, const Vec3& wi) const {
    Pair p = pair(wo, wi);
    return p.valid ? density(wo, wi, p) : 0.0f;
  }

  std::optional<BsdfSample<N>> sample(const Vec3& wo, float uLobe, Vec2 u) const {
    if (wo.z == 0.0f || !std::isfinite(wo.z)) return std::nullopt;
    if (isSpecular()) return smooth().sample(wo, uLobe, u);
    Vec3 m = distribution().sampleNormal(wo.z > 0.0f ? wo : -wo, u);
    float cosOM = glm::dot(wo, m);
    if (!(m.z > 0.0f) || !(cosOM * wo.z > 0.0f)) return std::nullopt;
    float F = fresnelDielectric(cosOM, eta);
    Vec3 wi;
    if (uLobe < F) {
      wi = reflectAbout(wo, m);
      if (!(wi.z * wo.z > 0.0f)) return std::nullopt;
    } else {
      Frame facet(m);
      std::optional<Vec3> wt = refract(facet.toLocal(wo), eta);
      // Unreachable in exact arithmetic (F = 1 under total internal reflection).
      if (!wt) return std::nullopt;
      wi = facet.toWorld(*wt);
      if (!(wi.z * wo.z < 0.0f)) return std::nullopt;
    }
    // Evaluated with the sampled m rather than one rebuilt from wo and wi (see common.h), and
    // with the F that pdf() uses: the choice above differs from it by rounding only.
    bool reflection = wi.z * wo.z > 0.0f;
    if (!reflection) F = refractionFresnel(wo, wi, m, cosOM);
    Pair p{true, reflection, m, std::abs(cosOM), F};
    float pdf = density(wo, wi, p);
    if (!(pdf > 0.0f) || !std::isfinite(pdf)) return std::nullopt;
    BsdfSample<N> s;
    s.wi = wi;
    s.pdf = pdf;
    s.weight = Spectrum(value(wo, wi, p) / pdf);
    if (!s.weight.allFinite()) return std::nullopt;
    s.lobe = (p.reflection ? kLobeReflection : kLobeTransmission) | kLobeGlossy;
    return s;
  }

  int deltaLobes(const Vec3& wo, DeltaLobe<N>* out) const {
    return isSpecular() ? smooth().deltaLobes(wo, out) : 0;
  }

 private:
  // The facet that turns wo into wi, with |wo·m| and F(wo·m); valid = false when there is
  // none (a direction on the horizon, a facet seen from behind, m = 0).
  struct Pair {
    bool valid = false;
    bool reflection = false;
    Vec3 m{0.0f};
    float absCosOM = 0.0f;
    float F = 0.0f;
  };

  Microfacet distribution() const {
    return Microfacet(ndf, std::max(alphaX, kSpecularRoughnessThreshold),
                      std::max(alphaY, kSpecularRoughnessThreshold));
  }

  // F of a refraction pair from the cosine on the side of lower index. From the denser side
  // F(cos θ) has an infinite slope at the critical angle and turns the rounding of wo·m into
  // errors of 1e-3; from the other side the same value is well conditioned, and (wo, wi) and
  // (wi, wo) agree.
  float refractionFresnel(const Vec3& wo, const Vec3& wi, const Vec3& m, float cosOM) const {
    bool woOnRarerSide = (wo.z > 0.0f) == (eta > 1.0f);
    return fresnelDielectric(woOnRarerSide ? cosOM : glm::dot(wi, m), eta);
  }

  // η' = η_t / η_i of a refraction from wo's side.
  float crossingRatio(const Vec3& wo) const { return wo.z > 0.0f ? eta : 1.0f / eta; }

  Pair pair(const Vec3& wo, const Vec3& wi) const {
    Pair p;
    if (isSpecular() || wo.z == 0.0f || wi.z == 0.0f) return p;
    p.reflection = wo.z * wi.z > 0.0f;
    Vec3 m;
    float cosOM;
    if (p.reflection) {
      // |wo·m| from the sum's length: exact for unit vectors and accurate at grazing.
      std::optional<HalfVector> h = halfVector(wo, wi);
      if (!h) return p;
      m = h->h;
      cosOM = h->cosOH;
    } else {
      Vec3 sum = wo + crossingRatio(wo) * wi;
      float len2 = glm::dot(sum, sum);
      if (!(len2 > 0.0f) || !std::isfinite(len2)) return p;
      m = sum / std::sqrt(len2);
      cosOM = glm::dot(wo, m);
    }
    if (m.z < 0.0f) {
      m = -m;
      cosOM = -cosOM;
    }
    // Both directions must see the facet from their own side of the macro surface.
    if (!(m.z > 0.0f) || !(cosOM * wo.z > 0.0f) || !(glm::dot(wi, m) * wi.z > 0.0f)) return p;
    p.valid = true;
    p.m = m;
    p.absCosOM = std::abs(cosOM);
    p.F = p.reflection ? fresnelDielectric(cosOM, eta) : refractionFresnel(wo, wi, m, cosOM);
    return p;
  }

  // f |cos θi|: the cos θi of the denominators cancels, so a grazing wi costs nothing.
  float value(const Vec3& wo, const Vec3& wi, const Pair& p) const {
    Microfacet d = distribution();
    float dg = d.D(p.m) * d.G(wo, wi);
    if (p.reflection) return p.F * dg / (4.0f * std::abs(wo.z));
    float ratio = crossingRatio(wo);
    float cosIM = glm::dot(wi, p.m);
    float denom = sqr(cosIM + glm::dot(wo, p.m) / ratio);
    if (!(denom > 0.0f)) return 0.0f;
    float f = (1.0f - p.F) * dg * std::abs(cosIM) * p.absCosOM / (std::abs(wo.z) * denom);
    return mode == TransportMode::Radiance ? f / sqr(ratio) : f;
  }

  float density(const Vec3& wo, const Vec3& wi, const Pair& p) const {
    float normal = distribution().normalPdf(wo.z > 0.0f ? wo : -wo, p.m, p.absCosOM);
    if (p.reflection) return p.F * normal / (4.0f * p.absCosOM);
    float cosIM = glm::dot(wi, p.m);
    float denom = sqr(cosIM + glm::dot(wo, p.m) / crossingRatio(wo));
    if (!(denom > 0.0f)) return 0.0f;
    return (1.0f - p.F) * normal * std::abs(cosIM) / denom;
  }
};

}  // namespace prisme::models
