// Filter importance sampling: positions follow |f| (a 2D chi-square test against the
// continuous filter), weights are f / pdf with the filter's sign and unit mean, and the
// default box hands the uniform numbers through untouched.
#include "image/filter_sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/rng.h"
#include "materials/testing/chi_square.h"
#include "pixel_filter_cases.h"

namespace prisme {
namespace {

using testing::describe;
using testing::makeFilter;

std::vector<PixelFilter> filters() {
  return {makeFilter(FilterKind::Box, 1.0), makeFilter(FilterKind::Gaussian, 1.5, 0.5),
          makeFilter(FilterKind::Gaussian, 1.0, 2.0), makeFilter(FilterKind::Mitchell, 2.0),
          makeFilter(FilterKind::Mitchell, 1.5, 0.5, 0.0, 0.5)};
}

// ∫ |f1| over [a, b], composite Simpson on a fine grid (|f1| has a kink where f1 changes
// sign; 2000 intervals per bin keep the error far below the test's resolution).
double absIntegral1D(const PixelFilter& f, double a, double b) {
  const int n = 2000;
  const double h = (b - a) / n;
  double sum = std::abs(f.evaluate1D(a)) + std::abs(f.evaluate1D(b));
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * std::abs(f.evaluate1D(a + i * h));
  return sum * h / 3.0;
}

TEST(FilterSampler, TheDefaultBoxPassesTheUniformNumbersThroughExactly) {
  FilterSampler s{PixelFilter{}};
  Rng rng(7, 0);
  for (int i = 0; i < 100000; ++i) {
    Vec2 u(rng.nextFloat(), rng.nextFloat());
    FilterSample fs = s.sample(u);
    ASSERT_EQ(fs.p.x, u.x);
    ASSERT_EQ(fs.p.y, u.y);
    ASSERT_EQ(fs.weight, 1.0);
  }
  // Corners of the unit square: the offset covers the pixel and stays in it.
  EXPECT_EQ(s.sample(Vec2(0.0f)).p, Vec2(0.0f));
}

struct Binned {
  double chi2 = 0.0;
  int cells = 0;
  double p = 0.0;
};

// Pearson's statistic of `counts` against `expected` (probabilities), bins expecting fewer
// than 5 samples pooled into one (Cochran's rule).
Binned chiSquare(const std::vector<int64_t>& counts, const std::vector<double>& expected,
                 int64_t n) {
  Binned b;
  double pooledExpected = 0.0, pooledObserved = 0.0;
  for (size_t i = 0; i < counts.size(); ++i) {
    const double e = n * expected[i], o = static_cast<double>(counts[i]);
    if (e < 5.0) {
      pooledExpected += e;
      pooledObserved += o;
      continue;
    }
    b.chi2 += (o - e) * (o - e) / e;
    ++b.cells;
  }
  if (pooledExpected > 0.0) {
    b.chi2 +=
        (pooledObserved - pooledExpected) * (pooledObserved - pooledExpected) / pooledExpected;
    ++b.cells;
  }
  b.p = stats::chiSquareSurvival(b.chi2, b.cells - 1);
  return b;
}

// 16 x 16 bins over the support, each a whole number of table cells, and 10^6 samples.
// Against the density the sampler claims (its table) for every filter; against the
// continuous |f| (separable: products of 1D integrals) for the filters that are never
// negative, whose table is off by its midpoint rule only, far below the noise. Mitchell's
// table misses |f| by several percent in the bins where f changes sign (a cell straddling
// a zero holds |f(centre)|, not the mean of |f|): there the test bounds the distance
// between the two distributions instead.
TEST(FilterSampler, SamplesFollowTheAbsoluteFilterByChiSquare) {
  const std::vector<PixelFilter> all = filters();
  const double level = stats::sidakSignificance(0.01, 2 * static_cast<int>(all.size()));
  for (const PixelFilter& f : all) {
    FilterSampler s(f);
    const int bins = 16;
    const double r = f.radius, w = 2.0 * r / bins;
    std::vector<double> axis(bins);
    double total = 0.0;
    const int sub = std::max(1, s.cellsPerAxis() / bins);
    for (int i = 0; i < bins; ++i)
      total += axis[i] = absIntegral1D(f, -r + i * w, -r + (i + 1) * w);
    std::vector<double> continuous(bins * bins), claimed(bins * bins);
    double distance = 0.0;
    for (int j = 0; j < bins; ++j)
      for (int i = 0; i < bins; ++i) {
        continuous[j * bins + i] = axis[i] * axis[j] / (total * total);
        // The table's mass in the bin: its cells' densities times their area.
        double c = 0.0;
        for (int kj = 0; kj < sub; ++kj)
          for (int ki = 0; ki < sub; ++ki)
            c += s.pdf(-r + (i + (ki + 0.5) / sub) * w, -r + (j + (kj + 0.5) / sub) * w);
        claimed[j * bins + i] = c * (w / sub) * (w / sub);
        distance += 0.5 * std::abs(claimed[j * bins + i] - continuous[j * bins + i]);
      }
    const int64_t n = 1000000;
    std::vector<int64_t> counts(bins * bins, 0);
    Rng rng(11, 3);
    for (int64_t k = 0; k < n; ++k) {
      FilterSample fs = s.sample(Vec2(rng.nextFloat(), rng.nextFloat()));
      const double x = fs.p.x - 0.5, y = fs.p.y - 0.5;
      ASSERT_LE(std::abs(x), r * (1 + 1e-6)) << describe(f);
      ASSERT_LE(std::abs(y), r * (1 + 1e-6)) << describe(f);
      const int i = std::clamp(static_cast<int>((x + r) / w), 0, bins - 1);
      const int j = std::clamp(static_cast<int>((y + r) / w), 0, bins - 1);
      ++counts[j * bins + i];
    }
    Binned own = chiSquare(counts, claimed, n);
    RecordProperty(describe(f) + " p_table", std::to_string(own.p));
    RecordProperty(describe(f) + " distance", std::to_string(distance));
    EXPECT_GT(own.p, level) << describe(f) << ": chi2 " << own.chi2 << " over " << own.cells
                            << " bins against the table";
    if (f.kind == FilterKind::Mitchell) {
      EXPECT_LT(distance, 2e-3) << describe(f);
    } else {
      Binned exact = chiSquare(counts, continuous, n);
      RecordProperty(describe(f) + " p_filter", std::to_string(exact.p));
      EXPECT_GT(exact.p, level) << describe(f) << ": chi2 " << exact.chi2 << " over " << exact.cells
                                << " bins against |f|";
      EXPECT_LT(distance, 1e-3) << describe(f);
    }
  }
}

// Where f1 changes sign: the Mitchell zero crossings, found by bisection between the
// points of a fine scan where the sign of the last non-zero value flips (Catmull-Rom's
// zeros fall exactly on scan points).
std::vector<double> zeroCrossings(const PixelFilter& f) {
  std::vector<double> zeros;
  const int n = 4000;
  double last = 0.0, lastX = -f.radius;
  for (int i = 0; i <= n; ++i) {
    const double x = -f.radius + 2.0 * f.radius * i / n, v = f.evaluate1D(x);
    if (v == 0.0) continue;
    if (last != 0.0 && (v > 0.0) != (last > 0.0)) {
      double a = lastX, b = x;
      for (int k = 0; k < 60; ++k) {
        const double m = 0.5 * (a + b), fm = f.evaluate1D(m);
        if (fm == 0.0) a = b = m;
        ((fm > 0.0) == (last > 0.0) ? a : b) = m;
      }
      zeros.push_back(0.5 * (a + b));
    }
    last = v;
    lastX = x;
  }
  return zeros;
}

bool nearCellEdge(double x, double radius, double cell) {
  const double t = (x + radius) / cell;
  return std::abs(t - std::round(t)) * cell < 1e-5;
}

TEST(FilterSampler, WeightsAreFiniteHaveTheFiltersSignAndAverageToOne) {
  for (const PixelFilter& f : filters()) {
    FilterSampler s(f);
    const std::vector<double> zeros = zeroCrossings(f);
    EXPECT_EQ(zeros.empty(), f.kind != FilterKind::Mitchell) << describe(f);
    const double cell = 2.0 * f.radius / std::max(1, s.cellsPerAxis());
    const double W = s.weightMagnitude();
    const int64_t n = 1000000;
    double sum = 0.0;
    int64_t negative = 0, nearZero = 0;
    Rng rng(5, 9);
    for (int64_t k = 0; k < n; ++k) {
      FilterSample fs = s.sample(Vec2(rng.nextFloat(), rng.nextFloat()));
      ASSERT_TRUE(std::isfinite(fs.weight)) << describe(f);
      ASSERT_EQ(std::abs(fs.weight), W) << describe(f);
      const double x = fs.p.x - 0.5, y = fs.p.y - 0.5;
      // The sign of the table the estimator uses, always; the sign of f itself wherever the
      // sample is more than a table cell away from a zero of f1.
      // (Rounding the position to float may move it across a cell edge: not within 1e-5.)
      if (!nearCellEdge(x, f.radius, cell) && !nearCellEdge(y, f.radius, cell)) {
        ASSERT_EQ(fs.weight > 0.0, s.tabulated(x, y) > 0.0) << describe(f);
      }
      bool close = false;
      for (double z : zeros) close = close || std::abs(x - z) < cell || std::abs(y - z) < cell;
      if (close) {
        ++nearZero;
      } else {
        ASSERT_EQ(fs.weight > 0.0, f.evaluate(x, y) > 0.0)
            << describe(f) << " at " << x << "," << y;
      }
      negative += fs.weight < 0.0;
      sum += fs.weight;
    }
    const double mean = sum / n;
    if (f.kind == FilterKind::Mitchell) {
      EXPECT_GT(W, 1.0) << describe(f);
      EXPECT_GT(negative, n / 100) << describe(f);
      EXPECT_LT(nearZero, n / 10) << describe(f);
      // Var(w) = W^2 - 1 for E[w] = 1: five standard errors.
      EXPECT_NEAR(mean, 1.0, 5.0 * std::sqrt((W * W - 1.0) / n)) << describe(f);
    } else {
      // Never negative: the weight is 1 exactly, every time.
      EXPECT_EQ(W, 1.0) << describe(f);
      EXPECT_EQ(negative, 0) << describe(f);
      EXPECT_EQ(mean, 1.0) << describe(f);
    }
  }
}

// The estimator's filter is the table: it must itself integrate to 1, exactly in its cells,
// and differ from the continuous filter by no more than the filter changes between a point
// and its cell's centre (at most |grad f| times half a cell's diagonal).
TEST(FilterSampler, TheTabulatedFilterIntegratesToOneAndFollowsTheFilter) {
  for (const PixelFilter& f : filters()) {
    FilterSampler s(f);
    // 8 x 8 points in every table cell (the box has no table: 64 points a side).
    const int n = 8 * std::max(8, s.cellsPerAxis());
    const double h = 2.0 * f.radius / n;
    double sum = 0.0, worst = 0.0, steepest = 0.0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = -f.radius + (i + 0.5) * h, y = -f.radius + (j + 0.5) * h;
        sum += s.tabulated(x, y);
        worst = std::max(worst, std::abs(s.tabulated(x, y) - f.evaluate(x, y)));
        const double e = 1e-6;
        steepest = std::max(steepest, std::hypot(f.evaluate(x + e, y) - f.evaluate(x - e, y),
                                                 f.evaluate(x, y + e) - f.evaluate(x, y - e)) /
                                          (2.0 * e));
      }
    EXPECT_NEAR(sum * h * h, 1.0, 1e-9) << describe(f);
    const double cell = 2.0 * f.radius / std::max(1, s.cellsPerAxis());
    if (f.kind == FilterKind::Box) {
      EXPECT_EQ(worst, 0.0);
    } else {
      // The filter's normalised integral differs from the table's by the midpoint rule's
      // error as well, far below the first-order term.
      EXPECT_LT(worst, 1.05 * steepest * cell / std::sqrt(2.0)) << describe(f);
      EXPECT_GT(worst, 0.0);
    }
  }
}

}  // namespace
}  // namespace prisme
