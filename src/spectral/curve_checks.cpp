#include "spectral/curve_checks.h"

#include <algorithm>
#include <cmath>

namespace prisme {

std::vector<double> checkWavelengths(const SpectralCurve& curve, double lo, double hi) {
  std::vector<double> nm;
  int steps = static_cast<int>(std::floor(hi - lo));
  for (int i = 0; i <= steps; ++i) nm.push_back(lo + i);
  if (nm.back() < hi) nm.push_back(hi);
  if (auto knots = curve.linearKnots())
    for (double k : *knots)
      if (k > lo && k < hi && k != std::floor(k)) nm.push_back(k);
  std::sort(nm.begin(), nm.end());
  return nm;
}

double cauchyExtremumNm(double b, double c) {
  if (c == 0.0) return -1.0;
  double u = -b / (2.0 * c);  // 1/λ² in µm⁻²
  if (!(u > 0.0) || !std::isfinite(u)) return -1.0;
  return 1e3 / std::sqrt(u);
}

}  // namespace prisme
