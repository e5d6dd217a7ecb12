#pragma once
// Perfect specular reflection (the lecture's "réflexion parfaite", Descartes' law): a delta lobe
// at (-x, -y, z) with reflectance r per channel. evalCos and pdf are 0 (a delta has no finite
// density); only sample() reaches it, with weight r.
#include "materials/models/common.h"

namespace prisme::models {

template <int N>
struct Mirror {
  using Spectrum = SampledSpectrum<N>;
  Spectrum r{1.0f};

  uint32_t lobes() const { return r.isZero() ? kLobeNone : (kLobeReflection | kLobeSpecular); }
  Spectrum evalCos(const Vec3&, const Vec3&) const { return Spectrum(0.0f); }
  float pdf(const Vec3&, const Vec3&) const { return 0.0f; }

  static constexpr bool kReadsLobeNumber = false;  // one lobe: sample() ignores uLobe
  std::optional<BsdfSample<N>> sample(const Vec3& wo, float /*uLobe*/, Vec2 /*u*/) const {
    if (wo.z <= 0.0f || r.isZero()) return std::nullopt;
    return makeDeltaSample<N>(reflectZ(wo), r, 1.0f, kLobeReflection);
  }
  // The one delta lobe, for integrators that follow every branch (Bsdf::deltaLobes).
  int deltaLobes(const Vec3& wo, DeltaLobe<N>* out) const {
    if (wo.z <= 0.0f || r.isZero()) return 0;
    out[0] = {reflectZ(wo), r, kLobeReflection | kLobeSpecular, 1.0f};
    return 1;
  }
};

}  // namespace prisme::models
