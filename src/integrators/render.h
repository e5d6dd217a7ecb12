#pragma once
// Rendering a scene in a named representation: the non-template entry point. The
// representation is resolved in representation_dispatch.h, the only place that names them.
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "image/film.h"
#include "image/film_sums.h"
#include "integrators/path_tracer.h"
#include "integrators/render_shard.h"
#include "scene/scene_description.h"

namespace prisme {

struct RenderResult;

struct RenderOptions {
  std::string representation;          // empty: the scene's own
  std::string integrator;              // empty: the scene's own (integrator_registry.h)
  std::optional<int> spp;              // overrides the scene
  std::optional<uint64_t> seed;        // overrides the scene
  std::optional<SamplerKind> sampler;  // overrides the scene (core/sampler.h)
  int threads = 0;                     // 0: all cores
  bool progress = false;               // progress bar with ETA on stderr
  bool spectralChannels = false;       // full:STEP: keep per-bin radiance for the EXR
  bool reradiatedLayer = false;        // keep the part of each pixel that fluorescence added
  // Non-zero: stop at the next tile; the unfinished pass is dropped, so the result holds
  // the same number of samples in every pixel (RenderResult::spp < sppTarget).
  const std::atomic<int>* cancel = nullptr;
  // Continue from these sums (resume.sppDone samples per pixel, drawn with the same seed).
  const FilmSums* resume = nullptr;
  // > 0: onCheckpoint gets the render so far at the first pass boundary after each
  // interval of this many seconds.
  double checkpointSeconds = 0.0;
  std::function<void(const RenderResult&)> onCheckpoint;
  // Render only this part of the image or of the sample indices (integrators/render_shard.h).
  std::optional<RenderShard> shard;
};

struct RenderResult {
  Film film{1, 1};
  std::string representation;      // canonical name, e.g. "full:5"
  std::string integrator;          // "path", "local", "whitted"
  std::vector<float> wavelengths;  // of the spectral channels (full) or of the channels
  PathStats stats;
  int spp = 0;        // samples per pixel done
  int sppTarget = 0;  // samples per pixel asked for
  // Sample indices this render draws, [sppFirst, sppEnd): [0, sppTarget) unless it is a
  // sample-range shard. spp counts up from sppFirst to sppEnd.
  int sppFirst = 0, sppEnd = 0;
  std::optional<RenderShard> shard;
  FilmSums sums;  // what film was computed from, for resumable files
  uint64_t seed = 0;
  SamplerKind sampler = SamplerKind::Sobol;
  double seconds = 0.0;  // wall time of the render loop (not of scene loading)
  // The part of `seconds` spent preparing the scene for the representation (light and
  // material spectra, fluorescence tables) before the first sample: paid once per render.
  double preparationSeconds = 0.0;
  // Effects the scene has that this representation or integrator cannot simulate, and why
  // ("" if none; several are separated by "; ").
  std::string droppedEffects;
  MeshReport meshReport;
  bool complete() const { return spp == sppEnd; }
};

struct SceneGeometry;
RenderResult render(const SceneDescription& scene, const SceneGeometry& geometry,
                    const RenderOptions& options);
RenderResult render(const SceneDescription& scene, const RenderOptions& options);

}  // namespace prisme
