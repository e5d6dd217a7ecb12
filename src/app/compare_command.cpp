#include "app/compare_command.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "analysis/compare.h"
#include "analysis/lab_white.h"
#include "app/cli_support.h"
#include "app/output_paths.h"
#include "spectral/representation_dispatch.h"

namespace prisme::app {
namespace {

struct Options {
  analysis::CompareOptions compare;
  bool sharedCache = false;
  bool quiet = false;
};

std::string sharedCacheDir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return std::string(xdg) + "/prisme";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::string(home) + "/.cache/prisme";
  throw Error("--shared-cache: neither XDG_CACHE_HOME nor HOME is set");
}

void run(Options& o) {
  // Fail on a misspelt representation before minutes of rendering, not after.
  // The same representation twice (hero and hero:4 are one) would be rendered and reported
  // twice under one name.
  std::vector<std::string> canonical;
  for (const std::string& r : o.compare.representations) {
    const std::string name = RepresentationSpec::parse(r).name();
    for (size_t i = 0; i < canonical.size(); ++i)
      if (canonical[i] == name)
        throw Error("prisme: error: --repr lists " + name + " twice ('" +
                    o.compare.representations[i] + "' and '" + r + "')");
    canonical.push_back(name);
  }
  // The same sampler twice would write its images twice under one name.
  for (size_t i = 0; i < o.compare.samplers.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (o.compare.samplers[i] == o.compare.samplers[j])
        throw Error("prisme: error: --sampler lists " + o.compare.samplers[i] + " twice");
  if (o.compare.referenceExr.empty()) RepresentationSpec::parse(o.compare.reference);
  // A white point named by spectrum, checked now rather than after the reference's render.
  if (o.compare.whitePoint != "scene") analysis::chooseWhite(o.compare.whitePoint, nullptr);
  if (o.sharedCache) o.compare.cacheDir = sharedCacheDir();
  // Output problems too: the renders take minutes.
  checkOutputDirectory(o.compare.outputDir, "-o");
  if (!o.compare.noCache && !o.compare.cacheDir.empty())
    checkOutputDirectory(o.compare.cacheDir, o.sharedCache ? "--shared-cache" : "--cache-dir");
  // Several scenes go to one subdirectory each, named after the scene file.
  for (size_t i = 0; i < o.compare.scenes.size() && o.compare.scenes.size() > 1; ++i)
    for (size_t j = 0; j < i; ++j)
      if (std::filesystem::path(o.compare.scenes[i]).stem() ==
          std::filesystem::path(o.compare.scenes[j]).stem())
        throw Error("prisme: error: scenes '" + o.compare.scenes[j] + "' and '" +
                    o.compare.scenes[i] + "' would both write to '" +
                    (std::filesystem::path(o.compare.outputDir) /
                     std::filesystem::path(o.compare.scenes[i]).stem())
                        .string() +
                    "'; rename one of them");
  std::ostringstream sink;
  analysis::runCompare(o.compare, o.quiet ? static_cast<std::ostream&>(sink) : std::cout);
}

}  // namespace

void addCompareCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  analysis::CompareOptions& c = o->compare;
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Render a scene in several representations and measure their error against a reference");
  cmd->add_option("scenes", c.scenes, "scene files: prisme JSON, or pbrt-v4 (.pbrt)")
      ->required()
      ->check(CLI::ExistingFile);
  // One argument per occurrence (split at commas, and -r may be repeated): an unbounded
  // list would take the scene files after it as representations.
  cmd->add_option("-r,--repr", c.representations, "representations, comma-separated")
      ->delimiter(',')
      ->allow_extra_args(false)
      ->check(representationName())
      ->capture_default_str();
  CLI::Option* referenceRepr =
      cmd->add_option("--reference", c.reference, "representation of the reference render")
          ->check(representationName())
          ->capture_default_str();
  CLI::Option* referenceSpp =
      cmd->add_option(
             "--reference-spp", c.referenceSpp,
             "reference samples per pixel (default: 4x --spp, at least 64; 256 with --time-budget)")
          ->check(intRange(2, 1 << 20));
  // A reference read from a file is not rendered: options of the render would be ignored.
  cmd->add_option("--reference-exr", c.referenceExr,
                  "use this EXR (a finished render of the same scene) as the reference instead")
      ->check(CLI::ExistingFile)
      ->excludes(referenceRepr)
      ->excludes(referenceSpp);
  CLI::Option* spp =
      cmd->add_option("--spp", c.spp,
                      "samples per pixel per representation, rounded to a power of two "
                      "(default: the scene's)")
          ->check(intRange(2, 1 << 16));
  cmd->add_option("--time-budget", c.timeBudget,
                  "seconds per representation: each renders for this long (power-of-two levels, "
                  "then top-ups sized by a calibrated cost model)")
      ->check(positiveNumber())
      ->excludes(spp);
  cmd->add_option("-o,--output", c.outputDir, "output directory")->capture_default_str();
  cmd->add_option("--seed", c.seed, "base seed (default: the scene's)")->check(seedRange());
  cmd->add_option("--sampler", c.samplers,
                  "samplers, comma-separated: each representation is rendered with each "
                  "(sobol, independent; default: the scene's)")
      ->delimiter(',')
      ->allow_extra_args(false)
      ->check(CLI::IsMember({"sobol", "independent"}));
  cmd->add_option("--width", c.width, "render width in pixels, keeping the aspect ratio")
      ->check(intRange(1, 65536));
  cmd->add_option("--white", c.whiteY,
                  "luminance Y of the Lab white (default: 99th percentile of the reference's Y)")
      ->check(numberRange(1e-12, 1e12));
  cmd->add_option("--white-point", c.whitePoint,
                  "chromaticity of the Lab white: scene (the scene's illuminant; D65 if it has "
                  "none or several), or a spectrum name: d65, a, f11, e, d50, ...")
      ->capture_default_str();
  cmd->add_option("--heatmap-max", c.heatmapMax, "dE2000 at the top of the heat-map scale")
      ->check(positiveNumber())
      ->capture_default_str();
  cmd->add_option("-t,--threads", c.threads, "worker threads (default: all cores)")
      ->check(intRange(0, 1 << 16));
  cmd->add_option("--cache-dir", c.cacheDir, "reference cache (default: OUTPUT/.cache)");
  cmd->add_flag("--shared-cache", o->sharedCache, "cache references in $XDG_CACHE_HOME/prisme");
  cmd->add_flag("--no-cache", c.noCache, "always render the reference, store nothing");
  cmd->add_flag("--save-exr", c.saveExr, "also write each final image and the reference as EXR");
  cmd->add_flag("-q,--quiet", o->quiet, "print nothing");
  cmd->callback([o] { run(*o); });
}

}  // namespace prisme::app
