#include "analysis/error_split.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "spectral/ciede2000.h"
#include "spectral/colorimetry.h"

namespace prisme::analysis {
namespace {

double squaredDeltaE(const Vec3d& labRef, const Vec3d& xyz, const Vec3d& white) {
  double d = color::deltaE2000(labRef, color::xyzToLab(xyz, white));
  return d * d;
}

}  // namespace

double quadraticForm(const Metric& g, const Vec3d& d) {
  return g[0] * d.x * d.x + g[1] * d.y * d.y + g[2] * d.z * d.z +
         2.0 * (g[3] * d.x * d.y + g[4] * d.x * d.z + g[5] * d.y * d.z);
}

Metric localDeltaE2000Metric(const Vec3d& xyz, const Vec3d& white) {
  // Second differences of dE2000^2 along the axes and their pairwise sums, averaged over
  // +h and -h (dE2000 is symmetric only to first order). h is small against the white, so
  // dE2000 over it is about 1e-3: well inside the quadratic regime, far above rounding.
  const double h = 1e-5 * white.y;
  const Vec3d lab = color::xyzToLab(xyz, white);
  auto q = [&](const Vec3d& u) {
    return 0.5 * (squaredDeltaE(lab, xyz + h * u, white) + squaredDeltaE(lab, xyz - h * u, white)) /
           (h * h);
  };
  const Vec3d ex(1, 0, 0), ey(0, 1, 0), ez(0, 0, 1);
  Metric g;
  g[0] = q(ex);
  g[1] = q(ey);
  g[2] = q(ez);
  g[3] = 0.5 * (q(ex + ey) - g[0] - g[1]);
  g[4] = 0.5 * (q(ex + ez) - g[0] - g[2]);
  g[5] = 0.5 * (q(ey + ez) - g[1] - g[2]);
  return g;
}

double SplitReference::noiseRms() const {
  if (noiseSquared.empty()) return 0.0;
  double s = 0.0;
  for (double v : noiseSquared) s += v;
  return std::sqrt(std::max(0.0, s / noiseSquared.size()));
}

SplitReference makeSplitReference(const XyzImage& mean, const Vec3d& white,
                                  const HalfPair* halves) {
  SplitReference r;
  r.image = mean;
  r.white = white;
  r.metric.resize(mean.size());
  for (size_t i = 0; i < mean.size(); ++i)
    r.metric[i] = localDeltaE2000Metric(mean.pixels[i], white);
  if (halves) {
    if (!halves->a.sameSize(mean) || !halves->b.sameSize(mean))
      throw Error("reference halves differ in size from the reference");
    double c = halves->noiseFactor();
    r.noiseSquared.resize(mean.size());
    for (size_t i = 0; i < mean.size(); ++i)
      r.noiseSquared[i] = c * quadraticForm(r.metric[i], halves->a.pixels[i] - halves->b.pixels[i]);
  }
  return r;
}

double pairNoiseRms(const HalfPair& pair, const Vec3d& white) {
  return makeSplitReference(pair.mean(), white, &pair).noiseRms();
}

ErrorSplit splitError(const HalfPair& test, const SplitReference& ref, DeltaEMap* map) {
  ErrorSplit s;
  XyzImage mean = test.mean();
  DeltaEMap m = deltaE2000Map(mean, ref.image, ref.white);
  s.total = errorStats(m.values);
  const double c = test.noiseFactor();
  const size_t n = mean.size();
  double sumT = 0.0, sumN = 0.0, sumR = 0.0, sumD = 0.0, sumD2 = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Metric& g = ref.metric[i];
    double t = quadraticForm(g, mean.pixels[i] - ref.image.pixels[i]);
    double noise = c * quadraticForm(g, test.a.pixels[i] - test.b.pixels[i]);
    double r = ref.noiseSquared.empty() ? 0.0 : ref.noiseSquared[i];
    double d = t - noise - r;
    sumT += t, sumN += noise, sumR += r, sumD += d, sumD2 += d * d;
  }
  if (n > 0) {
    double dn = static_cast<double>(n);
    s.linearRms = std::sqrt(sumT / dn);
    s.noiseRms = std::sqrt(sumN / dn);
    s.referenceNoiseRms = std::sqrt(sumR / dn);
    s.biasSquared = sumD / dn;
    double var = n > 1 ? std::max(0.0, (sumD2 - sumD * sumD / dn) / (dn - 1.0)) : 0.0;
    s.biasSquaredStdErr = std::sqrt(var / dn);
  }
  // Without any noise (a deterministic image) the estimate is exact, whatever its size.
  s.biasResolved =
      s.biasSquaredStdErr == 0.0 || s.biasSquared > kResolvedSigmas * s.biasSquaredStdErr;
  s.biasRms = std::sqrt(std::max(0.0, s.biasSquared));
  // The bias is real, so its square is at least 0: an estimate below 0 (chance, or noise
  // estimated high) bounds it by what 3 standard errors above 0 allow, never by 0.
  s.biasRmsUpper = std::sqrt(std::max(0.0, s.biasSquared) + kResolvedSigmas * s.biasSquaredStdErr);
  if (map) *map = std::move(m);
  return s;
}

}  // namespace prisme::analysis
