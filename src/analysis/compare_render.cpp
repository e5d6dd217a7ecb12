#include "analysis/compare_render.h"

#include <cmath>
#include <ostream>

#include "integrators/render.h"

namespace prisme::analysis {
namespace {

struct Chunk {
  XyzImage image;
  RenderResult meta;  // film emptied; for the name, wavelengths and time
};

Chunk renderChunk(const RenderContext& ctx, const std::string& representation, int spp,
                  uint64_t seed) {
  RenderOptions ro;
  ro.representation = representation;
  ro.spp = spp;
  ro.seed = seed;
  ro.threads = ctx.threads;
  RenderResult r = render(ctx.scene, ctx.geometry, ro);
  Chunk c{fromFilm(r.film), std::move(r)};
  c.meta.film = Film(1, 1);
  return c;
}

constexpr int kMaxSweepSpp = 1 << 16;

}  // namespace

int powerOfTwoSpp(int n) {
  if (n <= 2) return 2;
  int lo = 1 << static_cast<int>(std::floor(std::log2(n)));
  return (n * n >= 2 * lo * lo) ? 2 * lo : lo;  // n >= lo * sqrt(2): the upper one is nearer
}

CachedReference renderReference(const RenderContext& ctx, const std::string& representation,
                                int spp) {
  int half = std::max(1, spp / 2);
  Chunk a = renderChunk(ctx, representation, half, ctx.seed + kReferenceSeedOffset);
  Chunk b = renderChunk(ctx, representation, half, ctx.seed + kReferenceSeedOffset + 1);
  CachedReference ref{{std::move(a.image), std::move(b.image)}, a.meta.seconds + b.meta.seconds};
  roundToFloat(ref.halves.a);
  roundToFloat(ref.halves.b);
  return ref;
}

ReprComparison renderSweep(const RenderContext& ctx, const std::string& representation,
                           const SweepTarget& target, const XyzImage& reference,
                           double referenceNoiseRms, const Vec3d& whiteXyz, std::ostream& log) {
  ReprComparison out;
  Chunk first = renderChunk(ctx, representation, 1, ctx.seed);
  out.name = first.meta.representation;
  out.wavelengthSamples = static_cast<int>(first.meta.wavelengths.size());
  XyzImage accumulated = std::move(first.image);
  int spp = 1;
  double seconds = first.meta.seconds;
  for (int chunk = 1;; ++chunk) {
    // The next chunk doubles the samples and so costs about the time spent so far.
    Chunk next = renderChunk(ctx, representation, spp, ctx.seed + chunk);
    seconds += next.meta.seconds;
    HalfPair halves{std::move(accumulated), std::move(next.image)};
    spp *= 2;
    SweepPoint p;
    p.spp = spp;
    p.seconds = seconds;
    bool last = spp >= kMaxSweepSpp ||
                (target.spp ? spp >= *target.spp
                            : !target.timeBudget || 2.0 * seconds > *target.timeBudget);
    p.error = splitError(halves, reference, referenceNoiseRms, whiteXyz, last ? &out.map : nullptr);
    out.sweep.push_back(p);
    accumulated = halves.mean();
    if (last) break;
  }
  out.image = std::move(accumulated);
  const SweepPoint& f = out.last();
  log << "  " << out.name << ": " << f.spp << " spp in " << f.seconds << " s, dE2000 mean "
      << f.error.total.mean << " p95 " << f.error.total.p95 << " (noise rms " << f.error.noiseRms
      << ", bias rms " << f.error.biasRms << ")\n";
  return out;
}

}  // namespace prisme::analysis
