#pragma once
// The lecture's local illumination model ("Illumination et ombrage"): what a surface point
// sends towards the viewer from the lights alone, with no interaction between objects,
//   I = Ia ka + Σ_lights Ip (kd cos θ + ks cos^n α),
// generalised to any material by the BSDF: I = Ia ka + Σ_lights f(wo, wi) cos θi Li, where
// Li is what the light delivers at the point (Ip / r² for point and spot lights, the
// irradiance of a directional light). phong_classic's evalCos is exactly the bracket, so
// that material gives the lecture's formula term for term. Delta lobes (mirror, glass) have
// no direct term: such materials show Ia ka only.
//
// Area and environment lights are integrated by the path tracer's light sampling, one
// sample per light and call (so they are noisy and converge with spp); point, spot and
// directional lights are exact with their one sample. Visibility is the caller's: the local
// integrator tests none, Whitted's traces a shadow ray.
#include "core/frame.h"
#include "core/sampler.h"
#include "integrators/prepared_scene.h"

namespace prisme {

// The frame the BSDF is evaluated in, as the path tracer builds it: one-sided models see
// the side the viewer is on (the shading normal turned towards it), transmissive ones keep
// the normal's own side so that inside and outside differ. `ngFacing` is the geometric
// normal on the viewer's side.
template <int N>
Frame shadingFrame(const Bsdf<N>& bsdf, const Vec3& ns, const Vec3& ngFacing,
                   const Vec3* tangent = nullptr) {
  Vec3 n = bsdf.isTwoSided() ? ns : (glm::dot(ns, ngFacing) < 0.0f ? -ns : ns);
  return tangent ? Frame(n, *tangent) : Frame(n);
}

// Ia ka plus every light's direct term, with `visible(lightSample)` deciding whether a
// light point is seen (the local model: always; Whitted: a shadow ray). Area and
// environment lights take one sample each, from the dimensions of (depth, corner): corner 0
// is the hit itself, 1-3 a Gouraud triangle's corners.
template <class R, class Visible>
typename R::Spectrum localRadianceWith(const PreparedScene<R>& s, const Vec3& p, const Frame& frame,
                                       const Vec3& woLocal, const Bsdf<R::kCapacity>& bsdf,
                                       const typename R::Spectrum& ka,
                                       const Wavelengths<R::kCapacity>& wl, const Sampler& sampler,
                                       int depth, int corner, Visible&& visible) {
  using Spectrum = typename R::Spectrum;
  Spectrum L(0.0f);
  if (s.ambient.valid()) L = ka * s.ambient(s.repr, wl);
  if (!bsdf.hasNonDeltaLobes()) return L;
  for (size_t l = 0; l < s.lights.size(); ++l) {
    const Light<R>& light = s.lights[l];
    Vec2 u(0.5f);
    float uc = 0.5f;
    if (light.kind == LightKind::Area || light.kind == LightKind::Environment) {
      using sample_dim::Use;
      const int i = static_cast<int>(l) * 4 + corner;
      u = sampler.get2D(sample_dim::bounce(depth, Use::LocalLightPosition, i));
      uc = sampler.get1D(sample_dim::bounce(depth, Use::LocalLightComponent, i));
    }
    auto ls = light.sample(light.spectrum(s.repr, wl), p, u, uc, wl);
    if (!ls) continue;
    Spectrum f = bsdf.evalCos(woLocal, frame.toLocal(ls->wi));
    if (f.isZero() || !visible(*ls)) continue;
    L += f * ls->radiance * (1.0f / ls->pdf);
  }
  return L;
}

// The local model at a triangle's corner (Gouraud shading evaluates it at the corners of the
// hit triangle): no visibility, the corner's normal `ns` as the only normal, turned to the
// side of the hit triangle the viewer sees (`ngFacing`, the triangle's geometric normal on
// that side), and no tangent (anisotropic lobes get an arbitrary one).
// A corner just behind the outline faces away from the eye while its triangle is seen. It
// keeps its own normal: the lecture's diffuse term does not depend on the eye, so such a
// corner is lit as much as the light it faces gives, and a corner facing away from the light
// stays dark. One-sided BSDFs see no light from below their horizon, so the direction to the
// eye is mirrored into the corner's upper hemisphere (the diffuse term is unchanged, and the
// highlight is continuous across the horizon).
// `uv`: where textured parameters are read; Gouraud passes the hit's (with its footprint), so
// a texture modulates the interpolated lighting instead of being sampled at three corners
// only.
template <class R>
typename R::Spectrum localRadianceAt(const PreparedScene<R>& s, const Vec3& p, const Vec3& ns,
                                     const Vec3& ngFacing, const Vec3& wo,
                                     const Material<R>& material,
                                     const Wavelengths<R::kCapacity>& wl, const Sampler& sampler,
                                     int corner, const UvFootprint& uv = {}) {
  auto bsdf = material.bsdf(s.repr, wl, wl.keptChannel, uv);
  Frame frame = shadingFrame(bsdf, ns, ngFacing);
  Vec3 woLocal = frame.toLocal(wo);
  if (!bsdf.isTwoSided() && woLocal.z < 0.0f) woLocal.z = -woLocal.z;
  return localRadianceWith(s, p, frame, woLocal, bsdf, material.ambient(s.repr, wl, uv), wl,
                           sampler, 0, corner, [](const auto&) { return true; });
}

}  // namespace prisme
