// PiecewiseLinearCurve finds its segment from a uniform grid of cells instead of a binary
// search: the value must be the search's, bit for bit, on every table and at every
// wavelength, including knots, cell edges and the ends. GridCurve, hero's resampling of a
// table, must reproduce it to float rounding, and exactly in the cells holding a knot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "core/rng.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

// The definition the cell grid replaces: std::upper_bound over the knots.
double binarySearchEval(const std::vector<double>& nm, const std::vector<double>& v, double x) {
  if (x <= nm.front()) return v.front();
  if (x >= nm.back()) return v.back();
  size_t i = static_cast<size_t>(std::upper_bound(nm.begin(), nm.end(), x) - nm.begin());
  double t = (x - nm[i - 1]) / (nm[i] - nm[i - 1]);
  return v[i - 1] + t * (v[i] - v[i - 1]);
}

// Every wavelength worth probing on a table: random ones over and beyond its range, every
// knot and its float neighbours (the segment changes there), and the midpoints.
std::vector<double> probes(const std::vector<double>& nm) {
  std::vector<double> out;
  Rng rng(3, 5);
  const double lo = nm.front() - 10.0, hi = nm.back() + 10.0;
  for (int i = 0; i < 20000; ++i) out.push_back(lo + (hi - lo) * rng.nextFloat());
  for (size_t i = 0; i < nm.size(); ++i) {
    out.push_back(nm[i]);
    out.push_back(std::nextafter(nm[i], -1e300));
    out.push_back(std::nextafter(nm[i], 1e300));
    out.push_back(static_cast<float>(nm[i]));  // hero's wavelengths are floats
    if (i + 1 < nm.size()) out.push_back(0.5 * (nm[i] + nm[i + 1]));
  }
  return out;
}

void expectSameAsBinarySearch(const PiecewiseLinearCurve& curve) {
  for (double x : probes(curve.wavelengths())) {
    const double want = binarySearchEval(curve.wavelengths(), curve.values(), x);
    ASSERT_EQ(curve.lookup(x), want) << curve.describe() << " at " << x << " nm";
    ASSERT_EQ(curve.eval(x), want) << curve.describe() << " at " << x << " nm";
  }
}

TEST(PiecewiseLinearCurve, CellLookupEqualsBinarySearchOnEveryEmbeddedTable) {
  int tables = 0;
  for (const std::string& name : namedSpectrumList()) {
    const SpectrumTable& table = embeddedTable(name);
    for (size_t c = 0; c < table.columns.size(); ++c) {
      PiecewiseLinearCurve curve(table.wavelengths, table.columns[c], name);
      expectSameAsBinarySearch(curve);
      ++tables;
    }
  }
  EXPECT_GE(tables, 40);  // the CIE and Macbeth tables, illuminants and the metals' n and k
}

TEST(PiecewiseLinearCurve, CellLookupEqualsBinarySearchOnUnevenAndTinyTables) {
  // Knots crowded in one place (many per cell), geometric spacing like the metals', two
  // knots, and knots closer than a double's rounding of the cell index.
  std::vector<std::vector<double>> grids = {
      {300.0, 300.001, 300.002, 300.003, 300.004, 500.0, 830.0},
      {},
      {400.0, 700.0},
      {500.0, std::nextafter(500.0, 1e300), std::nextafter(std::nextafter(500.0, 1e300), 1e300),
       600.0}};
  for (double e = 6.6; e > 0.6; e *= 0.93) grids[1].push_back(1239.84193 / e);
  Rng rng(9, 1);
  for (const std::vector<double>& nm : grids) {
    std::vector<double> values;
    for (size_t i = 0; i < nm.size(); ++i) values.push_back(rng.nextFloat() * 4.0);
    expectSameAsBinarySearch(PiecewiseLinearCurve(nm, values, "synthetic"));
  }
}

TEST(PiecewiseLinearCurve, SingleKnotIsConstantAndNanPropagates) {
  PiecewiseLinearCurve one({550.0}, {0.25}, "one");
  EXPECT_EQ(one.eval(300.0), 0.25);
  EXPECT_EQ(one.eval(550.0), 0.25);
  EXPECT_EQ(one.eval(800.0), 0.25);
  PiecewiseLinearCurve two({400.0, 700.0}, {0.0, 1.0}, "two");
  EXPECT_TRUE(std::isnan(two.eval(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(one.eval(std::numeric_limits<double>::quiet_NaN())));
}

TEST(GridCurve, EveryEmbeddedTableToFloatRoundingAndExactlyInCellsHoldingAKnot) {
  Rng rng(17, 2);
  int knotCells = 0;
  for (const std::string& name : namedSpectrumList()) {
    const SpectrumTable& table = embeddedTable(name);
    for (size_t c = 0; c < table.columns.size(); ++c) {
      auto curve =
          std::make_shared<PiecewiseLinearCurve>(table.wavelengths, table.columns[c], name);
      CurvePtr fast = makeFastCurve(curve);
      const auto* grid = dynamic_cast<const GridCurve*>(fast.get());
      ASSERT_NE(grid, nullptr) << name;
      for (int i = 0; i < 20000; ++i) {
        const float nm = 300.0f + 530.0f * rng.nextFloat();
        const double want = curve->eval(nm);
        // The cell around nm, and whether a knot lies strictly inside it.
        const double lo = 300.0 + 0.5 * std::floor((nm - 300.0) / 0.5), hi = lo + 0.5;
        const auto& k = table.wavelengths;
        const bool knotInside = std::any_of(
            k.begin(), k.end(), [&](double x) { return x > lo + 1e-9 && x < hi - 1e-9; });
        if (knotInside) {
          ++knotCells;
          ASSERT_EQ(grid->lookup(nm), static_cast<float>(want)) << name << " at " << nm;
        } else {
          // A float lerp of the cell's ends: a few float roundings of their magnitude.
          const double scale = std::max(std::abs(curve->eval(lo)), std::abs(curve->eval(hi)));
          ASSERT_NEAR(grid->lookup(nm), want, 4e-7 * scale + 1e-30) << name << " at " << nm;
        }
      }
    }
  }
  EXPECT_GT(knotCells, 0);  // the metals' knots are off the grid
}

}  // namespace
}  // namespace prisme
