#pragma once
// Smooth conductor: a delta mirror weighted by the exact Fresnel reflectance of the complex
// index n + ik (Born & Wolf §14.2, see materials/fresnel.h), per channel. n, k are relative
// to the outside medium and already projected to the representation's channels (e.g. from
// measured tables such as Rakić 1998 or Palik). Reciprocal (F depends only on |cos θ|).
#include "materials/fresnel.h"
#include "materials/models/common.h"

namespace prisme::models {

template <int N>
struct Conductor {
  using Spectrum = SampledSpectrum<N>;
  Spectrum n{1.0f}, k{0.0f};
  Spectrum tint{1.0f};  // artistic scale of the reflectance (1 = the measured metal)

  uint32_t lobes() const { return kLobeReflection | kLobeSpecular; }
  Spectrum evalCos(const Vec3&, const Vec3&) const { return Spectrum(0.0f); }
  float pdf(const Vec3&, const Vec3&) const { return 0.0f; }

  Spectrum reflectance(float cosTheta) const { return fresnelConductor(cosTheta, n, k) * tint; }

  static constexpr bool kReadsLobeNumber = false;  // one lobe: sample() ignores uLobe
  std::optional<BsdfSample<N>> sample(const Vec3& wo, float /*uLobe*/, Vec2 /*u*/) const {
    if (wo.z <= 0.0f) return std::nullopt;
    return makeDeltaSample<N>(reflectZ(wo), reflectance(wo.z), 1.0f, kLobeReflection);
  }
  int deltaLobes(const Vec3& wo, DeltaLobe<N>* out) const {
    if (wo.z <= 0.0f) return 0;
    out[0] = {reflectZ(wo), reflectance(wo.z), kLobeReflection | kLobeSpecular, 1.0f};
    return 1;
  }
};

}  // namespace prisme::models
