#pragma once
// One row of a rendered image as an intensity profile, and its plot: what shows that the
// steps of a flat-shaded strip are flat (the Mach bands the eye sees at their edges are
// not in the image).
#include <string>
#include <vector>

#include "analysis/svg_plot.h"
#include "image/exr_io.h"

namespace prisme::analysis {

// The values of `channel` along row `row` (0 = top). The channel "Y" falls back to the
// Rec. 709 luminance 0.2126 R + 0.7152 G + 0.0722 B of linear RGB when the image has no Y
// channel. Throws prisme::Error naming the row range or the channels the image has.
std::vector<double> rowProfile(const ExrImage& image, int row, const std::string& channel);

// Linear axes: pixel column against value.
PlotSpec rowProfilePlot(const std::vector<double>& profile, const std::string& title,
                        const std::string& channel, int row);

}  // namespace prisme::analysis
