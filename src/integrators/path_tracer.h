#pragma once
// Unidirectional path tracing with next-event estimation and multiple importance sampling
// (power heuristic) between light sampling and BSDF sampling, Russian roulette and a
// maximum depth (Veach 1997; pbrt-v4's PathIntegrator follows the same structure).
// One path per call, for one set of wavelengths; the image loop lives in render_loop.h.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>

#include <vector>
#include "core/frame.h"
#include "core/sampler.h"
#include "geometry/ray_offset.h"

#include "integrators/path_stats.h"
#include "integrators/prepared_scene.h"
#include "integrators/shadow_ray.h"

namespace prisme {

inline float powerHeuristic(float a, float b) {
  float a2 = a * a, b2 = b * b;
  if (std::isinf(a2)) return 1.0f;
  return a2 + b2 > 0.0f ? a2 / (a2 + b2) : 0.0f;
}

template <class R>
class PathTracer {
 public:
  using Spectrum = typename R::Spectrum;
  using Wl = Wavelengths<R::kCapacity>;

  explicit PathTracer(const PreparedScene<R>& scene) : s_(scene) {}

  // `wl` may change: a dispersive refraction keeps one wavelength (terminateSecondary),
  // and the caller converts the result to XYZ with the updated wavelengths.
  // `reradiated`, when given, receives the part of the result that went through a change
  // of wavelength at a fluorescent vertex (the EXR's reradiated layer).
  // `cameraHit`, when given, is the camera ray's closest hit already found (the render loop
  // traces camera rays in packets; an empty optional is a miss).
  Spectrum radiance(Ray ray, Wl& wl, const Sampler& sampler, PathStats& stats,
                    Spectrum* reradiated = nullptr,
                    const std::optional<Hit>* cameraHit = nullptr) const {
    const R& repr = s_.repr;
    const EmbreeScene& embree = s_.geometry.embree;
    EmissionCache emission(s_, wl);
    Spectrum L(0.0f), beta(1.0f);
    // Fluorescent vertices split the path: what arrives there (indexed by excitation
    // wavelength) is turned into what leaves (by emission wavelength) by the matrix, which
    // mixes channels, so it is applied to the incident radiance once the path has ended:
    // L = L0 + beta0 (M1 (L1 + beta1 (M2 (...)))). Empty unless the scene fluoresces.
    struct FluorescentVertex {
      Spectrum L, beta;
      const BandedReradiation<R::kCapacity>* matrix;
    };
    std::vector<FluorescentVertex> fluorescent;
    float prefix = 1.0f;  // throughput bound before the last fluorescent vertex, for roulette
    // Hero: L of each channel when it first changed wavelength (what it gathers from then on
    // is reradiated light), and which channels have.
    Spectrum beforeShift(0.0f);
    std::array<bool, R::kCapacity> shifted{};
    bool specularBounce = true;  // the camera ray counts as specular: no MIS on direct hits
    float prevPdf = 0.0f, etaScale = 1.0f;
    Vec3 prevP(0.0f);
    ++stats.cameraRays;
    for (int depth = 0;; ++depth) {
      // A NaN direction from a sampling routine: EmbreeScene refuses to trace it, and the
      // sample is returned non-finite so that the render loop drops and counts it.
      if (!isFinite(ray.origin) || !isFinite(ray.direction))
        return Spectrum(std::numeric_limits<float>::quiet_NaN());
      Hit hit;
      const bool found =
          depth == 0 && cameraHit ? cameraHit->has_value() : embree.intersect(ray, hit);
      if (found && depth == 0 && cameraHit) hit = **cameraHit;
      if (!found) {
        if (s_.environment >= 0) {
          const Light<R>& env = s_.lights[s_.environment];
          float w = 1.0f;
          if (!specularBounce) {
            float lightPdf = s_.lightPmf[s_.environment] * env.environmentPdf(ray.direction);
            w = powerHeuristic(prevPdf, lightPdf);
          }
          L += beta * env.environmentRadiance(emission(s_.environment), ray.direction, wl) * w;
        }
        break;
      }
      int hitMaterial = s_.shapeMaterial[hit.shapeId];
      using sample_dim::Use;
      const auto dim = [depth](Use use, int i = 0) { return sample_dim::bounce(depth, use, i); };
      // The direction's numbers are drawn before the hit is worked out, once it is known that
      // the path scatters here: their hashes depend on nothing else, and the processor runs
      // them while it waits for the hit's vertices.
      const bool scatters = hitMaterial >= 0 && depth < s_.desc.render.maxDepth;
      const Vec2 uDirection = scatters ? sampler.get2D(dim(Use::Direction)) : Vec2(0.5f);
      // Tangents (uv, dpdu) only for anisotropic or textured materials: the others shade with
      // Frame(ns) and read no uv.
      bool tangents = hitMaterial >= 0 && s_.materials[hitMaterial].needsTangents();
      SurfaceInteraction si = embree.interaction(ray, hit, tangents);
      s_.addUvDifferentials(si, hitMaterial);
      Vec3 wo = -ray.direction;
      int lightIndex = s_.shapeLight[si.shapeId];
      if (lightIndex >= 0) {
        const Light<R>& light = s_.lights[lightIndex];
        if (light.emitsTowards(si.ng, ray.direction)) {
          decltype(auto) le = emission(lightIndex);
          float w = 1.0f;
          if (!specularBounce) {
            float lightPdf = s_.lightPmf[lightIndex] * light.pdfArea(prevP, si.p, si.ng);
            w = powerHeuristic(prevPdf, lightPdf);
          }
          L += beta * le * w;
        }
      }
      if (!scatters) break;
      const Material<R>& material = s_.materials[hitMaterial].pick(
          [&] { return sampler.get1D(dim(Use::MixLeaf)); }, si.uvFootprint());
      if (material.dispersive() && wl.keptChannel < 0) {
        // Each wavelength refracts its own way: continue with one of them (unbiased).
        float scale = repr.terminateSecondary(wl, sampler.get1D(dim(Use::Dispersion)));
        for (int c = 0; c < R::kCapacity; ++c)
          beta[c] = c == wl.keptChannel ? beta[c] * scale : 0.0f;
      }
      if constexpr (!R::kFixedWavelengths) {
        if (const ReradiationSampler* rerad = material.heroReradiation()) {
          // Each channel continues at the excitation wavelength it draws; what the lights
          // emit is looked up there from now on.
          for (int c = 0; c < wl.count; ++c) {
            if (beta[c] == 0.0f) continue;
            Vec2 u = sampler.get2D(dim(Use::Excitation, c));
            ReradiationSample rs = rerad->sample(wl.nm[c], u.x, u.y);
            beta[c] *= rs.weight;
            if (rs.nm != wl.nm[c] && !shifted[c]) {
              shifted[c] = true;
              beforeShift[c] = L[c];
            }
            wl.nm[c] = rs.nm;
          }
          emission.invalidate();
        }
      }
      if (const auto* rerad = material.reradiation()) {
        fluorescent.push_back({L, beta, rerad});
        prefix *= beta.maxValue() * rerad->maxColumnSum();
        L = Spectrum(0.0f);
        beta = Spectrum(1.0f);
      }
      auto bsdf = material.bsdf(repr, wl, wl.keptChannel, si.uvFootprint());
      // Light sampling's numbers, drawn as soon as it is known they are used (for the same
      // reason as the direction's).
      const bool samplesLight = bsdf.hasNonDeltaLobes() && !s_.lights.empty();
      const Vec2 uLight = samplesLight ? sampler.get2D(dim(Use::LightPosition)) : Vec2(0.5f);
      // One-sided models see the side the viewer is on: the shading frame is turned towards
      // it. Transmissive ones (glass) need to know inside from outside: the frame follows
      // the geometric normal. A shading normal that puts the viewer or the light below the
      // shading horizon while above the geometric one gives black, never a leak.
      Vec3 ng = si.ngFacing(wo);
      Vec3 ns = bsdf.isTwoSided() ? si.ns : (glm::dot(si.ns, ng) < 0.0f ? -si.ns : si.ns);
      Frame frame = material.anisotropic() ? Frame(ns, si.dpdu) : Frame(ns);
      Vec3 woLocal = frame.toLocal(wo);

      // The continuation is sampled, and its ray and roulette number made, before the light
      // is: none of it depends on the light sample, and the vertex's work is a few long
      // chains of dependent operations (the cosine warp alone is a division, a polynomial and
      // a square root in a row), so the processor overlaps these with the light's and the
      // shadow ray's. The values are the same as in any other order.
      auto bs = bsdf.sample(woLocal, bsdf.readsLobeNumber() ? sampler.get1D(dim(Use::Lobe)) : 0.5f,
                            uDirection);
      const Vec3 wi = bs ? frame.toWorld(bs->wi) : Vec3(0.0f);
      // The sampled side must agree with the geometry: reflection stays on the viewer's
      // side of the true surface, transmission crosses it.
      const bool continues = bs && (glm::dot(wi, ng) > 0.0f) != bs->isTransmission();
      const bool roulette = continues && depth + 1 >= s_.desc.render.rouletteDepth;
      const float uRoulette = roulette ? sampler.get1D(dim(Use::Roulette)) : 1.0f;
      const Ray next = continues ? Ray{offsetRayOrigin(si.p, ng, wi, si.pError), wi} : Ray{};
      if (samplesLight) {
        float pmf = 0.0f;
        // Numbers only for choices there are (each dimension is addressed on its own, so
        // skipping one changes no other).
        int picked =
            s_.pickLight(s_.lights.size() > 1 ? sampler.get1D(dim(Use::LightChoice)) : 0.5f, pmf);
        const Light<R>& light = s_.lights[picked];
        auto ls = light.sample(
            emission(picked), si.p, uLight,
            light.usesComponent() ? sampler.get1D(dim(Use::LightComponent)) : 0.5f, wl);
        // Reflection needs wi on the viewer's geometric side, else it is a leak.
        if (ls && lightSideAgrees(bsdf, glm::dot(ls->wi, ng) > 0.0f, frame.toLocal(ls->wi).z,
                                  woLocal.z)) {
          Vec3 wiLocal = frame.toLocal(ls->wi);
          Spectrum f = bsdf.evalCos(woLocal, wiLocal);
          if (!f.isZero() && unoccluded(s_.geometry.embree, si.p, ng, si.pError, *ls, stats)) {
            float w = ls->delta ? 1.0f : powerHeuristic(pmf * ls->pdf, bsdf.pdf(woLocal, wiLocal));
            L.addProduct(beta, f, ls->radiance, w / (pmf * ls->pdf));
          }
        }
      }

      if (!continues) break;
      beta *= bs->weight;
      specularBounce = bs->isDelta();
      prevPdf = bs->pdf;
      prevP = si.p;
      // Radiance is scaled by 1/η² through glass and back by η² on leaving: roulette
      // decides on the throughput without that factor (pbrt-v4's etaScale).
      etaScale *= sqr(bs->eta);
      // Only a path whose throughput bound fell below 1 may end, with probability 1 - bound
      // (pbrt-v4's rule): the survivors' weight then never exceeds 1. A floor on the
      // termination probability would end bright paths too and let each survivor's weight
      // grow by 1/(1 - q) per bounce; above albedo sqrt(1 - q) the variance is infinite
      // (fireflies and far too dark images in a white furnace).
      const float bound = beta.maxValue() * prefix * etaScale;
      if (roulette && bound < 1.0f) {
        const float q = 1.0f - bound;
        if (uRoulette < q) break;
        beta /= bound;
      }
      ray = next;
      ++stats.extensionRays;
    }
    if (reradiated) {
      if constexpr (R::kFixedWavelengths) {
        // Split L = P + Q into light that kept its wavelength (P) and reradiated light (Q):
        // through M = D + O, P' = L_v + β D P and Q' = β (M (P + Q) - D P).
        Spectrum q(0.0f);
        for (auto v = fluorescent.rbegin(); v != fluorescent.rend(); ++v) {
          Spectrum kept = v->matrix->applyDiagonal(L);
          Spectrum all = v->matrix->apply(L + q);
          q = v->beta * (all - kept);
          L = v->L + v->beta * kept;
        }
        *reradiated = q;
        return L + q;
      } else {
        for (int c = 0; c < R::kCapacity; ++c)
          (*reradiated)[c] = shifted[c] ? L[c] - beforeShift[c] : 0.0f;
      }
    }
    for (auto v = fluorescent.rbegin(); v != fluorescent.rend(); ++v) {
      L = v->L + v->beta * v->matrix->apply(L);
    }
    return L;
  }

 private:
  // Whether a light direction may be evaluated: on the viewer's geometric side for a
  // one-sided BSDF; for a transmissive one (rough glass, lit through the surface too) on
  // whichever geometric side its shading-frame side says, reflection or transmission, as for
  // its sampled directions.
  template <class B>
  static bool lightSideAgrees(const B& bsdf, bool viewerSide, float wiZ, float woZ) {
    return bsdf.isTwoSided() ? viewerSide == (wiZ * woZ > 0.0f) : viewerSide;
  }

  // Light spectra at the path's wavelengths. Fixed representations hand out the values
  // cached in the scene; hero evaluates each light at most once per path, since a path's
  // wavelengths do not change (a terminated path keeps the same values).
  class EmissionCache {
   public:
    EmissionCache(const PreparedScene<R>& s, const Wl& wl) : s_(s), wl_(wl) {}
    // The path's wavelengths changed (fluorescence): cached light spectra are stale.
    void invalidate() { filled_ = 0; }
    decltype(auto) operator()(int light) {
      if constexpr (R::kFixedWavelengths) {
        return s_.lights[light].spectrum(s_.repr, wl_);
      } else {
        if (light >= kSlots)
          return static_cast<const Spectrum&>(scratch_ = s_.lights[light].spectrum(s_.repr, wl_));
        if (!(filled_ & (1u << light))) {
          slots_[light] = s_.lights[light].spectrum(s_.repr, wl_);
          filled_ |= 1u << light;
        }
        return static_cast<const Spectrum&>(slots_[light]);
      }
    }

   private:
    static constexpr int kSlots = 8;
    const PreparedScene<R>& s_;
    const Wl& wl_;
    std::array<Spectrum, R::kFixedWavelengths ? 1 : kSlots> slots_;
    Spectrum scratch_;
    uint32_t filled_ = 0;
  };

  const PreparedScene<R>& s_;
};

}  // namespace prisme
