// The pixel filters' closed forms: each integrates to 1, vanishes at its radius, and has the
// sign its definition gives (Mitchell's negative lobes, none for the others).
#include "image/pixel_filter.h"
#include "pixel_filter_cases.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace prisme {
namespace {

using testing::describe;
using testing::makeFilter;

// Box, Gaussians with sigma small, comparable and large against the radius (the last one on
// the series branch of the normalisation), Mitchell's recommended filter, Catmull-Rom
// (B = 0, C = 1/2) and the cubic B-spline (B = 1, C = 0).
std::vector<PixelFilter> filters() {
  return {makeFilter(FilterKind::Box, 0.5),
          makeFilter(FilterKind::Box, 1.25),
          makeFilter(FilterKind::Gaussian, 1.5, 0.5),
          makeFilter(FilterKind::Gaussian, 1.0, 0.2),
          makeFilter(FilterKind::Gaussian, 1.0, 5.0),
          makeFilter(FilterKind::Gaussian, 0.5, 100.0),
          makeFilter(FilterKind::Mitchell, 2.0),
          makeFilter(FilterKind::Mitchell, 1.5, 0.5, 0.0, 0.5),
          makeFilter(FilterKind::Mitchell, 2.0, 0.5, 1.0, 0.0)};
}

// Composite Simpson over [-r, r] with n (even) intervals.
double integrate1D(const PixelFilter& f, int n) {
  const double h = 2.0 * f.radius / n;
  double sum = f.evaluate1D(-f.radius) + f.evaluate1D(f.radius);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f.evaluate1D(-f.radius + i * h);
  return sum * h / 3.0;
}

TEST(PixelFilter, EachFilterIntegratesToOne) {
  for (const PixelFilter& f : filters()) {
    // The Mitchell pieces join with continuous first derivatives at |x| = r/2 and the
    // Gaussian is smooth: Simpson with 20000 intervals is accurate to far below 1e-9.
    EXPECT_NEAR(integrate1D(f, 20000), 1.0, 1e-9) << describe(f);
    // In 2D, by the midpoint rule, which does not use the separable form.
    const int n = 400;
    const double h = 2.0 * f.radius / n;
    double sum = 0.0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        sum += f.evaluate(-f.radius + (i + 0.5) * h, -f.radius + (j + 0.5) * h);
    EXPECT_NEAR(sum * h * h, 1.0, 1e-4) << describe(f);
  }
}

TEST(PixelFilter, FiltersVanishOutsideTheirSquareAndTheSmoothOnesAtItsEdge) {
  for (const PixelFilter& f : filters()) {
    EXPECT_EQ(f.evaluate1D(f.radius * 1.0001), 0.0) << describe(f);
    EXPECT_EQ(f.evaluate(0.0, -f.radius * 1.0001), 0.0) << describe(f);
    if (f.kind != FilterKind::Box) {
      EXPECT_LT(std::abs(f.evaluate1D(f.radius * 0.99999)), 1e-4 * f.evaluate1D(0.0))
          << describe(f);
    }
  }
}

TEST(PixelFilter, MitchellHasNegativeLobesAndTheOthersNone) {
  for (const PixelFilter& f : filters()) {
    double lowest = 0.0;
    for (int i = 0; i <= 1000; ++i) lowest = std::min(lowest, f.evaluate1D(f.radius * i / 1000.0));
    // B = 1, C = 0 is the cubic B-spline, positive everywhere; the two others dip below 0
    // between about 0.55 and 1 radius.
    if (f.kind == FilterKind::Mitchell && f.b < 1.0) {
      EXPECT_LT(lowest, -0.01 * f.evaluate1D(0.0)) << describe(f);
      EXPECT_LT(f.evaluate1D(0.75 * f.radius), 0.0) << describe(f);
    } else {
      EXPECT_EQ(lowest, 0.0) << describe(f);
    }
    EXPECT_GT(f.evaluate1D(0.0), 0.0) << describe(f);
  }
}

// The normalisation switches from the closed form to a series at sigma = r / sqrt(2): both
// sides must agree there to rounding.
TEST(PixelFilter, GaussianNormalisationIsContinuousWhereItsSeriesTakesOver) {
  const double edge = 1.5 / std::sqrt(2.0);
  const double below = makeFilter(FilterKind::Gaussian, 1.5, edge * (1.0 - 1e-12)).evaluate1D(0.3);
  const double above = makeFilter(FilterKind::Gaussian, 1.5, edge * (1.0 + 1e-12)).evaluate1D(0.3);
  EXPECT_NEAR(below, above, 1e-9 * above);
}

TEST(PixelFilter, NamesRoundTrip) {
  for (FilterKind k : {FilterKind::Box, FilterKind::Gaussian, FilterKind::Mitchell})
    EXPECT_EQ(parseFilterKind(filterName(k)), k);
  EXPECT_FALSE(parseFilterKind("gauss"));
  EXPECT_EQ(PixelFilter{}.kind, FilterKind::Box);
  EXPECT_EQ(PixelFilter{}.radius, defaultFilterRadius(FilterKind::Box));
}

}  // namespace
}  // namespace prisme
