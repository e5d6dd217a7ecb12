#include "analysis/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace prisme::analysis {
namespace {

constexpr const char* kPalette[] = {"#2166ac", "#d6604d", "#1b7837", "#762a83", "#e08214",
                                    "#35978f", "#8c510a", "#4d4d4d", "#c51b7d", "#5aae61"};
constexpr int kPaletteSize = sizeof kPalette / sizeof kPalette[0];

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

bool usable(double v, bool log) {
  return std::isfinite(v) && (!log || v > 0.0);
}

// Maps data to pixels along one axis.
struct Axis {
  double lo, hi;
  bool log;
  double p0, p1;  // pixel positions of lo and hi
  double operator()(double v) const {
    double t = log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo))
                   : (v - lo) / (hi - lo);
    return p0 + t * (p1 - p0);
  }
};

// Data range padded so points do not sit on the frame, and never empty.
std::pair<double, double> range(std::vector<double> v, bool log) {
  if (v.empty()) return log ? std::pair{1.0, 10.0} : std::pair{0.0, 1.0};
  auto [mn, mx] = std::minmax_element(v.begin(), v.end());
  double lo = *mn, hi = *mx;
  if (log) {
    double a = std::log10(lo), b = std::log10(hi);
    double pad = std::max(0.05 * (b - a), b - a < 1e-9 ? 0.5 : 0.0);
    return {std::pow(10.0, a - pad), std::pow(10.0, b + pad)};
  }
  double pad =
      std::max(0.05 * (hi - lo), hi - lo < 1e-12 ? std::max(1.0, std::abs(hi)) * 0.5 : 0.0);
  return {lo >= 0.0 && lo - pad < 0.0 ? 0.0 : lo - pad, hi + pad};
}

}  // namespace

std::vector<double> axisTicks(double lo, double hi, bool log) {
  std::vector<double> ticks;
  if (log) {
    int a = static_cast<int>(std::floor(std::log10(lo))),
        b = static_cast<int>(std::ceil(std::log10(hi)));
    bool fine = std::log10(hi / lo) <= 2.5;  // 2 and 5 too, unless they would crowd the axis
    for (int e = a; e <= b; ++e)
      for (double m : {1.0, 2.0, 5.0}) {
        if (m != 1.0 && !fine) continue;
        double v = m * std::pow(10.0, e);
        if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) ticks.push_back(v);
      }
    return ticks;
  }
  double raw = (hi - lo) / 5.0, decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * decade;
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw) {
      step = m * decade;
      break;
    }
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step)
    ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return ticks;
}

std::string renderSvg(const PlotSpec& plot) {
  const double W = 760, H = 460, left = 72, right = 200, top = 44, bottom = 64;
  std::vector<double> xs, ys;
  for (const PlotSeries& s : plot.series)
    for (auto [x, y] : s.points)
      if (usable(x, plot.logX) && usable(y, plot.logY)) xs.push_back(x), ys.push_back(y);
  auto [x0, x1] = range(xs, plot.logX);
  auto [y0, y1] = range(ys, plot.logY);
  Axis ax{x0, x1, plot.logX, left, W - right};
  Axis ay{y0, y1, plot.logY, H - bottom, top};

  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" viewBox=\"0 0 " << W << " " << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << W / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">"
    << escape(plot.title) << "</text>\n";
  // Grid and tick labels.
  for (double t : axisTicks(x0, x1, plot.logX)) {
    double px = ax(t);
    o << "<line x1=\"" << num(px) << "\" y1=\"" << top << "\" x2=\"" << num(px) << "\" y2=\""
      << H - bottom << "\" stroke=\"#e0e0e0\"/>\n";
    o << "<text x=\"" << num(px) << "\" y=\"" << H - bottom + 16 << "\" text-anchor=\"middle\">"
      << label(t) << "</text>\n";
  }
  for (double t : axisTicks(y0, y1, plot.logY)) {
    double py = ay(t);
    o << "<line x1=\"" << left << "\" y1=\"" << num(py) << "\" x2=\"" << W - right << "\" y2=\""
      << num(py) << "\" stroke=\"#e0e0e0\"/>\n";
    o << "<text x=\"" << left - 6 << "\" y=\"" << num(py + 4) << "\" text-anchor=\"end\">"
      << label(t) << "</text>\n";
  }
  o << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << W - right - left
    << "\" height=\"" << H - bottom - top << "\" fill=\"none\" stroke=\"#333\"/>\n";
  o << "<text x=\"" << (left + W - right) / 2 << "\" y=\"" << H - bottom + 36
    << "\" text-anchor=\"middle\">" << escape(plot.xLabel) << "</text>\n";
  o << "<text transform=\"translate(18," << (top + H - bottom) / 2
    << ") rotate(-90)\" text-anchor=\"middle\">" << escape(plot.yLabel) << "</text>\n";
  if (!plot.footnote.empty())
    o << "<text x=\"" << left << "\" y=\"" << H - 8 << "\" font-size=\"10\" fill=\"#555\">"
      << escape(plot.footnote) << "</text>\n";

  for (size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& s = plot.series[k];
    const char* colour = kPalette[(s.colour >= 0 ? s.colour : static_cast<int>(k)) % kPaletteSize];
    std::string dash = s.dashed ? " stroke-dasharray=\"6 4\"" : "";
    std::ostringstream path;
    for (auto [x, y] : s.points)
      if (usable(x, plot.logX) && usable(y, plot.logY))
        path << num(ax(x)) << "," << num(ay(y)) << " ";
    o << "<polyline points=\"" << path.str() << "\" fill=\"none\" stroke=\"" << colour
      << "\" stroke-width=\"2\"" << dash << "/>\n";
    for (auto [x, y] : s.points)
      if (usable(x, plot.logX) && usable(y, plot.logY))
        o << "<circle cx=\"" << num(ax(x)) << "\" cy=\"" << num(ay(y)) << "\" r=\"3\" fill=\""
          << (s.dashed ? "white" : colour) << "\" stroke=\"" << colour << "\"/>\n";
    double ly = top + 10 + 18.0 * static_cast<double>(k);
    double lx = W - right + 14;
    o << "<line x1=\"" << lx << "\" y1=\"" << num(ly) << "\" x2=\"" << lx + 24 << "\" y2=\""
      << num(ly) << "\" stroke=\"" << colour << "\" stroke-width=\"2\"" << dash << "/>\n";
    o << "<text x=\"" << lx + 30 << "\" y=\"" << num(ly + 4) << "\">" << escape(s.name)
      << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace prisme::analysis
