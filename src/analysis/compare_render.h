#pragma once
// The rendering half of `compare`: progressive chunked renders of one representation and
// the two-halved reference (see compare.h for the seed policy).
#include <functional>
#include <iosfwd>
#include <optional>
#include <vector>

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
  std::optional<double> timeBudget;  // or use this much render time (see driveSweep)
};

// The time a chunk of n spp takes, t = overhead + perSample * n, fitted by least squares
// on the chunks so far (one chunk, or a negative overhead: through the origin). Chunks include
// scene preparation, so small chunks are not proportionally cheaper.
class ChunkCostModel {
 public:
  void add(int spp, double seconds);
  double predict(int spp) const;
  // The largest n whose predicted time fits into `seconds` (0 if none).
  int sppWithin(double seconds) const;

 private:
  struct Chunk {
    int spp;
    double seconds;
  };
  std::vector<Chunk> chunks_;
};

enum class ChunkRole { First, Doubling, TopUp };

struct SweepLevel {
  int sppA = 0, sppB = 0;  // the halves: every chunk before the level, and the level's own
  double seconds = 0.0;    // cumulated render time
  bool last = false;
};

// The chunk schedule of a sweep. Chunks of 1, 1, 2, 4, ... spp (renderSweep spreads each
// doubling chunk over the two halves): after each doubling chunk a level with equal halves. With a
// spp target the sweep stops at that spp. With a time budget it doubles while the cost model
// predicts that the next doubling fits with kBudgetMargin to spare, then tops the last level up
// with chunks sized by the model (half of what is left while more than kBudgetLastChunk of the
// budget is, then all of it) until the budget is used (within kBudgetSlack) or no further sample
// fits; that last level's second half is the doubling chunk and the top-ups together, so
// its halves differ in size (error_split.h weights them). Every representation so ends
// within a few percent of the budget rather than anywhere between half of it and all of
// it. `render` renders a chunk and returns its seconds; `level` receives each level after
// its chunks.
inline constexpr double kBudgetSlack = 0.03;
inline constexpr double kBudgetLastChunk = 0.1;  // top-ups take half the rest above this
inline constexpr double kBudgetMargin = 1.25;    // a doubling must fit with this margin
void driveSweep(const SweepTarget& target,
                const std::function<double(int spp, int chunk, ChunkRole role)>& render,
                const std::function<void(const SweepLevel&)>& level);

// Renders chunks until the target is reached and scores every level against the reference.
ReprComparison renderSweep(const RenderContext& ctx, const std::string& representation,
                           SamplerKind sampler, const SweepTarget& target,
                           const SplitReference& reference, std::ostream& log);

// The power of two >= 2 nearest to n (in the log sense, ties upwards).
int powerOfTwoSpp(int n);

}  // namespace prisme::analysis
