#include "app/merge_command.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/cli_support.h"
#include "app/interrupt.h"
#include "app/output_paths.h"
#include "core/error.h"
#include "core/format.h"
#include "core/parse_number.h"
#include "image/render_output.h"
#include "image/render_parts.h"

namespace prisme::app {
namespace {

struct MergeOptions {
  std::vector<std::string> parts;
  std::string output, png;
  bool noPng = false, partial = false;
  std::optional<std::string> ocioConfig;
  std::string display, view;
  float exposure = 0.0f;
};

std::string attribute(const ExrImage& image, const std::string& name) {
  auto it = image.stringAttributes.find(name);
  return it == image.stringAttributes.end() ? std::string() : it->second;
}

std::vector<RenderPart> readParts(const std::vector<std::string>& paths) {
  std::vector<RenderPart> parts;
  parts.reserve(paths.size());
  for (const std::string& p : paths) parts.push_back(readRenderPart(p));
  return parts;
}

std::string listMissing(const PartCoverage& c) {
  std::string s;
  for (const std::string& m : c.missing) s += (s.empty() ? "" : ", ") + m;
  return s;
}

std::string coverageLine(const std::vector<RenderPart>& parts, const PartCoverage& c) {
  std::ostringstream s;
  s << parts.size() << " " << (c.kind == ShardKind::Tiles ? "tile" : "sample-range") << " part"
    << (parts.size() == 1 ? "" : "s") << ": " << std::fixed << std::setprecision(1)
    << 100.0 * c.fractionDone << " % of the samples of "
    << (c.kind == ShardKind::Tiles ? std::to_string(c.count) + " shards at " : std::string())
    << c.sppTarget << " spp";
  return s.str();
}

// The render the parts add up to, in the form makeExr takes.
RenderResult mergedResult(const std::vector<RenderPart>& parts, const FilmSums& sums,
                          const PartCoverage& coverage) {
  const ExrImage& first = parts.front().image;
  RenderResult r;
  r.sums = sums;
  r.film = sums.film();
  r.representation = attribute(first, "prisme:representation");
  r.integrator = attribute(first, "prisme:integrator");
  std::istringstream wl(attribute(first, "prisme:wavelengths"));
  for (float nm; wl >> nm;) r.wavelengths.push_back(nm);
  r.spp = r.sppEnd = sums.sppDone;
  r.sppTarget = coverage.sppTarget;
  r.seed = parseWhole<uint64_t>(parts.front().header.seed).value_or(0);  // checked on reading
  r.sampler = parseSamplerKind(parts.front().header.sampler).value_or(SamplerKind::Sobol);
  // A part without a valid render time (absent, or a damaged NaN or negative value)
  // adds none: the sum is a report, not an input.
  for (const RenderPart& p : parts) {
    std::optional<double> s = parseWhole<double>(attribute(p.image, "prisme:renderSeconds"));
    if (s && std::isfinite(*s) && *s >= 0.0) r.seconds += *s;
  }
  r.stats.nonFiniteSamples = sums.nonFiniteSamples;
  const std::string dropped = attribute(first, "prisme:droppedEffects");
  r.droppedEffects = dropped == "none" ? "" : dropped;
  return r;
}

void runMerge(const MergeOptions& o) {
  // The outputs are checked before any part is read: a bad -o costs nothing.
  RenderPaths paths = planRenderPaths({o.parts.front(), o.output, o.png, o.noPng, {}});
  if (paths.exr.empty())
    throw Error("prisme: error: merge: -o '" + o.output +
                "' names a PNG; the merge writes an EXR (and its PNG beside it)");
  checkOutputFile(paths.exr, "-o", o.parts);
  if (!paths.png.empty()) checkOutputFile(paths.png, o.png.empty() ? "-o" : "--png", o.parts);
  DisplayTransform ocio = DisplayTransform::fromEnvironmentOr(o.ocioConfig);
  OutputOptions out;
  out.exposure = o.exposure;
  out.display = o.display;
  out.view = o.view;
  if (!paths.png.empty()) {
    std::string display = o.display.empty() ? ocio.defaultDisplay() : o.display;
    ocio.checkDisplayView(display, o.view.empty() ? ocio.defaultView(display) : o.view);
  }

  const std::vector<RenderPart> parts = readParts(o.parts);
  const PartCoverage coverage = checkRenderParts(parts);
  if (!coverage.complete() && !o.partial)
    throw Error("prisme: error: merge: the parts are incomplete: " + listMissing(coverage) +
                " missing (render them, or merge what is there with --partial)");
  const FilmSums sums = mergeRenderParts(parts, coverage);
  RenderResult r = mergedResult(parts, sums, coverage);

  const ExrImage& first = parts.front().image;
  out.workingSpace =
      attribute(first, "prisme:workingSpace") == workingSpaceName(WorkingSpace::AcesCg)
          ? WorkingSpace::AcesCg
          : WorkingSpace::Rec709;
  out.xyzChannels = first.findChannel("X") >= 0;
  out.spectralChannels = sums.spectralChannels > 0;
  out.plan = attribute(first, "prisme:plan");
  SceneDescription scene;
  scene.file = attribute(first, "prisme:scene");
  ExrImage exr = makeExr(r, scene, out);
  exr.stringAttributes["prisme:mergedFrom"] = coverageLine(parts, coverage);
  if (!coverage.complete())
    exr.stringAttributes["prisme:partial"] = "partial merge: " + listMissing(coverage) + " missing";
  std::optional<DisplayImage> png;
  if (!paths.png.empty())
    png = DisplayImage{makeDisplayImage(r, ocio, out),
                       r.film.width(),
                       r.film.height(),
                       {{"Software", "prisme " PRISME_VERSION}, {"Source", scene.file}}};
  writeRenderFiles(paths.exr, &exr, paths.png, png ? &*png : nullptr);
  std::cout << "merged " << coverageLine(parts, coverage) << " (" << r.film.width() << "x"
            << r.film.height() << ", " << r.representation << ", " << r.spp << " spp, "
            << formatDuration(r.seconds) << " of render time in all) into "
            << (paths.png.empty() ? paths.exr : paths.exr + " and " + paths.png) << "\n";
  if (!coverage.complete())
    std::cerr << "prisme: warning: partial merge: " << listMissing(coverage) << " missing\n";
  if (r.stats.nonFiniteSamples > 0)
    std::cerr << "prisme: warning: " << r.stats.nonFiniteSamples
              << " samples were NaN or infinite and were dropped\n";
}

void runStatus(const std::vector<std::string>& paths) {
  const std::vector<RenderPart> parts = readParts(paths);
  const PartCoverage coverage = checkRenderParts(parts);
  for (const RenderPart& p : parts)
    std::cout << p.path << ": "
              << (p.shard.kind == ShardKind::Tiles
                      ? "tile shard " + std::to_string(p.shard.index) + "/" +
                            std::to_string(p.shard.count)
                      : "samples " + std::to_string(p.sppFirst) + "-" + std::to_string(p.sppEnd))
              << "\n";
  std::cout << coverageLine(parts, coverage) << "; "
            << (coverage.complete() ? "complete" : "missing: " + listMissing(coverage)) << "\n"
            << std::flush;
  // Scripts test the status: 3 says a merge would be partial (1 stays for errors).
  if (!coverage.complete()) throw ExitRequest(3, "prisme: status: incomplete (exit status 3)");
}

}  // namespace

void addMergeCommands(CLI::App& app) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Combine the parts of a sharded render (prisme render --shard) into one image");
  cmd->add_option("parts", o->parts, "part EXR files")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "NAME.exr: the merged linear EXR")->required();
  CLI::Option* png = cmd->add_option(
      "--png", o->png, "display PNG beside the EXR (default: the EXR name with .png)");
  cmd->add_flag("--no-png", o->noPng, "write no display PNG")->excludes(png);
  cmd->add_flag("--partial", o->partial,
                "merge an incomplete set (missing tiles stay black, missing sample ranges "
                "lower the samples per pixel); the EXR header says what is missing");
  cmd->add_option("--ocio-config", o->ocioConfig,
                  "OpenColorIO config (default: $OCIO, else built in)");
  cmd->add_option("--display", o->display, "OCIO display for the PNG");
  cmd->add_option("--view", o->view, "OCIO view for the PNG");
  cmd->add_option("--exposure", o->exposure, "exposure in stops for the PNG")
      ->check(numberRange(-64.0, 64.0));
  cmd->callback([o] { runMerge(*o); });

  auto statusParts = std::make_shared<std::vector<std::string>>();
  CLI::App* status = app.add_subcommand(
      "status",
      "Say which parts of a sharded render are there and how much of it is done (exit status 0 "
      "when the set is complete, 3 when parts are missing)");
  status->add_option("parts", *statusParts, "part EXR files")->required()->check(CLI::ExistingFile);
  status->callback([statusParts] { runStatus(*statusParts); });
}

}  // namespace prisme::app
