#pragma once
// Ray counts of a render, by kind, so that throughput figures count what was traced, and
// the samples dropped as non-finite. Every integrator fills them in.
#include <cstdint>

namespace prisme {

struct PathStats {
  uint64_t cameraRays = 0, extensionRays = 0, shadowRays = 0;
  uint64_t nonFiniteSamples = 0;  // samples dropped because they were NaN or Inf
  uint64_t rays() const { return cameraRays + extensionRays + shadowRays; }
  void add(const PathStats& o) {
    cameraRays += o.cameraRays;
    extensionRays += o.extensionRays;
    shadowRays += o.shadowRays;
    nonFiniteSamples += o.nonFiniteSamples;
  }
};

}  // namespace prisme
