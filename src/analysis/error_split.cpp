#include "analysis/error_split.h"

#include <algorithm>
#include <cmath>

namespace prisme::analysis {

double pairNoiseRms(const HalfPair& pair, const Vec3d& whiteXyz) {
  return errorStats(deltaE2000Map(pair.a, pair.b, whiteXyz).values).rms / 2.0;
}

ErrorSplit splitError(const HalfPair& test, const XyzImage& reference, double referenceNoiseRms,
                      const Vec3d& whiteXyz, DeltaEMap* map) {
  ErrorSplit s;
  DeltaEMap m = deltaE2000Map(test.mean(), reference, whiteXyz);
  s.total = errorStats(m.values);
  s.noiseRms = pairNoiseRms(test, whiteXyz);
  s.referenceNoiseRms = referenceNoiseRms;
  double biasSquared =
      s.total.rms * s.total.rms - s.noiseRms * s.noiseRms - referenceNoiseRms * referenceNoiseRms;
  s.biasRms = std::sqrt(std::max(0.0, biasSquared));
  if (map) *map = std::move(m);
  return s;
}

}  // namespace prisme::analysis
