#include "analysis/heatmap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/bitmap_font.h"

namespace prisme::analysis {

Rgb8 heatColour(double t) {
  struct Stop {
    double t;
    double r, g, b;
  };
  static constexpr Stop kStops[] = {{0.0, 12, 10, 36},   {0.2, 40, 44, 150},  {0.4, 18, 138, 168},
                                    {0.6, 118, 196, 82}, {0.8, 246, 192, 36}, {1.0, 222, 40, 32}};
  if (!(t > 0.0)) t = 0.0;  // NaN too
  t = std::min(t, 1.0);
  int i = 0;
  while (i < 4 && t > kStops[i + 1].t) ++i;
  const Stop& a = kStops[i];
  const Stop& b = kStops[i + 1];
  double f = (t - a.t) / (b.t - a.t);
  auto mix = [f](double x, double y) {
    return static_cast<std::uint8_t>(std::lround(x + (y - x) * f));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

std::vector<double> legendTicks(double max) {
  if (!(max > 0.0)) return {0.0};
  double raw = max / 5.0;
  double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = decade * 10.0;
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw * 0.999) {
      step = m * decade;
      break;
    }
  std::vector<double> ticks;
  for (double v = 0.0; v <= max * (1.0 + 1e-9); v += step) ticks.push_back(v);
  return ticks;
}

std::string tickLabel(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

Canvas drawHeatmap(const DeltaEMap& map, const HeatmapStyle& style) {
  const int zoom = zoomFor(map.width, map.height, style.targetSize);
  const int mapW = map.width * zoom, mapH = std::max(map.height * zoom, 120);
  const int margin = 8, titleH = 2 * kGlyphHeight + 8, barW = 16;
  std::vector<double> ticks = legendTicks(style.maxDeltaE);
  int labelW = 0;
  for (double t : ticks) labelW = std::max(labelW, textWidth(tickLabel(t) + "+"));
  const int width = std::max(margin + mapW + margin + barW + 4 + labelW + margin,
                             margin + textWidth(style.title) + margin);
  Canvas c(width, titleH + mapH + 2 * margin, {255, 255, 255});
  const Rgb8 ink{20, 20, 20};
  c.drawText(margin, margin, style.title, ink);

  const int top = titleH + margin;
  std::vector<std::uint8_t> rgb(map.values.size() * 3);
  for (size_t i = 0; i < map.values.size(); ++i) {
    Rgb8 col = heatColour(map.values[i] / style.maxDeltaE);
    rgb[i * 3] = col.r, rgb[i * 3 + 1] = col.g, rgb[i * 3 + 2] = col.b;
  }
  c.blit(rgb.data(), map.width, map.height, margin, top, zoom);

  // Legend: bottom is 0, top is maxDeltaE.
  const int barX = margin + mapW + margin, barH = mapH;
  for (int j = 0; j < barH; ++j)
    c.fillRect(barX, top + j, barW, 1, heatColour(1.0 - static_cast<double>(j) / (barH - 1)));
  c.strokeRect(barX - 1, top - 1, barW + 2, barH + 2, ink);
  for (size_t k = 0; k < ticks.size(); ++k) {
    int y = top + static_cast<int>(std::lround((1.0 - ticks[k] / style.maxDeltaE) * (barH - 1)));
    c.fillRect(barX + barW, y, 3, 1, ink);
    // Values above the scale are drawn in the top colour, so the top label says so.
    bool atTop = std::abs(ticks[k] - style.maxDeltaE) <= 1e-9 * style.maxDeltaE;
    std::string label = tickLabel(ticks[k]) + (atTop ? "+" : "");
    int ty = std::clamp(y - kGlyphHeight / 2, top - 2, top + barH - kGlyphHeight + 2);
    c.drawText(barX + barW + 4, ty, label, ink);
  }
  return c;
}

}  // namespace prisme::analysis
