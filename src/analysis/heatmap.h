#pragma once
// dE2000 heat maps: every representation's map on the same fixed scale (default 0..10),
// so colours mean the same dE from one file to the next, with a legend bar and ticks.
#include <string>

#include "analysis/canvas.h"
#include "analysis/delta_e.h"

namespace prisme::analysis {

// The heat-map colour of t in [0, 1] (clamped): dark blue-black through teal and yellow
// to red, increasing in lightness up to yellow, so small errors stay dark and the eye
// goes to the large ones.
Rgb8 heatColour(double t);

struct HeatmapStyle {
  double maxDeltaE = 10.0;  // top of the scale; larger values get the top colour
  std::string title;        // drawn above the map
  int targetSize = 320;     // the map is zoomed (nearest) to about this many pixels
};

// The map, the legend bar on its right with tick labels (the top one "10+"), the title.
Canvas drawHeatmap(const DeltaEMap& map, const HeatmapStyle& style);

// Tick values for a legend from 0 to max: about five steps of 1, 2 or 5 times a power of ten.
std::vector<double> legendTicks(double max);
// Short tick label: "0", "2.5", "10".
std::string tickLabel(double v);

}  // namespace prisme::analysis
