#include "analysis/row_profile.h"

#include <cmath>

#include "core/error.h"

namespace prisme::analysis {

std::vector<double> rowProfile(const ExrImage& image, int row, const std::string& channel) {
  if (row < 0 || row >= image.height)
    throw Error("row " + std::to_string(row) + " is outside the image (rows 0 to " +
                std::to_string(image.height - 1) + ")");
  const size_t start = static_cast<size_t>(row) * image.width;
  std::vector<double> out(image.width, 0.0);
  if (int c = image.findChannel(channel); c >= 0) {
    for (int x = 0; x < image.width; ++x) out[x] = image.channels[c][start + x];
    return out;
  }
  int r = image.findChannel("R"), g = image.findChannel("G"), b = image.findChannel("B");
  if (channel == "Y" && r >= 0 && g >= 0 && b >= 0) {
    // Rec. 709 / sRGB primaries (ITU-R BT.709-6): the luminance row of the RGB matrix.
    for (int x = 0; x < image.width; ++x)
      out[x] = 0.2126 * image.channels[r][start + x] + 0.7152 * image.channels[g][start + x] +
               0.0722 * image.channels[b][start + x];
    return out;
  }
  std::string names;
  for (const std::string& n : image.channelNames) names += (names.empty() ? "" : ", ") + n;
  throw Error("the image has no channel '" + channel + "' (its channels: " + names + ")");
}

PlotSpec rowProfilePlot(const std::vector<double>& profile, const std::string& title,
                        const std::string& channel, int row) {
  PlotSpec plot;
  plot.title = title;
  plot.xLabel = "pixel column";
  plot.yLabel = channel + " (linear)";
  plot.logX = plot.logY = false;
  PlotSeries s;
  s.name = channel + " along row " + std::to_string(row);
  int nonFinite = 0, first = -1;
  for (size_t x = 0; x < profile.size(); ++x) {
    if (!std::isfinite(profile[x])) {
      if (nonFinite++ == 0) first = static_cast<int>(x);
      continue;
    }
    s.points.emplace_back(static_cast<double>(x) + 0.5, profile[x]);
  }
  plot.series.push_back(std::move(s));
  plot.footnote = "values of the rendered EXR, one point per pixel centre";
  if (nonFinite > 0)
    plot.footnote += "; " + std::to_string(nonFinite) +
                     " non-finite values left out (the first at column " + std::to_string(first) +
                     ")";
  return plot;
}

}  // namespace prisme::analysis
