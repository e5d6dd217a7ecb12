#include "analysis/compare.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include "analysis/compare_outputs.h"
#include "analysis/compare_render.h"
#include "core/error.h"
#include "core/file_text.h"
#include "core/input_files.h"
#include "image/exr_io.h"
#include "image/resume_data.h"
#include "scene/pbrt/pbrt_import.h"
#include "scene/scene_loader.h"

namespace fs = std::filesystem;

namespace prisme::analysis {
namespace {

std::string readText(const std::string& path) {
  FileText file = readFileText(path);
  if (!file.problem.empty()) throw Error("cannot read scene '" + path + "': " + file.problem);
  return std::move(file.text);
}

// Reference halves from the cache, or rendered (and cached).
void obtainReference(const CompareOptions& o, const RenderContext& ctx,
                     const std::string& sceneText, const std::string& inputsDigest,
                     const std::string& dir, SceneComparison& c, HalfPair& halves,
                     std::ostream& log) {
  int spp =
      o.referenceSpp
          ? *o.referenceSpp
          : (o.timeBudget ? 256
                          : std::max(64, 4 * powerOfTwoSpp(o.spp.value_or(ctx.scene.render.spp))));
  spp = std::max(2, spp / 2 * 2);
  ReferenceKey key{sceneText,
                   o.reference,
                   spp,
                   ctx.seed,
                   c.width,
                   c.height,
                   std::string(samplerName(ctx.scene.render.sampler)),
                   inputsDigest};
  c.reference.representation = o.reference;
  c.reference.spp = spp;
  std::string path = referenceCachePath(
      o.cacheDir.empty() ? (fs::path(dir) / ".cache").string() : o.cacheDir, key);
  std::optional<CachedReference> ref;
  if (!o.noCache) ref = loadReference(path, key);
  if (ref) {
    c.reference.cached = true;
    log << "  reference " << o.reference << " at " << spp << " spp from " << path << "\n";
  } else {
    log << "  reference " << o.reference << " at " << spp << " spp: rendering\n";
    ref = renderReference(ctx, o.reference, spp);
    if (!o.noCache) storeReference(path, key, *ref);
  }
  if (!o.noCache) c.reference.cacheFile = path;
  c.reference.seconds = ref->seconds;
  halves = std::move(ref->halves);
}

// A reference read from a file must be a finished render of this scene: a partial one is
// noisier than the error it would measure, another scene's image measures nothing.
void checkReferenceExr(const std::string& path, const std::string& scenePath) {
  const ExrImage exr = readExr(path);
  const auto attribute = [&](const char* name) {
    auto it = exr.stringAttributes.find(name);
    return it == exr.stringAttributes.end() ? std::string() : it->second;
  };
  const std::string where = "prisme: error: --reference-exr '" + path + "': ";
  // A shard's part is resumable too, but is finished by merging, not by --resume.
  if (!attribute("prisme:part").empty())
    throw Error(where + "it is one part of a sharded render; combine the parts with prisme merge");
  if (attribute("prisme:resumable") == "yes")
    throw Error(where + "it is a partial render (" + attribute("prisme:spp") + " of " +
                attribute("prisme:sppTarget") +
                " spp); finish it with prisme render --resume first");
  const std::string stored = attribute("prisme:scene");
  std::error_code ec;
  if (!stored.empty() && fs::is_regular_file(stored, ec) &&
      !fs::equivalent(stored, scenePath, ec) && fileDigest(stored) != fileDigest(scenePath))
    throw Error(where + "it was rendered from '" + stored + "', not from '" + scenePath + "'");
}

SceneComparison compareScene(const CompareOptions& o, const std::string& scenePath,
                             const std::string& dir, std::ostream& log) {
  // A pbrt-v4 scene is compared through the JSON it converts to, which is also what keys
  // the reference cache.
  std::string text;
  SceneDescription scene;
  InputFileCollector inputs;  // what this scene reads, for the reference cache's key
  if (pbrt::isPbrtPath(scenePath)) {
    pbrt::Conversion conversion = pbrt::convertFile(scenePath, scenePath + ".json");
    for (const std::string& m : conversion.warnings) log << m << "\n";
    text = conversion.json;
    scene = parseScene(text, scenePath + ".json");
    scene.file = scenePath;
  } else {
    text = readText(scenePath);
    scene = parseScene(text, scenePath);
  }
  if (o.width) {
    double aspect = static_cast<double>(scene.camera.height) / scene.camera.width;
    scene.camera.width = *o.width;
    scene.camera.height = std::max(1, static_cast<int>(std::lround(*o.width * aspect)));
  }
  SceneComparison c;
  c.scenePath = scenePath;
  c.name = fs::path(scenePath).stem().string();
  c.width = scene.camera.width;
  c.height = scene.camera.height;
  c.seed = o.seed.value_or(scene.render.seed);
  c.timeBudget = o.timeBudget;
  log << c.name << " (" << c.width << "x" << c.height << ")\n";

  SceneGeometry geometry(scene);
  RenderContext ctx{scene, geometry, c.seed, o.threads};
  HalfPair refHalves;
  if (!o.referenceExr.empty()) {
    checkReferenceExr(o.referenceExr, scenePath);
    c.referenceImage = readXyzExr(o.referenceExr);
    if (c.referenceImage.width != c.width || c.referenceImage.height != c.height)
      throw Error("reference '" + o.referenceExr + "' is " +
                  std::to_string(c.referenceImage.width) + "x" +
                  std::to_string(c.referenceImage.height) + ", the scene renders at " +
                  std::to_string(c.width) + "x" + std::to_string(c.height));
    c.reference.representation = o.referenceExr;
    c.reference.fromFile = true;
  } else {
    obtainReference(o, ctx, text, contentDigest(inputs.files()), dir, c, refHalves, log);
    c.referenceImage = refHalves.mean();
  }
  c.whiteGiven = o.whiteY.has_value();
  c.whiteFallback = !c.whiteGiven && whiteLuminanceFallsBack(c.referenceImage);
  c.whiteY = o.whiteY ? *o.whiteY : whiteLuminance(c.referenceImage);
  c.white = chooseWhite(o.whitePoint, &scene);
  Vec3d white = labWhite(c.whiteY, c.white.xyz);
  SplitReference splitRef =
      makeSplitReference(c.referenceImage, white, c.reference.fromFile ? nullptr : &refHalves);
  c.reference.noiseRms = splitRef.noiseRms();

  SweepTarget target;
  if (o.timeBudget)
    target.timeBudget = o.timeBudget;
  else
    target.spp = powerOfTwoSpp(o.spp.value_or(scene.render.spp));
  std::vector<std::string> samplers = o.samplers;
  if (samplers.empty()) samplers.push_back(std::string(samplerName(scene.render.sampler)));
  for (const std::string& r : o.representations)
    for (const std::string& s : samplers) {
      std::optional<SamplerKind> kind = parseSamplerKind(s);
      if (!kind) throw Error("unknown sampler '" + s + "' (known: " + kSamplerNames + ")");
      c.reprs.push_back(renderSweep(ctx, r, *kind, target, splitRef, log));
      if (samplers.size() > 1) c.reprs.back().name += " " + s;
    }
  writeSceneOutputs(c, dir, o);
  return c;
}

}  // namespace

std::string fileSafe(const std::string& name) {
  std::string s;
  for (char ch : name) {
    const bool safe = std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '.';
    if (safe)
      s += ch;
    else if (!s.empty() && s.back() != '_')
      s += '_';  // one '_' for a run of other characters
  }
  while (!s.empty() && s.back() == '_') s.pop_back();
  return s;
}

std::optional<double> errorAtTime(const ReprComparison& r, double t) {
  const auto& s = r.sweep;
  for (size_t i = 0; i < s.size(); ++i) {
    if (std::abs(s[i].seconds - t) <= 1e-9 * t) return s[i].error.total.mean;
    if (i + 1 < s.size() && s[i].seconds < t && t < s[i + 1].seconds) {
      double f = std::log(t / s[i].seconds) / std::log(s[i + 1].seconds / s[i].seconds);
      double a = std::max(s[i].error.total.mean, 1e-9),
             b = std::max(s[i + 1].error.total.mean, 1e-9);
      return std::exp(std::log(a) + f * (std::log(b) - std::log(a)));
    }
  }
  return std::nullopt;
}

std::optional<double> equalTimePoint(const SceneComparison& c) {
  if (c.reprs.empty()) return std::nullopt;
  if (c.timeBudget) return *c.timeBudget;
  // The smallest time every sweep has reached, if no sweep ends before it.
  double start = 0.0, end = 1e300;
  for (const ReprComparison& r : c.reprs) {
    start = std::max(start, r.sweep.front().seconds);
    end = std::min(end, r.last().seconds);
  }
  return start <= end ? std::optional<double>(end) : std::nullopt;
}

std::vector<SceneComparison> runCompare(const CompareOptions& o, std::ostream& log) {
  if (o.scenes.empty()) throw Error("compare: no scene given");
  if (o.representations.empty()) throw Error("compare: no representation given");
  std::vector<SceneComparison> all;
  // The output directories, each named in a plain message when it cannot be made (the
  // library's own names the call and both paths).
  const auto makeDirectory = [](const std::string& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
      throw Error("compare: cannot create the output directory '" + dir +
                  "': " + (ec ? ec.message() : std::string("a file of that name is in the way")));
  };
  makeDirectory(o.outputDir);
  for (const std::string& scene : o.scenes) {
    std::string dir = o.scenes.size() == 1
                          ? o.outputDir
                          : (fs::path(o.outputDir) / fs::path(scene).stem()).string();
    makeDirectory(dir);
    all.push_back(compareScene(o, scene, dir, log));
  }
  if (all.size() > 1) writeSummaryOutputs(all, o.outputDir);
  log << "wrote " << o.outputDir << "\n";
  return all;
}

}  // namespace prisme::analysis
