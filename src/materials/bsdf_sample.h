#pragma once
// What a BSDF sample returns, and the lobe flags every model and integrator shares.
#include <cstdint>

#include "core/math.h"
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
  Vec3 wi{0.0f};                // local frame
  SampledSpectrum<N> weight{};  // f·|cos θi| / pdf
  float pdf = 0.0f;             // solid angle; for delta lobes the discrete probability
  uint32_t lobe = kLobeNone;
  float eta = 1.0f;  // η_t / η_i of a refraction (1 otherwise), for Russian roulette
  bool isDelta() const { return (lobe & kLobeSpecular) != 0; }
  bool isTransmission() const { return (lobe & kLobeTransmission) != 0; }
};

// One delta component of a BSDF, listed in full rather than sampled: what an integrator
// that follows every specular branch (Whitted 1980) needs. `weight` is what the radiance
// arriving along wi is multiplied by (f·|cos θi| integrated over the delta: the reflectance
// for a mirror, F for a dielectric's reflection, (1 - F)/η'² for its refraction in
// radiance transport); `eta` is η' = η_t/η_i of a refraction (1 otherwise), so the
// transmitted power fraction is weight·η'².
template <int N>
struct DeltaLobe {
  Vec3 wi{0.0f};  // local frame
  SampledSpectrum<N> weight{};
  uint32_t lobe = kLobeNone;  // kLobeSpecular with kLobeReflection or kLobeTransmission
  float eta = 1.0f;
  bool isTransmission() const { return (lobe & kLobeTransmission) != 0; }
};

}  // namespace prisme
