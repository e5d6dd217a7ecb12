#include "analysis/compare_plots.h"

#include <algorithm>
#include <map>

namespace prisme::analysis {

PlotSpec errorVsTimePlot(const SceneComparison& c) {
  PlotSpec p;
  p.title = c.name + ": error against render time";
  p.xLabel = "render time (s, cumulated over the spp sweep)";
  p.yLabel = "mean CIEDE2000 against the reference";
  p.footnote = "reference " + c.reference.representation +
               (c.reference.fromFile ? "" : " at " + std::to_string(c.reference.spp) + " spp") +
               "; points at 2, 4, 8, ... spp; " + std::to_string(c.width) + "x" +
               std::to_string(c.height) + " pixels";
  for (const ReprComparison& r : c.reprs) {
    PlotSeries s;
    s.name = r.name;
    for (const SweepPoint& q : r.sweep) s.points.emplace_back(q.seconds, q.error.total.mean);
    p.series.push_back(std::move(s));
  }
  return p;
}

namespace {

std::string family(const std::string& name) {
  return name.substr(0, name.find(':'));
}

}  // namespace

PlotSpec errorVsSamplesPlot(const std::vector<const SceneComparison*>& scenes) {
  PlotSpec p;
  p.title = "error against wavelength samples per path";
  p.xLabel = "wavelength samples (rgb 3, meyer 4, hero N, full bins)";
  p.yLabel = "CIEDE2000 against the reference";
  p.footnote = "solid: mean dE2000; dashed: bias rms where resolved (noise removed)";
  int colour = 0;
  for (const SceneComparison* c : scenes) {
    // Families in order of first appearance; each a curve sorted by sample count.
    std::vector<std::string> order;
    std::map<std::string, std::vector<const ReprComparison*>> byFamily;
    for (const ReprComparison& r : c->reprs) {
      std::string f = family(r.name);
      if (!byFamily.count(f)) order.push_back(f);
      byFamily[f].push_back(&r);
    }
    for (const std::string& f : order) {
      auto members = byFamily[f];
      std::sort(members.begin(), members.end(),
                [](auto* a, auto* b) { return a->wavelengthSamples < b->wavelengthSamples; });
      PlotSeries mean, bias;
      std::string label = scenes.size() > 1 ? f + " (" + c->name + ")" : f;
      mean.name = label;
      bias.name = label + " bias";
      mean.colour = bias.colour = colour++;
      bias.dashed = true;
      for (const ReprComparison* r : members) {
        mean.points.emplace_back(r->wavelengthSamples, r->last().error.total.mean);
        if (r->last().error.biasResolved)
          bias.points.emplace_back(r->wavelengthSamples, r->last().error.biasRms);
      }
      p.series.push_back(std::move(mean));
      p.series.push_back(std::move(bias));
    }
  }
  return p;
}

}  // namespace prisme::analysis
