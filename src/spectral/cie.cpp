#include "spectral/cie.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

Observer loadObserver(const char* name) {
  const SpectrumTable& t = embeddedTable(name);
  Observer o;
  o.nm = t.wavelengths;
  o.x = t.column("xbar");
  o.y = t.column("ybar");
  o.z = t.column("zbar");
  for (size_t i = 1; i < o.nm.size(); ++i)
    o.yIntegral += 0.5 * (o.y[i] + o.y[i - 1]) * (o.nm[i] - o.nm[i - 1]);
  return o;
}

}  // namespace

const Observer& cie1931() {
  static const Observer o = loadObserver("cie1931_2deg");
  return o;
}

const Observer& cie1964() {
  static const Observer o = loadObserver("cie1964_10deg");
  return o;
}

namespace {

// The trapezoid rule's points: the `step` grid over 360-830 nm, and every knot of a
// piecewise-linear curve between them. A table is linear between its knots, so a narrow
// emission line (a 0.1 nm triangle at 546.07 nm) is integrated by its own shape instead of
// by the grid points that happen to fall on it or miss it.
std::vector<double> integrationPoints(double step, const SpectralCurve& a,
                                      const SpectralCurve* b = nullptr) {
  const int n = static_cast<int>(std::round((kLambdaMax - kLambdaMin) / step));
  std::vector<double> nm;
  for (int i = 0; i <= n; ++i) nm.push_back(kLambdaMin + (kLambdaMax - kLambdaMin) * i / n);
  for (const SpectralCurve* c : {&a, b})
    if (c)
      if (auto knots = c->linearKnots())
        for (double k : *knots)
          if (k > kLambdaMin && k < kLambdaMax) nm.push_back(k);
  std::sort(nm.begin(), nm.end());
  nm.erase(std::unique(nm.begin(), nm.end()), nm.end());
  return nm;
}

}  // namespace

Vec3d spectrumToXyz(const SpectralCurve& s, const Observer& obs, double step) {
  const std::vector<double> nm = integrationPoints(step, s);
  Vec3d sum(0.0), previous = s.eval(nm[0]) * obs.eval(nm[0]);
  for (size_t i = 1; i < nm.size(); ++i) {
    Vec3d f = s.eval(nm[i]) * obs.eval(nm[i]);
    sum += 0.5 * (previous + f) * (nm[i] - nm[i - 1]);
    previous = f;
  }
  return sum / obs.yIntegral;
}

Vec3d reflectanceToXyz(const SpectralCurve& reflectance, const SpectralCurve& illuminant,
                       const Observer& obs, double step) {
  const std::vector<double> nm = integrationPoints(step, reflectance, &illuminant);
  Vec3d sum(0.0);
  double white = 0.0;
  Vec3d previous(0.0);
  double previousWhite = 0.0;
  for (size_t i = 0; i < nm.size(); ++i) {
    Vec3d cmf = obs.eval(nm[i]);
    double e = illuminant.eval(nm[i]);
    Vec3d f = reflectance.eval(nm[i]) * e * cmf;
    if (i > 0) {
      const double h = 0.5 * (nm[i] - nm[i - 1]);
      sum += h * (previous + f);
      white += h * (previousWhite + e * cmf.y);
    }
    previous = f;
    previousWhite = e * cmf.y;
  }
  return sum / white;
}

}  // namespace prisme
