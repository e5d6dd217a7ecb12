#pragma once
// Whitted ray tracing (Whitted 1980, "An improved illumination model for shaded display";
// the lecture's recursive ray tracing): at every hit the local model with a shadow ray per
// light, plus every delta branch of the BSDF followed recursively, up to render.max_depth
// (counted as the path tracer counts it: a vertex at depth max_depth shows emission only).
// A smooth dielectric spawns both its reflection and its refraction, weighted by the exact
// Fresnel factors (not one chosen at random); under total internal reflection only the
// reflection exists. Diffuse and glossy lobes get the direct term only, never indirect
// light: that is what the path tracer adds.
//
// A branch tree is walked with an explicit stack and one accumulator, so that a dispersive
// hit (one wavelength must continue) can apply the representation's terminateSecondary to
// everything at once: the radiance gathered so far and every pending branch keep the same
// single channel, scaled as the path tracer scales its throughput, which keeps the image
// unbiased.
#include <vector>

#include "core/sampler.h"
#include "integrators/local_model.h"
#include "integrators/path_stats.h"
#include "integrators/shadow_ray.h"

namespace prisme {

template <class R>
class WhittedIntegrator {
 public:
  using Spectrum = typename R::Spectrum;
  using Wl = Wavelengths<R::kCapacity>;
  static constexpr int N = R::kCapacity;

  explicit WhittedIntegrator(const PreparedScene<R>& scene) : s_(scene) {}

  // Branches at the same depth share their sample dimensions: each branch's estimate is
  // unbiased, and the sum of correlated unbiased estimates is too.
  Spectrum radiance(Ray cameraRay, Wl& wl, const Sampler& sampler, PathStats& stats) const {
    const R& repr = s_.repr;
    const EmbreeScene& embree = s_.geometry.embree;
    struct Branch {
      Ray ray;
      Spectrum beta;
      int depth;
    };
    std::vector<Branch> pending;
    pending.push_back({cameraRay, Spectrum(1.0f), 0});
    ++stats.cameraRays;
    Spectrum L(0.0f);
    while (!pending.empty()) {
      Branch b = pending.back();
      pending.pop_back();
      Hit hit;
      if (!embree.intersect(b.ray, hit)) {
        if (s_.environment >= 0) {
          const Light<R>& env = s_.lights[s_.environment];
          L += b.beta * env.environmentRadiance(env.spectrum(repr, wl), b.ray.direction, wl);
        }
        continue;
      }
      int materialIndex = s_.shapeMaterial[hit.shapeId];
      bool tangents = materialIndex >= 0 && s_.materials[materialIndex].needsTangents();
      SurfaceInteraction si = embree.interaction(b.ray, hit, tangents);
      s_.addUvDifferentials(si, materialIndex);
      Vec3 wo = -b.ray.direction;
      if (int lightIndex = s_.shapeLight[si.shapeId]; lightIndex >= 0) {
        const Light<R>& light = s_.lights[lightIndex];
        if (light.emitsTowards(si.ng, b.ray.direction)) L += b.beta * light.spectrum(repr, wl);
      }
      if (materialIndex < 0 || b.depth >= s_.desc.render.maxDepth) continue;
      const Material<R>& material = s_.materials[materialIndex];
      if (material.dispersive() && wl.keptChannel < 0)
        keepOneWavelength(wl,
                          sampler.get1D(sample_dim::bounce(b.depth, sample_dim::Use::Dispersion)),
                          b.beta, L, pending);

      auto bsdf = material.bsdf(repr, wl, wl.keptChannel, si.uvFootprint());
      Vec3 ng = si.ngFacing(wo);
      Frame frame = shadingFrame(bsdf, si.ns, ng, material.anisotropic() ? &si.dpdu : nullptr);
      Vec3 woLocal = frame.toLocal(wo);
      // A light is seen when it is on the viewer's side of the true surface and the shadow
      // ray reaches it.
      auto visible = [&](const LightSample<N>& ls) {
        return glm::dot(ls.wi, ng) > 0.0f && unoccluded(embree, si.p, ng, si.pError, ls, stats);
      };
      Spectrum local = localRadianceWith(s_, si.p, frame, woLocal, bsdf,
                                         material.ambient(repr, wl, si.uvFootprint()), wl, sampler,
                                         b.depth, 0, visible);
      L += b.beta * local;

      DeltaLobe<N> lobes[Bsdf<N>::kMaxDeltaLobes];
      int count = bsdf.deltaLobes(woLocal, lobes);
      for (int i = 0; i < count; ++i) {
        Vec3 wi = frame.toWorld(lobes[i].wi);
        // Reflection stays on the viewer's side of the true surface, refraction crosses it.
        if ((glm::dot(wi, ng) > 0.0f) == lobes[i].isTransmission()) continue;
        Spectrum beta = b.beta * lobes[i].weight;
        if (beta.isZero()) continue;
        pending.push_back({Ray{offsetRayOrigin(si.p, ng, wi, si.pError), wi}, beta, b.depth + 1});
        ++stats.extensionRays;
      }
    }
    return L;
  }

 private:
  // Dispersion: the representation keeps one wavelength (channel); the others are zeroed
  // and the kept one scaled in the current branch, the gathered radiance and every pending
  // branch alike.
  template <class Branches>
  void keepOneWavelength(Wl& wl, float u, Spectrum& beta, Spectrum& L, Branches& pending) const {
    float scale = s_.repr.terminateSecondary(wl, u);
    auto keep = [&](Spectrum& s) {
      for (int c = 0; c < N; ++c) s[c] = c == wl.keptChannel ? s[c] * scale : 0.0f;
    };
    keep(beta);
    keep(L);
    for (auto& p : pending) keep(p.beta);
  }

  const PreparedScene<R>& s_;
};

}  // namespace prisme
