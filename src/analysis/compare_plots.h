#pragma once
// The figures of `compare` as plot specifications (svg_plot.h draws them).
#include <vector>

#include "analysis/compare.h"
#include "analysis/svg_plot.h"

namespace prisme::analysis {

// Mean dE2000 against cumulated render time, one curve per representation (the sweep):
// read vertically at one time for the equal-time comparison.
PlotSpec errorVsTimePlot(const SceneComparison& c);

// Final error against the number of wavelength samples per path (rgb 3, meyer 4, hero N,
// full: the bin count), one curve per family and scene: solid the mean dE2000, dashed the
// bias estimate, which is what more wavelengths can remove.
PlotSpec errorVsSamplesPlot(const std::vector<const SceneComparison*>& scenes);

}  // namespace prisme::analysis
