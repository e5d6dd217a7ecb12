#include "spectral/bins_representation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace prisme {

int binCount(double step, double lo, double hi) {
  return static_cast<int>(std::ceil((hi - lo) / step - 1e-9)) + 1;
}

std::optional<std::vector<double>> knotsFinerThan(const SpectralCurve& curve, double step,
                                                  double lo, double hi) {
  std::optional<std::vector<double>> knots = curve.linearKnots();
  if (!knots) return std::nullopt;
  for (size_t k = 1; k < knots->size(); ++k)
    if ((*knots)[k] >= lo - step && (*knots)[k - 1] <= hi + step &&
        (*knots)[k] - (*knots)[k - 1] < step - 1e-9)
      return knots;
  return std::nullopt;
}

double binAverage(const SpectralCurve& curve, const std::vector<double>& knots, double a,
                  double b) {
  // Exact for a piecewise-linear curve: the trapezoid rule between its knots.
  double x = a, fx = curve.eval(a), sum = 0.0;
  auto it = std::upper_bound(knots.begin(), knots.end(), a);
  for (; it != knots.end() && *it < b; ++it) {
    double f = curve.eval(*it);
    sum += 0.5 * (fx + f) * (*it - x);
    x = *it;
    fx = f;
  }
  double fb = curve.eval(b);
  sum += 0.5 * (fx + fb) * (b - x);
  return sum / (b - a);
}

}  // namespace prisme
