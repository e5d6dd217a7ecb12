#pragma once
// Where a spectral curve has to be checked so that a property that holds there holds at every
// wavelength a representation evaluates it: a whole-nanometre grid alone misses a table that
// dips negative between two of its points (a knot at 500.5 nm).
#include <vector>

#include "spectral/spectral_curve.h"

namespace prisme {

// A 1 nm grid over [lo, hi], plus every knot of a piecewise-linear curve inside it, in
// increasing order. Between knots such a curve is linear, so its extrema over [lo, hi] lie
// at knots or at lo and hi: checking these points checks the whole interval. Smooth analytic
// curves have features much wider than 1 nm; those that can turn (Cauchy) add their own
// extremum (cauchyExtremumNm).
std::vector<double> checkWavelengths(const SpectralCurve& curve, double lo = kLambdaMinUv,
                                     double hi = kLambdaMax);

// Where n = A + B/λ² + C/λ⁴ (λ in µm) is stationary, in nm, or a negative number when it is
// monotonic: with u = 1/λ², n is a parabola in u with its vertex at u = -B / (2C).
double cauchyExtremumNm(double b, double c);

}  // namespace prisme
