#pragma once
// Smooth dielectric interface (glass, water): delta reflection with the exact Fresnel
// reflectance F and delta refraction by Snell's law with 1 - F, total internal reflection
// included (materials/fresnel.h). Two-sided, unlike the other models: wo.z < 0 means the
// path is inside, and the interface is seen with 1/eta.
//
// Conventions (pbrt-v4's DielectricBxDF): eta = η_inside / η_outside (inside = -z side), one
// scalar for all channels (dispersion needs a per-wavelength eta, and thus one path per
// wavelength: the integrator's business). Reflection or refraction is chosen with
// probability F, so the weights are 1 (reflection) and, for refraction, 1/η'² in
// TransportMode::Radiance or 1 in TransportMode::Importance, with η' = η_t/η_i of the
// sampled crossing (Veach 1997 §5.2: radiance is compressed into the denser medium). The
// returned pdf is that discrete probability. etaRatio() gives η' for the integrator's
// Russian roulette bookkeeping (pbrt's etaScale).
#include "materials/fresnel.h"
#include "materials/models/common.h"

namespace prisme::models {

template <int N>
struct Dielectric {
  using Spectrum = SampledSpectrum<N>;
  float eta = 1.5f;  // > 0
  TransportMode mode = TransportMode::Radiance;

  uint32_t lobes() const {
    // An index-matched interface never reflects.
    return eta == 1.0f ? (kLobeTransmission | kLobeSpecular)
                       : (kLobeReflection | kLobeTransmission | kLobeSpecular);
  }
  Spectrum evalCos(const Vec3&, const Vec3&) const { return Spectrum(0.0f); }
  float pdf(const Vec3&, const Vec3&) const { return 0.0f; }

  float reflectance(float cosTheta) const { return fresnelDielectric(cosTheta, eta); }

  // η_t / η_i for a sampled pair: 1 for reflection, eta entering, 1/eta leaving.
  float etaRatio(const Vec3& wo, const Vec3& wi) const {
    if (wo.z * wi.z > 0.0f) return 1.0f;
    return wo.z > 0.0f ? eta : 1.0f / eta;
  }

  std::optional<BsdfSample<N>> sample(const Vec3& wo, float uLobe, Vec2 /*u*/) const {
    if (wo.z == 0.0f || !std::isfinite(wo.z)) return std::nullopt;
    float F = reflectance(wo.z);
    if (uLobe < F) return makeDeltaSample<N>(reflectZ(wo), Spectrum(1.0f), F, kLobeReflection);
    std::optional<Vec3> wt = refract(wo, eta);
    // Unreachable in exact arithmetic (F = 1 under TIR and uLobe < 1), kept for safety.
    if (!wt) return makeDeltaSample<N>(reflectZ(wo), Spectrum(1.0f), 1.0f, kLobeReflection);
    float scale = mode == TransportMode::Radiance ? 1.0f / sqr(etaRatio(wo, *wt)) : 1.0f;
    return makeDeltaSample<N>(*wt, Spectrum(scale), 1.0f - F, kLobeTransmission);
  }

  // Both branches at once, Fresnel-weighted rather than chosen (Whitted 1980): reflection
  // with F, refraction with (1 - F)/η'² (radiance) or 1 - F (importance); under total
  // internal reflection F = 1 and only the reflection is listed. The same F and refract()
  // as sample(), so the two never disagree about TIR.
  int deltaLobes(const Vec3& wo, DeltaLobe<N>* out) const {
    if (wo.z == 0.0f || !std::isfinite(wo.z)) return 0;
    float F = reflectance(wo.z);
    int n = 0;
    if (F > 0.0f) out[n++] = {reflectZ(wo), Spectrum(F), kLobeReflection | kLobeSpecular, 1.0f};
    std::optional<Vec3> wt = refract(wo, eta);
    if (wt && F < 1.0f) {
      float ratio = etaRatio(wo, *wt);
      float scale = mode == TransportMode::Radiance ? 1.0f / sqr(ratio) : 1.0f;
      out[n++] = {*wt, Spectrum((1.0f - F) * scale), kLobeTransmission | kLobeSpecular, ratio};
    }
    return n;
  }
};

}  // namespace prisme::models
