#pragma once
// The rendering half of `compare`: progressive chunked renders of one representation and
// the two-halved reference (see compare.h for the seed policy).
#include <iosfwd>
#include <optional>

#include "analysis/compare.h"
#include "analysis/reference_cache.h"
#include "integrators/scene_geometry.h"

namespace prisme::analysis {

// Seeds of the reference start this far from the representations' so no chunk of a
// representation ever shares random numbers with the reference.
inline constexpr uint64_t kReferenceSeedOffset = 1000003;

struct RenderContext {
  const SceneDescription& scene;
  const SceneGeometry& geometry;
  uint64_t seed = 0;
  int threads = 0;
};

// Two independent renders of spp/2 samples each.
CachedReference renderReference(const RenderContext& ctx, const std::string& representation,
                                int spp);

struct SweepTarget {
  std::optional<int> spp;            // stop at this spp (a power of two >= 2)
  std::optional<double> timeBudget;  // or when the next chunk would exceed this time
};

// Renders chunks until the target is reached and scores every level against the reference.
ReprComparison renderSweep(const RenderContext& ctx, const std::string& representation,
                           const SweepTarget& target, const XyzImage& reference,
                           double referenceNoiseRms, const Vec3d& whiteXyz, std::ostream& log);

// The power of two >= 2 nearest to n (in the log sense, ties upwards).
int powerOfTwoSpp(int n);

}  // namespace prisme::analysis
