#pragma once
// Rendering a scene in a named representation: the non-template entry point. The
// representation is resolved in representation_dispatch.h, the only place that names them.
#include <optional>
#include <string>
#include <vector>

#include "image/film.h"
#include "integrators/path_tracer.h"
#include "scene/scene_description.h"

namespace prisme {

struct RenderOptions {
  std::string representation;     // empty: the scene's own
  std::string integrator;         // empty: the scene's own (integrator_registry.h)
  std::optional<int> spp;         // overrides the scene
  std::optional<uint64_t> seed;   // overrides the scene
  int threads = 0;                // 0: all cores
  bool progress = false;          // progress bar with ETA on stderr
  bool spectralChannels = false;  // full:STEP: keep per-bin radiance for the EXR
  bool reradiatedLayer = false;   // keep the part of each pixel that fluorescence added
};

struct RenderResult {
  Film film{1, 1};
  std::string representation;      // canonical name, e.g. "full:5"
  std::string integrator;          // "path", "local", "whitted"
  std::vector<float> wavelengths;  // of the spectral channels (full) or of the channels
  PathStats stats;
  int spp = 0;
  uint64_t seed = 0;
  double seconds = 0.0;  // wall time of the render loop (not of scene loading)
  // Effects the scene has that this representation or integrator cannot simulate, and why
  // ("" if none; several are separated by "; ").
  std::string droppedEffects;
  MeshReport meshReport;
};

struct SceneGeometry;
RenderResult render(const SceneDescription& scene, const SceneGeometry& geometry,
                    const RenderOptions& options);
RenderResult render(const SceneDescription& scene, const RenderOptions& options);

}  // namespace prisme
