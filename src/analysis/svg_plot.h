#pragma once
// Line plots written as SVG by hand: error against time, error against wavelength
// samples. Log axes by default, because both errors and costs span decades.
#include <string>
#include <utility>
#include <vector>

namespace prisme::analysis {

struct PlotSeries {
  std::string name;
  std::vector<std::pair<double, double>> points;  // (x, y), drawn in the given order
  bool dashed = false;
  int colour = -1;  // index into the palette; -1: the series' position
};

struct PlotSpec {
  std::string title, xLabel, yLabel;
  bool logX = true, logY = true;
  std::vector<PlotSeries> series;
  std::string footnote;  // one line under the plot (e.g. how the error is measured)
};

// Points that cannot be shown (non-finite, or not positive on a log axis) are skipped.
std::string renderSvg(const PlotSpec& plot);

// Axis ticks over [lo, hi]: decades (and 2, 5 within them when the range is short) on a
// log axis, 1/2/5 steps on a linear one.
std::vector<double> axisTicks(double lo, double hi, bool log);

}  // namespace prisme::analysis
