#include "app/diff_command.h"

#include <iostream>

#include "analysis/delta_e.h"
#include "analysis/heatmap.h"
#include "analysis/lab_white.h"
#include "analysis/report_writers.h"
#include "app/cli_support.h"
#include "app/output_paths.h"
#include "core/format.h"

namespace prisme::app {
namespace {

struct Options {
  std::string reference, test, heatmap;
  std::optional<double> whiteY;
  std::string whitePoint = "scene";
  double heatmapMax = 10.0;
};

void run(const Options& o) {
  using namespace analysis;
  if (!o.heatmap.empty()) {
    imageKind(o.heatmap, "--heatmap", {ImageKind::Png});
    checkOutputFile(o.heatmap, "--heatmap", {o.reference, o.test});
  }
  XyzImage ref = readXyzExr(o.reference);
  XyzImage test = readXyzExr(o.test);
  // One white for both images, from the reference only (see delta_e.h for why).
  double whiteY = o.whiteY ? *o.whiteY : whiteLuminance(ref);
  LabWhite white = chooseWhiteForExr(o.whitePoint, o.reference);
  DeltaEMap map = deltaE2000Map(test, ref, labWhite(whiteY, white.xyz));
  ErrorStats s = errorStats(map.values);
  std::cout << "dE2000 of " << o.test << " against " << o.reference << " (" << map.width << "x"
            << map.height << "; Lab white " << displayName(white) << " (" << white.source
            << ") at Y = " << formatSignificant(whiteY, 4)
            << (o.whiteY                       ? ", given"
                : whiteLuminanceFallsBack(ref) ? std::string(", ") + kWhiteFallbackSource
                                               : ", 99th percentile of the reference's Y")
            << ")\n";
  std::cout << "mean " << fixed(s.mean, 4) << "  p95 " << fixed(s.p95, 4) << "  max "
            << fixed(s.max, 4) << "  rms " << fixed(s.rms, 4) << "\n";
  if (!o.heatmap.empty()) {
    HeatmapStyle style;
    style.maxDeltaE = o.heatmapMax;
    style.title = "DE2000 MEAN " + fixed(s.mean, 2) + "  P95 " + fixed(s.p95, 2);
    drawHeatmap(map, style).writePng(o.heatmap, {{"Software", "prisme " PRISME_VERSION}});
    std::cout << "wrote " << o.heatmap << "\n";
  }
}

}  // namespace

void addDiffCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "diff", "CIEDE2000 statistics (mean, p95, max) of an image against a reference image");
  cmd->add_option("reference", o->reference, "reference EXR (X,Y,Z or linear R,G,B)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("image", o->test, "EXR to measure")->required()->check(CLI::ExistingFile);
  cmd->add_option("--heatmap", o->heatmap, "write a dE2000 heat map PNG");
  cmd->add_option("--white", o->whiteY,
                  "luminance Y of the Lab white (default: 99th percentile of the reference's Y)")
      ->check(numberRange(1e-12, 1e12));
  cmd->add_option("--white-point", o->whitePoint,
                  "chromaticity of the Lab white: scene (the illuminant of the scene the "
                  "reference names in prisme:scene; else D65), or a spectrum: d65, a, f11, ...")
      ->capture_default_str();
  cmd->add_option("--heatmap-max", o->heatmapMax, "dE2000 at the top of the heat-map scale")
      ->check(positiveNumber())
      ->capture_default_str();
  cmd->callback([o] { run(*o); });
}

}  // namespace prisme::app
