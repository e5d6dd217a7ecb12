#include "analysis/delta_e.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "spectral/ciede2000.h"
#include "spectral/colorimetry.h"

namespace prisme::analysis {

double percentile(std::vector<float> values, double p) {
  if (values.empty()) return 0.0;
  // Nearest rank: the smallest value with at least p of the values at or below it.
  size_t rank = static_cast<size_t>(std::ceil(std::clamp(p, 0.0, 1.0) * values.size()));
  size_t k = rank == 0 ? 0 : rank - 1;
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

namespace {

double percentileY(const XyzImage& reference, double p) {
  std::vector<float> y(reference.size());
  for (size_t i = 0; i < y.size(); ++i) y[i] = static_cast<float>(reference.pixels[i].y);
  return percentile(std::move(y), p);
}

}  // namespace

bool whiteLuminanceFallsBack(const XyzImage& reference, double p) {
  const double w = percentileY(reference, p);
  return !(w > 0.0 && std::isfinite(w));
}

double whiteLuminance(const XyzImage& reference, double p) {
  return whiteLuminanceFallsBack(reference, p) ? 1.0 : percentileY(reference, p);
}

Vec3d labWhite(double whiteY) {
  return color::kWhiteD65 * whiteY;
}

Vec3d labWhite(double whiteY, const Vec3d& unitWhite) {
  return unitWhite * (whiteY / unitWhite.y);
}

DeltaEMap deltaE2000Map(const XyzImage& test, const XyzImage& reference, const Vec3d& whiteXyz) {
  if (!test.sameSize(reference))
    throw Error("images differ in size: " + std::to_string(test.width) + "x" +
                std::to_string(test.height) + " against " + std::to_string(reference.width) + "x" +
                std::to_string(reference.height));
  DeltaEMap map{test.width, test.height, std::vector<float>(test.size())};
  for (size_t i = 0; i < test.size(); ++i) {
    Vec3d a = color::xyzToLab(test.pixels[i], whiteXyz);
    Vec3d b = color::xyzToLab(reference.pixels[i], whiteXyz);
    map.values[i] = static_cast<float>(color::deltaE2000(a, b));
  }
  return map;
}

ErrorStats errorStats(const std::vector<float>& values) {
  ErrorStats s;
  if (values.empty()) return s;
  double sum = 0.0, sq = 0.0;
  for (float v : values) {
    sum += v;
    sq += static_cast<double>(v) * v;
    s.max = std::max(s.max, static_cast<double>(v));
  }
  s.mean = sum / values.size();
  s.rms = std::sqrt(sq / values.size());
  s.p95 = percentile(values, 0.95);
  return s;
}

}  // namespace prisme::analysis
