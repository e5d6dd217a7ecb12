#pragma once
// The lecture's local illumination model as an integrator: one camera ray per sample and
// the local model (integrators/local_model.h) where it lands, with no shadows, reflections
// or colour bleeding. Emitters seen directly show their emission and rays that miss show
// the environment, as in every integrator. render.max_depth does not apply: nothing is
// traced beyond the first hit. Gouraud meshes are lit at their vertices and interpolated.
#include "core/sampler.h"
#include "integrators/local_model.h"
#include "integrators/path_stats.h"

namespace prisme {

template <class R>
class LocalIntegrator {
 public:
  using Spectrum = typename R::Spectrum;
  using Wl = Wavelengths<R::kCapacity>;

  explicit LocalIntegrator(const PreparedScene<R>& scene) : s_(scene) {}

  Spectrum radiance(Ray ray, Wl& wl, const Sampler& sampler, PathStats& stats) const {
    const EmbreeScene& embree = s_.geometry.embree;
    ++stats.cameraRays;
    Hit hit;
    if (!embree.intersect(ray, hit)) {
      if (s_.environment >= 0) {
        const Light<R>& env = s_.lights[s_.environment];
        return env.environmentRadiance(env.spectrum(s_.repr, wl), ray.direction, wl);
      }
      return Spectrum(0.0f);
    }
    int materialIndex = s_.shapeMaterial[hit.shapeId];
    bool tangents = materialIndex >= 0 && s_.materials[materialIndex].needsTangents();
    SurfaceInteraction si = embree.interaction(ray, hit, tangents);
    s_.addUvDifferentials(si, materialIndex);
    Vec3 wo = -ray.direction;
    Spectrum L(0.0f);
    if (int lightIndex = s_.shapeLight[si.shapeId]; lightIndex >= 0) {
      const Light<R>& light = s_.lights[lightIndex];
      if (light.emitsTowards(si.ng, ray.direction)) L += light.spectrum(s_.repr, wl);
    }
    if (materialIndex < 0) return L;
    const Material<R>& material = s_.materials[materialIndex];
    if (si.vertices) {
      // Gouraud: the model at the triangle's corners, each with its own normal and its own
      // direction to the eye, interpolated per channel with the hit's barycentrics.
      const TriangleVertices& v = *si.vertices;
      const Vec3 ng = si.ngFacing(wo);
      for (int k = 0; k < 3; ++k) {
        Vec3 toEye = ray.origin - v.p[k];
        float d = glm::length(toEye);
        Vec3 woVertex = d > 0.0f ? toEye / d : wo;
        L += localRadianceAt(s_, v.p[k], v.n[k], ng, woVertex, material, wl, sampler, k + 1,
                             si.uvFootprint()) *
             si.barycentric[k];
      }
      return L;
    }
    auto bsdf = material.bsdf(s_.repr, wl, wl.keptChannel, si.uvFootprint());
    Vec3 ng = si.ngFacing(wo);
    Frame frame = shadingFrame(bsdf, si.ns, ng, material.anisotropic() ? &si.dpdu : nullptr);
    // No object hides a light, but a surface does not light itself from behind: the light
    // must be on the viewer's side of the true surface, as for the path tracer.
    auto sameSide = [&](const LightSample<R::kCapacity>& ls) { return glm::dot(ls.wi, ng) > 0.0f; };
    L += localRadianceWith(s_, si.p, frame, frame.toLocal(wo), bsdf,
                           material.ambient(s_.repr, wl, si.uvFootprint()), wl, sampler, 0, 0,
                           sameSide);
    return L;
  }

 private:
  const PreparedScene<R>& s_;
};

}  // namespace prisme
