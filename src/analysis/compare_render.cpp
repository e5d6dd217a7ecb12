#include "analysis/compare_render.h"

#include <algorithm>
#include <cmath>
#include <ostream>

#include "core/format.h"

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

void ChunkCostModel::add(int spp, double seconds) {
  chunks_.push_back({spp, seconds});
}

double ChunkCostModel::predict(int spp) const {
  if (chunks_.empty()) return 0.0;
  // Least squares over every chunk so far; through the origin if that would give a
  // negative fixed cost (timing noise on few chunks).
  double n = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (const Chunk& c : chunks_) {
    n += 1.0, sx += c.spp, sy += c.seconds, sxx += double(c.spp) * c.spp, sxy += c.spp * c.seconds;
  }
  double det = n * sxx - sx * sx;
  double perSample = sxy / sxx, overhead = 0.0;
  if (det > 0.0) {
    double b = (n * sxy - sx * sy) / det, a = (sy - b * sx) / n;
    if (b > 0.0 && a >= 0.0) perSample = b, overhead = a;
  }
  return overhead + perSample * spp;
}

int ChunkCostModel::sppWithin(double seconds) const {
  double one = predict(1), perSample = predict(2) - one, overhead = one - perSample;
  if (perSample <= 0.0 || seconds < one) return 0;
  double n = std::floor((seconds - overhead) / perSample);
  return n >= static_cast<double>(kMaxSweepSpp) ? kMaxSweepSpp : static_cast<int>(n);
}

void driveSweep(const SweepTarget& target, const std::function<double(int, int, ChunkRole)>& render,
                const std::function<void(const SweepLevel&)>& level) {
  const bool budget = !target.spp && target.timeBudget;
  ChunkCostModel model;
  int chunk = 0;
  double seconds = render(1, chunk++, ChunkRole::First);
  model.add(1, seconds);
  for (int spp = 1;; spp *= 2) {
    // The next chunk doubles the samples and so costs about the time spent so far.
    double t = render(spp, chunk++, ChunkRole::Doubling);
    model.add(spp, t);
    seconds += t;
    SweepLevel lv{spp, spp, seconds, false};
    int total = 2 * spp;
    bool more = total < kMaxSweepSpp &&
                (target.spp ? total < *target.spp
                            : budget && seconds + kBudgetMargin * model.predict(total) <=
                                            *target.timeBudget);
    if (more) {
      level(lv);
      continue;
    }
    // The rest of the budget in top-up chunks sized by the cost model, each re-fitted.
    // While much is left a chunk takes half of it, so the last one is small and a slower
    // machine during it (a shared one) overshoots by little.
    for (int round = 0; budget && round < 8; ++round) {
      double remaining = *target.timeBudget - seconds;
      if (remaining <= kBudgetSlack * *target.timeBudget) break;
      double share = remaining > kBudgetLastChunk * *target.timeBudget ? 0.5 : 1.0;
      int n = std::min(model.sppWithin(share * remaining), kMaxSweepSpp - lv.sppA - lv.sppB);
      if (n < 1 && share < 1.0) n = std::min(model.sppWithin(remaining), 1);
      if (n < 1) break;
      double u = render(n, chunk++, ChunkRole::TopUp);
      model.add(n, u);
      seconds += u;
      lv.sppB += n;
    }
    lv.seconds = seconds;
    lv.last = true;
    level(lv);
    return;
  }
}

ReprComparison renderSweep(const RenderContext& ctx, const std::string& representation,
                           SamplerKind sampler, const SweepTarget& target,
                           const SplitReference& reference, std::ostream& log) {
  ReprComparison out;
  // The two halves are renders with their own seeds, each continued sample range by sample
  // range (--resume's mechanism), so each half is one stratified sample set of the
  // sampler, as a render of that many samples would be, and the halves stay independent.
  struct Half {
    uint64_t seed;
    std::optional<FilmSums> sums;
    XyzImage image;
    int spp = 0;
  };
  Half a{ctx.seed, {}, {}, 0}, b{ctx.seed + 1, {}, {}, 0};
  // A render of N samples prepares the scene once; the sweep's chunks each prepare it again
  // (hero's fluorescence tables take tens of milliseconds), which is counted once only.
  bool prepared = false;
  auto extend = [&](Half& h, int spp) {
    if (spp <= h.spp) return 0.0;
    RenderOptions ro;
    ro.representation = representation;
    ro.spp = spp;
    ro.seed = h.seed;
    ro.sampler = sampler;
    ro.threads = ctx.threads;
    if (h.sums) ro.resume = &*h.sums;
    RenderResult r = render(ctx.scene, ctx.geometry, ro);
    out.name = r.representation;
    out.wavelengthSamples = static_cast<int>(r.wavelengths.size());
    h.image = fromFilm(r.film);
    h.sums = std::move(r.sums);
    h.spp = spp;
    const double seconds = prepared ? r.seconds - r.preparationSeconds : r.seconds;
    prepared = true;
    return seconds;
  };
  auto render = [&](int spp, int, ChunkRole role) {
    switch (role) {
      case ChunkRole::First:
        return extend(a, 1);
      case ChunkRole::Doubling:  // from spp in all to 2 spp: each half to spp
        return extend(a, spp) + extend(b, spp);
      case ChunkRole::TopUp:
        break;
    }
    return extend(b, b.spp + spp);
  };
  auto level = [&](const SweepLevel& lv) {
    HalfPair halves{a.image, b.image, double(a.spp), double(b.spp)};
    SweepPoint p;
    p.spp = a.spp + b.spp;
    p.seconds = lv.seconds;
    p.error = splitError(halves, reference, lv.last ? &out.map : nullptr);
    out.sweep.push_back(p);
    if (lv.last) out.image = halves.mean();
  };
  driveSweep(target, render, level);
  const SweepPoint& f = out.last();
  log << "  " << out.name << ": " << f.spp << " spp in " << formatDuration(f.seconds)
      << ", dE2000 mean " << formatSignificant(f.error.total.mean) << " p95 "
      << formatSignificant(f.error.total.p95) << " (noise rms "
      << formatSignificant(f.error.noiseRms) << ", bias rms ";
  if (f.error.biasResolved)
    log << formatSignificant(f.error.biasRms);
  else
    log << "not resolved, < " << formatSignificant(f.error.biasRmsUpper);
  log << ")\n";
  return out;
}

}  // namespace prisme::analysis
