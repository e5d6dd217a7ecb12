#pragma once
// Fresnel reflectance and Snell refraction, in the cosine forms that stay finite at normal
// and grazing incidence (the lecture's sin/tan form is 0/0 at normal incidence). Formulas: Born &
// Wolf, "Principles of Optics" §1.5.2 (dielectric) and §14.2 (absorbing media, complex
// index); arranged as in pbrt-v4 §9.3.
#include <optional>

#include "core/math.h"
#include "spectral/sampled_spectrum.h"

namespace prisme {

// Unpolarised reflectance of a dielectric interface. eta = η_t / η_i, the index on the -z
// (inside) side over the index on the +z side; a negative cosThetaI means the ray arrives
// from inside, and the interface is then seen with 1/eta. Returns 1 under total internal
// reflection and exactly 0 for eta == 1 (no interface). Precondition: eta > 0.
float fresnelDielectric(float cosThetaI, float eta);

// Unpolarised reflectance of an absorbing medium with complex relative index n + ik seen
// from a dielectric (cosThetaI in [0, 1], clamped). k = 0 falls back to the dielectric form
// (bit for bit fresnelDielectric(cosThetaI, n)).
float fresnelConductor(float cosThetaI, float n, float k);

// The same for `count` channels at one angle: out[i] = fresnelConductor(cosThetaI, n[i],
// k[i]), exactly (the scalar form is this with count 1). One branch-free loop over the
// arrays that the compiler vectorises (fresnel.cpp says how).
void fresnelConductor(float cosThetaI, const float* n, const float* k, float* out, int count);

template <int N>
SampledSpectrum<N> fresnelConductor(float cosThetaI, const SampledSpectrum<N>& n,
                                    const SampledSpectrum<N>& k) {
  SampledSpectrum<N> r;
  fresnelConductor(cosThetaI, n.c.data(), k.c.data(), r.c.data(), N);
  return r;
}

// Reflectance at normal incidence, the closed forms the tests check against.
inline float fresnelDielectricNormal(float eta) {
  return sqr((eta - 1.0f) / (eta + 1.0f));
}
inline float fresnelConductorNormal(float n, float k) {
  return (sqr(n - 1.0f) + sqr(k)) / (sqr(n + 1.0f) + sqr(k));
}

// Snell refraction of w (pointing away from the surface, either side) through an
// interface with normal +z and relative index eta (as in fresnelDielectric). Returns the
// transmitted direction, on the other side, or nullopt under total internal reflection;
// the TIR decision uses the same expression as fresnelDielectric so the two always agree.
std::optional<Vec3> refract(const Vec3& w, float eta);

}  // namespace prisme
