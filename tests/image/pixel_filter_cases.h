#pragma once
// Pixel filters as the tests of their closed forms and of their sampling build and name them.
#include <string>

#include "image/pixel_filter.h"

namespace prisme::testing {

// Mitchell-Netravali's default B = C = 1/3 (their recommended pair).
inline PixelFilter makeFilter(FilterKind kind, double radius, double sigma = 0.5,
                              double b = 1.0 / 3.0, double c = 1.0 / 3.0) {
  PixelFilter f;
  f.kind = kind;
  f.radius = radius;
  f.sigma = sigma;
  f.b = b;
  f.c = c;
  return f;
}

inline std::string describe(const PixelFilter& f) {
  return std::string(filterName(f.kind)) + " r=" + std::to_string(f.radius) +
         " sigma=" + std::to_string(f.sigma) + " b=" + std::to_string(f.b) +
         " c=" + std::to_string(f.c);
}

}  // namespace prisme::testing
