#pragma once
// The one BSDF interface every integrator uses, in the local shading frame (z = shading
// normal, wo on the +z side). evalCos includes the cosine factor |cos θi|; sample returns
// the weight f·|cos θi|/pdf directly so integrators never divide by a delta pdf. Delta
// lobes are flagged and give 0 from evalCos and pdf (only sample() reaches them).
//
// A Bsdf is built per hit by its material, with the parameters already turned into the
// representation's channel values, so the reflection maths never sees wavelengths.
#include <cstdint>
#include <optional>

#include "core/frame.h"
#include "materials/lobes.h"
#include "spectral/sampled_spectrum.h"

namespace prisme {

enum LobeFlags : uint32_t {
  kLobeNone = 0,
  kLobeReflection = 1u << 0,
  kLobeTransmission = 1u << 1,
  kLobeDiffuse = 1u << 2,
  kLobeGlossy = 1u << 3,
  kLobeSpecular = 1u << 4,  // delta
};

template <int N>
struct BsdfSample {
  Vec3 wi{0.0f};  // local frame
  SampledSpectrum<N> weight{};  // f·|cos θi| / pdf
  float pdf = 0.0f;             // solid angle; meaningless for delta lobes
  uint32_t lobe = kLobeNone;
  bool isDelta() const { return (lobe & kLobeSpecular) != 0; }
};

// Lambert + normalised Phong, the materials of the first renderer; [materials] extends
// this closure with the other models behind the same four calls.
template <int N>
class Bsdf {
 public:
  using Spectrum = SampledSpectrum<N>;

  // specularProbability: the share of samples given to the glossy lobe; materials
  // compute it once where their values do not change between paths.
  Bsdf(const Spectrum& kd, const Spectrum& ks, float exponent, float specularProbability)
      : kd_(kd), ks_(ks), n_(exponent), specularProbability_(specularProbability) {}

  static float specularProbabilityOf(const Spectrum& kd, const Spectrum& ks) {
    float d = kd.maxValue(), s = ks.maxValue();
    return (d + s) > 0.0f ? s / (d + s) : 0.0f;
  }

  uint32_t lobes() const {
    uint32_t f = kLobeNone;
    if (specularProbability_ < 1.0f) f |= kLobeReflection | kLobeDiffuse;
    if (specularProbability_ > 0.0f) f |= kLobeReflection | kLobeGlossy;
    return f;
  }
  bool hasNonDeltaLobes() const { return lobes() != kLobeNone; }

  Spectrum evalCos(const Vec3& wo, const Vec3& wi) const {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return Spectrum(0.0f);
    Spectrum f = kd_ * lobes::lambertEval();
    if (specularProbability_ > 0.0f) f += ks_ * lobes::phongEval(wo, wi, n_);
    return f * wi.z;
  }

  float pdf(const Vec3& wo, const Vec3& wi) const {
    if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
    return (1.0f - specularProbability_) * lobes::lambertPdf(wi) +
           specularProbability_ * lobes::phongPdf(wo, wi, n_);
  }

  std::optional<BsdfSample<N>> sample(const Vec3& wo, float uLobe, Vec2 u) const {
    if (wo.z <= 0.0f || !hasNonDeltaLobes()) return std::nullopt;
    if (specularProbability_ == 0.0f) {
      // Pure Lambert with cosine sampling: f·cos/pdf is exactly kd, no need to evaluate.
      BsdfSample<N> s;
      s.wi = lobes::lambertSample(u);
      s.pdf = lobes::lambertPdf(s.wi);
      if (!(s.pdf > 0.0f)) return std::nullopt;
      s.weight = kd_;
      s.lobe = kLobeReflection | kLobeDiffuse;
      return s;
    }
    Vec3 wi = uLobe < specularProbability_ ? lobes::phongSample(wo, u, n_)
                                           : lobes::lambertSample(u);
    if (wi.z <= 0.0f) return std::nullopt;
    float p = pdf(wo, wi);
    if (!(p > 0.0f)) return std::nullopt;
    BsdfSample<N> s;
    s.wi = wi;
    s.pdf = p;
    s.weight = evalCos(wo, wi) / p;
    s.lobe = kLobeReflection | (uLobe < specularProbability_ ? kLobeGlossy : kLobeDiffuse);
    return s;
  }

 private:
  Spectrum kd_, ks_;
  float n_;
  float specularProbability_;
};

}  // namespace prisme
