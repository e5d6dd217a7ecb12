#pragma once
// The image loop: tiles in parallel (oneTBB), every sample's numbers drawn from a Sampler
// keyed by (seed, pixel, sample) (core/sampler.h), so an image is bit-identical whatever the
// thread count or scheduling.
#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <tuple>

#include "core/error.h"
#include "image/film_sums.h"
#include "image/filter_sampler.h"
#include "integrators/integrator_registry.h"
#include "integrators/local_integrator.h"
#include "integrators/path_tracer.h"
#include "integrators/progress.h"
#include "integrators/render.h"
#include "integrators/whitted_integrator.h"
#include "scene/camera.h"
#include "scene/scene_effects.h"

namespace prisme {

// Whether the tracer takes the camera ray's first hit from the caller (PathTracer does).
template <class Tracer, class Spectrum, class Wl>
constexpr bool takesFirstHit = requires(const Tracer& t, const Ray& r, Wl& w, const Sampler& s,
                                        PathStats& st, Spectrum* rr, const std::optional<Hit>* h) {
  t.radiance(r, w, s, st, rr, h);
};

// One camera path through `tracer`; with `reradiated`, also the part of it that changed
// wavelength at a fluorescent vertex (zero for tracers that do not simulate fluorescence).
// `firstHit`: the camera ray's closest hit, for tracers that take it (else null).
template <class Tracer, class Spectrum, class Wl>
Spectrum traceCameraPath(const Tracer& tracer, const Ray& ray, Wl& wl, const Sampler& sampler,
                         PathStats& stats, Spectrum* reradiated,
                         const std::optional<Hit>* firstHit = nullptr) {
  if constexpr (takesFirstHit<Tracer, Spectrum, Wl>) {
    return tracer.radiance(ray, wl, sampler, stats, reradiated, firstHit);
  } else if constexpr (requires { tracer.radiance(ray, wl, sampler, stats, reradiated); }) {
    return tracer.radiance(ray, wl, sampler, stats, reradiated);
  } else {
    if (reradiated) *reradiated = Spectrum(0.0f);
    return tracer.radiance(ray, wl, sampler, stats);
  }
}

// A tracer (any integrator of integrators/integrator_registry.h: the same radiance() call)
// follows one camera ray and what it spawns, for one set of wavelengths; this loop owns the
// image.
//
// The samples are drawn in passes over the whole image (samples [begin, end) of every
// pixel), so a render stopped between passes has the same number of samples in every
// pixel; one stopped inside a pass drops that pass. Each pixel adds its samples onto its
// double sums in sample order whatever the pass boundaries are, and sample s always uses
// the Sampler keyed by (seed, pixel, s), so a render continued from stored sums is
// bit-identical to one that was never interrupted. Passes grow until one takes about a
// second, which bounds the work an interruption throws away.
template <class R, class Tracer>
RenderResult renderImage(const R& repr, const SceneDescription& scene,
                         const SceneGeometry& geometry, const RenderOptions& options,
                         const Tracer& tracer, std::chrono::steady_clock::time_point start) {
  using Clock = std::chrono::steady_clock;
  Camera camera(scene.camera);
  const FilterSampler filter(scene.camera.filter);
  const int width = camera.width(), height = camera.height();
  const int spp = options.spp.value_or(scene.render.spp);
  const uint64_t seed = options.seed.value_or(scene.render.seed);
  const SamplerKind samplerKind = options.sampler.value_or(scene.render.sampler);
  const bool keepSpectral =
      options.spectralChannels && R::kFixedWavelengths && repr.channelCount() > 4;
  const int channels = keepSpectral ? repr.channelCount() : 0;

  RenderResult result;
  result.representation = repr.name();
  result.sppTarget = spp;
  result.shard = options.shard;
  const RenderShard shard = options.shard.value_or(RenderShard{});
  std::tie(result.sppFirst, result.sppEnd) = shard.sampleRange(spp);
  const int sppEnd = result.sppEnd;
  result.seed = seed;
  result.sampler = samplerKind;
  result.meshReport = geometry.meshReport;
  const Wavelengths<R::kCapacity> fixedWl = repr.sampleWavelengths(0.5f);
  for (int i = 0; i < repr.channelCount(); ++i) result.wavelengths.push_back(fixedWl.nm[i]);

  const bool keepReradiated = options.reradiatedLayer;
  FilmSums acc = options.resume ? *options.resume : FilmSums(width, height, channels);
  if (!options.resume) acc.sppFirst = acc.sppDone = result.sppFirst;
  if (options.resume && options.shard) throw Error("a shard cannot continue stored sums");
  if (keepReradiated && acc.reradiated.empty()) {
    if (acc.sppDone > 0) throw Error("cannot resume: the stored sums have no reradiated layer");
    acc.reradiated.assign(acc.xyz.size(), Vec3d(0.0));
  }
  if (acc.width != width || acc.height != height || acc.spectralChannels != channels)
    throw Error("cannot resume: the stored sums are " + std::to_string(acc.width) + "x" +
                std::to_string(acc.height) + " with " + std::to_string(acc.spectralChannels) +
                " spectral channels, this render is " + std::to_string(width) + "x" +
                std::to_string(height) + " with " + std::to_string(channels));
  result.stats.nonFiniteSamples = acc.nonFiniteSamples;
  const auto cancelled = [&] { return options.cancel && options.cancel->load() != 0; };
  const auto snapshot = [&] {
    result.spp = acc.sppDone;
    result.sums = acc;
    result.film = acc.film();
    result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  };

  constexpr int kTile = kRenderTile;
  constexpr int kPacket = EmbreeScene::kPacket;
  using Wl = Wavelengths<R::kCapacity>;
  constexpr bool kTakesFirstHit = takesFirstHit<Tracer, typename R::Spectrum, Wl>;
  const int tilesX = (width + kTile - 1) / kTile, tilesY = (height + kTile - 1) / kTile;
  size_t ownTiles = 0;
  for (int t = 0; t < tilesX * tilesY; ++t) ownTiles += shard.ownsTile(t) ? 1 : 0;
  Progress progress(ownTiles * static_cast<size_t>(std::max(0, sppEnd - acc.sppDone)),
                    options.progress);
  std::mutex statsMutex;
  FilmSums before;  // the sums at the start of the pass, restored if the pass is dropped
  int passSpp = 1;
  Clock::time_point lastCheckpoint = Clock::now();
  while (acc.sppDone < sppEnd && !cancelled()) {
    const int begin = acc.sppDone, end = std::min(sppEnd, begin + passSpp);
    if (options.cancel) before = acc;
    PathStats pass;
    std::atomic<bool> dropped{false};
    const Clock::time_point passStart = Clock::now();
    tbb::parallel_for(
        tbb::blocked_range2d<int>(0, tilesY, 1, 0, tilesX, 1),
        [&](const tbb::blocked_range2d<int>& tiles) {
          PathStats local;
          for (int ty = tiles.rows().begin(); ty < tiles.rows().end(); ++ty)
            for (int tx = tiles.cols().begin(); tx < tiles.cols().end(); ++tx) {
              if (!shard.ownsTile(ty * tilesX + tx)) continue;
              if (cancelled()) {
                dropped = true;
                continue;
              }
              const int xEnd = std::min(width, (tx + 1) * kTile);
              for (int y = ty * kTile; y < std::min(height, (ty + 1) * kTile); ++y)
                for (int x0 = tx * kTile; x0 < xEnd; x0 += kPacket) {
                  const int lanes = std::min(kPacket, xEnd - x0);
                  for (int s = begin; s < end; ++s) {
                    // Sample s of up to kPacket neighbouring pixels of a row: their camera
                    // rays are coherent, so the tracers that take a first hit get them from
                    // one packet query. Which rays share a packet depends only on the pixel
                    // and the sample, never on passes or threads: images stay bit-identical.
                    std::array<Wl, kPacket> wl;
                    std::array<FilterSample, kPacket> film;
                    std::array<Ray, kPacket> rays;
                    for (int i = 0; i < lanes; ++i) {
                      const uint64_t pixel = static_cast<uint64_t>(y) * width + (x0 + i);
                      const Sampler sampler(samplerKind, seed, pixel, static_cast<uint32_t>(s));
                      wl[i] = repr.sampleWavelengths(sampler.get1D(sample_dim::kWavelength));
                      film[i] = filter.sample(sampler.get2D(sample_dim::kFilm));
                      rays[i] = camera.generateRay(
                          x0 + i + film[i].p.x, y + film[i].p.y,
                          camera.hasLens() ? sampler.get2D(sample_dim::kLens) : Vec2(0.5f));
                    }
                    std::array<std::optional<Hit>, kPacket> firstHits;
                    if constexpr (kTakesFirstHit) {
                      std::array<Hit, kPacket> hits;
                      std::array<bool, kPacket> found{};
                      geometry.embree.intersectPacket(rays.data(), lanes, hits.data(),
                                                      found.data());
                      geometry.embree.prefetchInteractions(hits.data(), found.data(), lanes);
                      for (int i = 0; i < lanes; ++i)
                        if (found[i]) firstHits[i] = hits[i];
                    }
                    for (int i = 0; i < lanes; ++i) {
                      const uint64_t pixel = static_cast<uint64_t>(y) * width + (x0 + i);
                      const Sampler sampler(samplerKind, seed, pixel, static_cast<uint32_t>(s));
                      typename R::Spectrum reradiated(0.0f);
                      auto L = traceCameraPath(tracer, rays[i], wl[i], sampler, local,
                                               keepReradiated ? &reradiated : nullptr,
                                               kTakesFirstHit ? &firstHits[i] : nullptr);
                      if (!L.allFinite()) {
                        ++local.nonFiniteSamples;
                        continue;
                      }
                      // Finite channels can still sum past float's range in a
                      // representation's conversion (radiance near 1e38): such a sample is
                      // dropped and counted like a non-finite one, never written.
                      const Vec3d xyz = repr.toXyz(L, wl[i]);
                      const Vec3d xyzReradiated =
                          keepReradiated ? repr.toXyz(reradiated, wl[i]) : Vec3d(0.0);
                      if (!isFinite(xyz) || !isFinite(xyzReradiated)) {
                        ++local.nonFiniteSamples;
                        continue;
                      }
                      ++acc.kept[pixel];
                      // The filter's weight f / pdf: exactly 1 for the box and the Gaussian.
                      const double w = film[i].weight;
                      acc.xyz[pixel] += w * xyz;
                      if (keepReradiated) acc.reradiated[pixel] += w * xyzReradiated;
                      for (int c = 0; c < channels; ++c)
                        acc.spectral[pixel * channels + c] += w * L[c];
                    }
                  }
                }
              progress.tick(static_cast<size_t>(end - begin));
            }
          std::lock_guard<std::mutex> lock(statsMutex);
          pass.add(local);
        });
    if (dropped) {
      acc = std::move(before);
      break;
    }
    acc.sppDone = end;
    acc.nonFiniteSamples += pass.nonFiniteSamples;
    result.stats.add(pass);
    const double passSeconds = std::chrono::duration<double>(Clock::now() - passStart).count();
    passSpp = std::max(
        1, static_cast<int>(std::min(2.0 * passSpp, passSpp / std::max(passSeconds, 1e-3))));
    if (options.onCheckpoint && options.checkpointSeconds > 0.0 && acc.sppDone < spp &&
        std::chrono::duration<double>(Clock::now() - lastCheckpoint).count() >=
            options.checkpointSeconds) {
      snapshot();
      options.onCheckpoint(result);
      lastCheckpoint = Clock::now();
    }
  }
  progress.finish();
  snapshot();
  return result;
}

// The integrator options.integrator names, else the scene's.
inline std::string_view integratorName(const SceneDescription& scene,
                                       const RenderOptions& options) {
  return options.integrator.empty() ? std::string_view(scene.render.integrator)
                                    : std::string_view(options.integrator);
}

template <class R>
RenderResult renderWith(const R& repr, const SceneDescription& scene, const SceneGeometry& geometry,
                        const RenderOptions& options) {
  auto start = std::chrono::steady_clock::now();  // scene preparation counts as render time
  std::string_view integrator = integratorName(scene, options);
  if (!findIntegrator(integrator)) throw Error(unknownIntegratorMessage(integrator));
  const bool reradiation =
      (findIntegrator(integrator)->simulates & integrator_effects::kFluorescence) != 0;
  PreparedScene<R> prepared(repr, scene, geometry, reradiation);
  prepared.spp = options.spp.value_or(scene.render.spp);
  const double preparation =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RenderResult result = withIntegrator<R>(integrator, prepared, [&](const auto& tracer) {
    return renderImage(repr, scene, geometry, options, tracer, start);
  });
  result.preparationSeconds = preparation;
  result.integrator = std::string(integrator);
  std::vector<std::string> dropped;
  // Only where fluorescence would show: a material no light excites (an excitation band of
  // zero, a UV absorber under a lamp with no UV) loses nothing by its diagonal.
  const bool fluorescenceShows = analyseEffects(scene).needed.has(Effect::Fluorescence);
  for (const Material<R>& m : prepared.materials)
    if (fluorescenceShows && !m.droppedFluorescence().empty()) {
      dropped.push_back(
          "fluorescence (rendered as the diagonal reflectance: " + m.droppedFluorescence() + ")");
      break;
    }
  if (integrator == "path" && scene.ambient &&
      integrateProduct(*scene.ambient, ConstantCurve(1.0), kLambdaMin, kLambdaMax) > 0.0)
    dropped.push_back(
        "the scene's ambient term (the path integrator computes indirect light instead; "
        "ambient is for the local and whitted integrators)");
  for (const std::string& d : dropped)
    result.droppedEffects += (result.droppedEffects.empty() ? "" : "; ") + d;
  return result;
}

}  // namespace prisme
