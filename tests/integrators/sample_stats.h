#pragma once
// The mean of independent estimates and its standard error, for statistical bounds in the
// whole-render tests.
#include <algorithm>
#include <cmath>
#include <vector>

#include "image/film.h"

namespace prisme::testing {

struct MeanAndError {
  double mean = 0.0, stderror = 0.0;
};

inline MeanAndError meanAndError(const std::vector<double>& v) {
  double sum = 0.0, sum2 = 0.0;
  for (double x : v) {
    sum += x;
    sum2 += x * x;
  }
  const double n = static_cast<double>(v.size());
  MeanAndError s;
  s.mean = sum / n;
  s.stderror = std::sqrt(std::max(0.0, sum2 / n - s.mean * s.mean) / (n - 1));
  return s;
}

// Y over the whole image: every pixel an independent estimate of the same radiance.
inline MeanAndError imageMeanY(const Film& film) {
  std::vector<double> v;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) v.push_back(film.xyz(x, y).y);
  return meanAndError(v);
}

}  // namespace prisme::testing
