#include "app/render_command.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "app/cli_support.h"
#include "app/interrupt.h"
#include "app/output_paths.h"
#include "core/format.h"
#include "core/input_files.h"
#include "image/render_output.h"
#include "image/render_parts.h"
#include "image/resume_data.h"
#include "integrators/integrator_registry.h"
#include "integrators/render_plan.h"
#include "integrators/scene_geometry.h"
#include "scene/pbrt/pbrt_import.h"
#include "scene/scene_effects.h"
#include "scene/scene_loader.h"
#include "spectral/representation_dispatch.h"
#include "textures/tile_cache.h"

namespace prisme::app {
namespace {

struct Options {
  std::string scene;
  std::string output;
  std::string png;
  std::string representation;
  std::string integrator;
  std::optional<int> spp;
  std::optional<uint64_t> seed;
  std::string sampler;  // empty: the scene's
  int threads = 0;
  bool xyz = false, spectral = false, reradiated = false, noPng = false, quiet = false;
  std::string workingSpace = "rec709";
  bool workingSpaceGiven = false;
  std::optional<std::string> ocioConfig;
  std::string display, view;
  float exposure = 0.0f;
  std::string resume;  // --resume: a partial EXR to continue
  double checkpointMinutes = 0.0;
  std::string shard;  // --shard I/N
  std::string shardBy = "tiles";
  // Texture texels held at most, in MB: a texture larger is tiled (TileCache).
  double textureMemoryMB = TileCache::kDefaultBudgetBytes / double(1 << 20);
};

// A shard writes one part for `prisme merge`: an EXR only, complete or not at all.
void checkShardOptions(Options& o) {
  if (o.shard.empty()) return;
  const auto refuse = [](const std::string& why) {
    return UsageError("prisme: error: --shard: " + why);
  };
  if (!o.resume.empty())
    throw refuse("a shard cannot --resume; a shard that stopped is simply rendered again");
  if (o.checkpointMinutes > 0.0)
    throw refuse("a shard writes its part only when complete; --checkpoint does not apply");
  if (o.reradiated) throw refuse("--reradiated is not kept in parts; render it in one process");
  if (!o.png.empty()) throw refuse("parts are EXR files for prisme merge; --png does not apply");
  std::string extension = std::filesystem::path(o.output).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".png")
    throw refuse("-o '" + o.output + "' names a PNG; a part is an EXR for prisme merge");
  if (o.output.empty()) {
    const RenderShard s = parseShard(o.shard, ShardKind::Tiles);
    o.output = std::filesystem::path(o.scene).stem().string() + ".part-" + std::to_string(s.index) +
               "-of-" + std::to_string(s.count) + ".exr";
  }
  o.noPng = true;
}

// The reradiated layer needs something that reradiates and a representation that carries
// it: anything else would be an all-zero layer that looks like a finding.
void checkReradiatedLayer(const SceneDescription& scene, const RepresentationSpec& spec,
                          const std::string& integrator) {
  bool defined = false, used = false;
  const std::vector<char> inUse = materialsInUse(scene);
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const MaterialDescription& m = scene.materials[i];
    const bool fluorescent = m.reradiation && !m.diagonalOnly;
    defined = defined || fluorescent;
    used = used || (fluorescent && inUse[i]);
  }
  if (!used)
    throw UsageError("prisme: error: --reradiated: " + scene.file +
                     (defined ? " defines a fluorescent material but no shape uses it"
                              : " has no fluorescent material") +
                     ", so nothing is reradiated");
  if (spec.kind != RepresentationSpec::Kind::Full && spec.kind != RepresentationSpec::Kind::Hero)
    throw UsageError("prisme: error: --reradiated: " + spec.name() +
                     " cannot carry fluorescence (choose full:STEP or hero:N with --repr)");
  const IntegratorInfo* info = findIntegrator(integrator);
  if (info && !(info->simulates & integrator_effects::kFluorescence))
    throw UsageError("prisme: error: --reradiated: the " + integrator +
                     " integrator renders fluorescent materials by their diagonal (no change of "
                     "wavelength), so nothing is reradiated (use --integrator path)");
}

// The partial render in `resumePath`, checked against this render: everything that decides
// the samples must be the same, or the continuation would not be the render asked for.
FilmSums loadResume(const std::string& resumePath, const SceneDescription& scene,
                    const std::string& representation, const std::string& integrator, uint64_t seed,
                    SamplerKind sampler, const std::string& digest, int& sppTarget, bool sppGiven,
                    bool reradiated, bool spectral, WorkingSpace workingSpace) {
  ResumeHeader h;
  ExrImage image;
  FilmSums sums;
  try {
    image = readExr(resumePath);
    sums = readResumeData(image, resumePath, h);
  } catch (const Error& e) {
    throw Error(std::string("prisme: error: --resume: ") + e.what());
  }
  const std::string where = "prisme: error: --resume '" + resumePath + "': ";
  if (image.stringAttributes.count("prisme:part"))
    throw Error(where + "it is one part of a sharded render; combine the parts with prisme merge");
  // The stored name may carry the wavelength range (full:5(300-830nm)); --repr takes the
  // part before it, and the scene decides the range.
  if (h.representation != representation)
    throw Error(where + "it was rendered in " + h.representation + ", this render is in " +
                representation + " (continue it with --repr " +
                h.representation.substr(0, h.representation.find('(')) + ")");
  if (h.reradiated != reradiated)
    throw Error(where + (h.reradiated ? "it holds a reradiated layer (continue it with "
                                        "--reradiated)"
                                      : "it holds no reradiated layer, so --reradiated cannot "
                                        "continue it (resume without --reradiated)"));
  // The output options the partial file was written with: resumed without them, the
  // finished file would silently lose its spectral channels or change its primaries.
  const int storedSpectral = [&] {
    auto it = image.stringAttributes.find("prisme:resumeSpectralChannels");
    return it == image.stringAttributes.end() ? 0 : std::atoi(it->second.c_str());
  }();
  if ((storedSpectral > 0) != spectral)
    throw Error(where + (storedSpectral > 0
                             ? "it holds " + std::to_string(storedSpectral) +
                                   " spectral channels (continue it with --spectral)"
                             : std::string("it holds no spectral channels, so --spectral cannot "
                                           "continue it (resume without --spectral)")));
  if (auto it = image.stringAttributes.find("prisme:workingSpace");
      it != image.stringAttributes.end() && it->second != workingSpaceName(workingSpace)) {
    const bool aces = it->second == workingSpaceName(WorkingSpace::AcesCg);
    throw Error(where + "its RGB is in " + it->second + ", this render writes " +
                workingSpaceName(workingSpace) + " (continue it with --working-space " +
                (aces ? "acescg" : "rec709") + ")");
  }
  // Samples of two integrators estimate different images (whitted has no indirect light):
  // their sum would be neither.
  if (!h.integrator.empty() && h.integrator != integrator)
    throw Error(where + "it was rendered with the " + h.integrator +
                " integrator, this render uses " + integrator + " (continue it with --integrator " +
                h.integrator + ")");
  if (h.seed != std::to_string(seed))
    throw Error(where + "it was rendered with seed " + h.seed + ", this render uses seed " +
                std::to_string(seed) + " (continue it with --seed " + h.seed + ")");
  if (h.sampler != samplerName(sampler))
    throw Error(
        where + "it was rendered with the " +
        (h.sampler.empty() ? std::string("sampler of an earlier prisme") : h.sampler + " sampler") +
        ", this render uses the " + std::string(samplerName(sampler)) + " sampler" +
        (h.sampler.empty() ? "" : " (continue it with --sampler " + h.sampler + ")"));
  if (h.sceneDigest != digest)
    throw Error(where + "the scene '" + scene.file +
                "' or a file it reads (mesh, texture, spectrum) is not as it was when the "
                "render started (digest " +
                digest + ", stored " + h.sceneDigest + ")");
  if (image.width != scene.camera.width || image.height != scene.camera.height)
    throw Error(where + "it is " + std::to_string(image.width) + "x" +
                std::to_string(image.height) + ", the scene renders " +
                std::to_string(scene.camera.width) + "x" + std::to_string(scene.camera.height));
  if (!sppGiven) sppTarget = h.sppTarget;
  if (h.sppDone >= sppTarget)
    throw Error(where + "it already has " + std::to_string(h.sppDone) +
                " samples per pixel; ask for more with --spp");
  return sums;
}

void run(Options o) {
  checkShardOptions(o);
  const std::optional<RenderShard> shard =
      o.shard.empty()
          ? std::nullopt
          : std::optional(parseShard(
                o.shard, o.shardBy == "samples" ? ShardKind::Samples : ShardKind::Tiles));
  // Every output problem that can be found is found here, before the scene is even loaded.
  RenderPathRequest request{o.scene, o.output, o.png, o.noPng, {}};
  if (o.xyz) request.exrOnlyOptions.push_back("--xyz");
  if (o.spectral) request.exrOnlyOptions.push_back("--spectral");
  if (o.reradiated) request.exrOnlyOptions.push_back("--reradiated");
  if (o.workingSpaceGiven) request.exrOnlyOptions.push_back("--working-space");
  RenderPaths paths = planRenderPaths(request);
  if (shard && paths.exr.empty())
    throw Error("prisme: error: --shard writes an EXR part for prisme merge; -o '" + o.output +
                "' names a PNG (use -o NAME.exr)");
  if (o.checkpointMinutes > 0.0 && paths.exr.empty())
    throw Error("prisme: error: --checkpoint writes a resumable EXR; -o '" + o.output +
                "' writes only a display PNG (use -o NAME.exr)");
  TileCache::textures().setBudget(static_cast<size_t>(o.textureMemoryMB * double(1 << 20)));
  std::vector<std::string> imported;  // located pbrt import warnings and notes
  SceneDescription scene =
      pbrt::isPbrtPath(o.scene) ? pbrt::loadScene(o.scene, imported) : loadScene(o.scene);
  for (const std::string& message : imported) std::cerr << message << "\n";
  // The files the scene reads (its textures, environment map, meshes, spectra) are inputs
  // as much as the scene file: an output under one of their names would destroy it.
  std::vector<std::string> sceneInputs;
  for (const auto& path : recordedInputFiles()) sceneInputs.push_back(path.string());
  if (!paths.exr.empty()) checkOutputFile(paths.exr, "-o", sceneInputs);
  if (!paths.png.empty()) checkOutputFile(paths.png, o.png.empty() ? "-o" : "--png", sceneInputs);
  for (const std::string& warning : scene.warnings)
    std::cerr << "prisme: warning: " << warning << "\n";
  // The plan decides what neither the command line nor the scene file names: the cheapest
  // integrator, representation and depth that simulate the scene's effects.
  const RenderPlan plan = planRender(scene, {o.integrator, o.representation});
  for (const std::string& w :
       {gouraudWarning(scene, plan.integrator), darknessWarning(scene, plan.integrator)})
    if (!w.empty()) std::cerr << "prisme: warning: " << w << "\n";
  if (plan.integrator != "local") scene.render.maxDepth = plan.maxDepth;
  RepresentationSpec spec = RepresentationSpec::parse(plan.representation);
  spec.uv = needsUvBins(scene, plan.integrator);  // as render() resolves it, for the name
  if (o.spectral && spec.kind != RepresentationSpec::Kind::Full)
    throw UsageError("prisme: error: --spectral needs a full:STEP representation; " + spec.name() +
                     " has no spectral channels (choose one with --repr full:5)");
  if (o.reradiated) checkReradiatedLayer(scene, spec, plan.integrator);
  OutputOptions out;
  out.workingSpace = o.workingSpace == "acescg" ? WorkingSpace::AcesCg : WorkingSpace::Rec709;
  out.xyzChannels = o.xyz;
  out.spectralChannels = o.spectral;
  out.reradiatedLayer = o.reradiated;
  out.exposure = o.exposure;
  out.display = o.display;
  out.view = o.view;
  // Check the display set-up before spending time on the render.
  DisplayTransform ocio = DisplayTransform::fromEnvironmentOr(o.ocioConfig);
  if (!paths.png.empty()) {
    std::string display = o.display.empty() ? ocio.defaultDisplay() : o.display;
    ocio.checkDisplayView(display, o.view.empty() ? ocio.defaultView(display) : o.view);
  }

  out.plan = planSummary(plan);
  RenderOptions ro;
  ro.representation = plan.representation;
  ro.integrator = plan.integrator;
  ro.spp = o.spp;
  ro.seed = o.seed;
  if (!o.sampler.empty()) ro.sampler = parseSamplerKind(o.sampler);
  ro.threads = o.threads;
  ro.progress = !o.quiet;
  ro.spectralChannels = o.spectral;
  ro.reradiatedLayer = o.reradiated;
  ro.shard = shard;
  if (shard && shard->kind == ShardKind::Samples &&
      ro.spp.value_or(scene.render.spp) < shard->count)
    throw Error("prisme: error: --shard " + o.shard +
                " --shard-by samples: " + std::to_string(ro.spp.value_or(scene.render.spp)) +
                " samples per pixel cannot be cut into " + std::to_string(shard->count) +
                " non-empty ranges (use fewer shards, more --spp, or --shard-by tiles)");
  if (const int tiles = RenderShard::tileCount(scene.camera.width, scene.camera.height);
      shard && shard->kind == ShardKind::Tiles && tiles < shard->count)
    throw Error("prisme: error: --shard " + o.shard + ": the " +
                std::to_string(scene.camera.width) + "x" + std::to_string(scene.camera.height) +
                " image has " + std::to_string(tiles) + " tiles of " + std::to_string(kRenderTile) +
                "x" + std::to_string(kRenderTile) + ", so " + std::to_string(shard->count - tiles) +
                " of " + std::to_string(shard->count) +
                " shards would have nothing to render (use at most " + std::to_string(tiles) +
                " shards, or --shard-by samples)");
  // The scene and every file it reads: a resume or a shard of an edited input is refused.
  // Hashing the inputs takes about 1.5 s per GB, so a render that may never write resume
  // data (no --resume, --shard or --checkpoint) pays it only if it is interrupted.
  const auto inputsDigest = [&] { return sceneDigest(o.scene, recordedInputFiles()); };
  const std::string digest =
      !o.resume.empty() || shard || o.checkpointMinutes > 0.0 ? inputsDigest() : std::string();
  std::optional<FilmSums> resumed;
  if (!o.resume.empty()) {
    int target = o.spp.value_or(scene.render.spp);
    resumed = loadResume(
        o.resume, scene, withRepresentation(spec, [](const auto& r) { return r.name(); }),
        plan.integrator, o.seed.value_or(scene.render.seed),
        ro.sampler.value_or(scene.render.sampler), digest, target, o.spp.has_value(), o.reradiated,
        o.spectral, o.workingSpace == "acescg" ? WorkingSpace::AcesCg : WorkingSpace::Rec709);
    ro.spp = target;
    ro.resume = &*resumed;
  }
  // Resumable EXR of a render so far, with its display PNG: a PNG of an earlier render left
  // beside it would show another image than the EXR holds.
  const auto writePartial = [&](const RenderResult& partial) {
    ExrImage image = makeExr(partial, scene, out);
    addResumeData(image, partial.sums, partial.sppTarget, digest.empty() ? inputsDigest() : digest);
    std::optional<DisplayImage> display;
    if (!paths.png.empty())
      display =
          DisplayImage{makeDisplayImage(partial, ocio, out),
                       partial.film.width(),
                       partial.film.height(),
                       {{"Software", "prisme " PRISME_VERSION},
                        {"Source", scene.file},
                        {"Comment", "partial render: " + std::to_string(partial.spp) + " of " +
                                        std::to_string(partial.sppTarget) + " spp"}}};
    writeRenderFiles(paths.exr, &image, paths.png, display ? &*display : nullptr);
  };
  if (o.checkpointMinutes > 0.0) {
    ro.checkpointSeconds = o.checkpointMinutes * 60.0;
    ro.onCheckpoint = [&](const RenderResult& partial) {
      try {
        writePartial(partial);
        if (!o.quiet)
          std::cerr << "\nprisme: checkpoint: " << partial.spp << " of " << partial.sppTarget
                    << " spp in " << paths.exr << "\n";
      } catch (const Error& e) {
        // A failed checkpoint costs only the protection it would have given.
        std::cerr << "\nprisme: warning: checkpoint not written: " << e.what() << "\n";
      }
    };
  }
  std::cout << planSummary(plan) << "\n" << std::flush;
  installInterruptHandlers();
  ro.cancel = &interruptSignal();
  if (!o.quiet)
    std::cerr << "prisme: rendering " << scene.file << " to " << ro.spp.value_or(scene.render.spp)
              << " spp (Ctrl-C stops and keeps the samples done so far)\n";
  SceneGeometry geometry(scene);
  RenderResult r = render(scene, geometry, ro);
  // Effects the plan found that this integrator and representation do not simulate, unless
  // the renderer already named them.
  for (Effect e : kAllEffects)
    if (plan.dropped.has(e) && r.droppedEffects.find(effectName(e)) == std::string::npos)
      r.droppedEffects += (r.droppedEffects.empty() ? "" : "; ") + std::string(effectName(e)) +
                          " (the scene calls for it)";
  if (!r.complete() && shard)
    throw ExitRequest(128 + interruptSignal().load(),
                      "prisme: interrupted; a shard writes its part only when complete: "
                      "nothing written (render the shard again)");
  if (!r.complete()) {
    const int signo = interruptSignal().load();
    // The options that decide the samples and the files written, as given: the
    // continuation must repeat them to finish the same render into the same files.
    std::vector<std::string> hint = {"prisme", "render", o.scene};
    const auto add = [&hint](std::initializer_list<std::string> words) {
      hint.insert(hint.end(), words);
    };
    if (!o.representation.empty()) add({"--repr", o.representation});
    if (!o.integrator.empty()) add({"--integrator", o.integrator});
    if (o.spp) add({"--spp", std::to_string(*o.spp)});
    if (o.seed) add({"--seed", std::to_string(*o.seed)});
    if (!o.sampler.empty()) add({"--sampler", o.sampler});
    if (o.reradiated) add({"--reradiated"});
    if (o.xyz) add({"--xyz"});
    if (o.spectral) add({"--spectral"});
    if (o.workingSpaceGiven) add({"--working-space", o.workingSpace});
    if (!o.png.empty()) add({"--png", o.png});
    if (o.noPng) add({"--no-png"});
    if (o.exposure != 0.0f) add({"--exposure", formatNumber(o.exposure)});
    if (o.ocioConfig) add({"--ocio-config", *o.ocioConfig});
    if (!o.display.empty()) add({"--display", o.display});
    if (!o.view.empty()) add({"--view", o.view});
    if (o.checkpointMinutes > 0.0) add({"--checkpoint", formatNumber(o.checkpointMinutes)});
    add({"--resume", paths.exr, "-o", paths.exr});
    std::string resumeHint;
    for (const std::string& w : hint) resumeHint += (resumeHint.empty() ? "" : " ") + shellWord(w);
    if (r.spp == (resumed ? resumed->sppDone : 0))
      throw ExitRequest(128 + signo,
                        "prisme: interrupted before a sample pass was complete; "
                        "nothing written, earlier files kept");
    if (paths.exr.empty())
      throw ExitRequest(128 + signo, "prisme: interrupted after " + std::to_string(r.spp) + " of " +
                                         std::to_string(r.sppTarget) +
                                         " spp; a PNG-only render keeps nothing");
    writePartial(r);
    throw ExitRequest(128 + signo, "prisme: interrupted after " + std::to_string(r.spp) + " of " +
                                       std::to_string(r.sppTarget) + " spp; wrote " + paths.exr +
                                       " (continue with: " + resumeHint + ")");
  }

  std::optional<ExrImage> exr;
  if (shard) {
    // A tile part keeps its own tiles only (image/render_parts.h).
    RenderResult part = r;
    if (shard->kind == ShardKind::Tiles) {
      part.sums = packTileShard(r.sums, *shard);
      part.film = part.sums.film();
    }
    exr = makeExr(part, scene, out);
    addResumeData(*exr, part.sums, r.sppTarget, digest);
    addPartAttributes(*exr, *shard, r.sppFirst, r.sppEnd, r.film.width(), r.film.height());
  } else if (!paths.exr.empty()) {
    exr = makeExr(r, scene, out);
  }
  std::optional<DisplayImage> png;
  if (!paths.png.empty())
    png = DisplayImage{makeDisplayImage(r, ocio, out),
                       r.film.width(),
                       r.film.height(),
                       {{"Software", "prisme " PRISME_VERSION}, {"Source", scene.file}}};
  writeRenderFiles(paths.exr, exr ? &*exr : nullptr, paths.png, png ? &*png : nullptr);
  // This run's samples only: a resumed render's earlier ones took earlier time.
  uint64_t pixels = static_cast<uint64_t>(r.film.width()) * r.film.height();
  if (shard) {
    pixels = 0;
    for (int y = 0; y < r.film.height(); ++y)
      for (int x = 0; x < r.film.width(); ++x) pixels += shard->ownsPixel(x, y, r.film.width());
  }
  uint64_t samples =
      pixels * static_cast<uint64_t>(r.spp - (resumed ? resumed->sppDone : r.sppFirst));
  // What this run added: a sample shard's range, a resumed render's new samples.
  std::string sppText = std::to_string(r.spp) + " spp";
  if (shard && shard->kind == ShardKind::Samples)
    sppText = "samples " + std::to_string(r.sppFirst) + "-" + std::to_string(r.sppEnd) + " of " +
              std::to_string(r.sppTarget) + " spp";
  else if (resumed)
    sppText += " (" + std::to_string(r.spp - resumed->sppDone) + " this run)";
  std::cout << "rendered " << scene.file << " (" << r.film.width() << "x" << r.film.height() << ", "
            << sppText << ", " << r.representation
            << (shard ? ", " + std::string(shardKindName(shard->kind)) + " shard " + o.shard : "")
            << ", " << r.integrator << ") in " << formatDuration(r.seconds) << ": "
            << formatRate(samples / r.seconds, "samples") << ", "
            << formatRate(static_cast<double>(r.stats.rays()) / r.seconds, "rays") << "\n";
  std::cout << "wrote "
            << (paths.exr.empty()   ? paths.png
                : paths.png.empty() ? paths.exr
                                    : paths.exr + " and " + paths.png)
            << "\n";
  const TileCacheStats tiles = TileCache::textures().stats();
  if (tiles.made > 0)
    std::cout << "texture tiles: " << tiles.made << " made (" << tiles.streamed
              << " finer ones streamed through), " << tiles.hits << " cache hits, " << tiles.waited
              << " waits for a tile another thread was making, " << tiles.evictions
              << " evicted, peak " << formatNumber(tiles.peakBytes / 1048576.0) << " MB of the "
              << formatNumber(tiles.budget / 1048576.0) << " MB --texture-memory\n";
  if (!r.droppedEffects.empty())
    std::cerr << "prisme: warning: " << r.representation << " with " << r.integrator << " drops "
              << r.droppedEffects << "\n";
  if (r.stats.nonFiniteSamples > 0)
    std::cerr << "prisme: warning: " << r.stats.nonFiniteSamples
              << " samples were NaN or infinite and were dropped\n";
  if (!r.meshReport.clean())
    std::cerr << "prisme: note: meshes: " << r.meshReport.summary() << "\n";
  // A signal during the final write: the files are complete, but the exit tells the truth.
  if (int signo = interruptSignal().load())
    throw ExitRequest(128 + signo, "prisme: interrupted after the render was complete");
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene to EXR (linear) and PNG (display)");
  cmd->add_option("scene", o->scene,
                  "scene file: prisme JSON, or pbrt-v4 (.pbrt, converted in memory)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output,
                  "NAME.exr: linear EXR and its display PNG; NAME.png: display PNG only "
                  "(default: <scene name>.exr)");
  CLI::Option* png = cmd->add_option(
      "--png", o->png, "display PNG beside the EXR (default: the EXR name with .png)");
  cmd->add_flag("--no-png", o->noPng, "write no display PNG beside the EXR")->excludes(png);
  cmd->add_option("-r,--repr", o->representation,
                  "rgb, meyer, hero:N or full:STEP (default: the scene's)")
      ->check(representationName());
  cmd->add_option("--integrator", o->integrator, integratorHelp())->check(integratorName());
  cmd->add_option("--spp", o->spp, "samples per pixel (default: the scene's)")
      ->check(intRange(1, 1 << 24));
  cmd->add_option("--seed", o->seed, "random seed (default: the scene's)")->check(seedRange());
  cmd->add_option("--sampler", o->sampler,
                  "where the random numbers come from: sobol (Owen-scrambled Sobol, stratified) "
                  "or independent (default: the scene's, else sobol)")
      ->check(CLI::IsMember({"sobol", "independent"}));
  cmd->add_option("-t,--threads", o->threads, "worker threads (default: all cores)")
      ->check(intRange(0, 1 << 16));
  cmd->add_flag("--xyz", o->xyz, "add X, Y, Z channels to the EXR");
  cmd->add_flag("--spectral", o->spectral, "add spectral channels S0.<nm> (full:STEP only)");
  cmd->add_flag("--reradiated", o->reradiated,
                "add the layer reradiated.R/G/B: the light fluorescence moved to another "
                "wavelength (full:STEP and hero:N)");
  CLI::Option* workingSpace =
      cmd->add_option("--working-space", o->workingSpace, "EXR RGB primaries: rec709 or acescg")
          ->check(CLI::IsMember({"rec709", "acescg"}))
          ->capture_default_str();
  cmd->add_option("--ocio-config", o->ocioConfig,
                  "OpenColorIO config (default: $OCIO, else built in)");
  cmd->add_option("--display", o->display, "OCIO display for the PNG");
  cmd->add_option("--view", o->view, "OCIO view for the PNG");
  // 2^64 already turns every pixel white; beyond +-126 stops the float scale overflows.
  cmd->add_option("--exposure", o->exposure, "exposure in stops for the PNG")
      ->check(numberRange(-64.0, 64.0));
  cmd->add_flag("-q,--quiet", o->quiet, "no progress bar");
  cmd->add_option("--resume", o->resume,
                  "continue the interrupted or checkpointed render in this EXR (same scene, "
                  "resolution, representation, integrator, sampler and seed) to --spp or its "
                  "original target")
      ->check(CLI::ExistingFile);
  cmd->add_option("--checkpoint", o->checkpointMinutes,
                  "write a resumable EXR of the render so far every MINUTES")
      ->check(positiveNumber());
  CLI::Option* shard = cmd->add_option(
      "--shard", o->shard, "render part I of N (counted from 0) into an EXR for prisme merge");
  cmd->add_option("--shard-by", o->shardBy,
                  "how --shard cuts the render: tiles (each pixel in one part; merges bit for "
                  "bit) or samples (each part a range of sample indices of every pixel)")
      ->check(CLI::IsMember({"tiles", "samples"}))
      ->capture_default_str()
      ->needs(shard);
  cmd->add_option("--texture-memory", o->textureMemoryMB,
                  "MB of texture texels held in memory: a texture larger is read in tiles on "
                  "demand, kept in a cache of this size")
      ->check(numberRange(1.0, 1048576.0))
      ->capture_default_str();
  cmd->callback([o, workingSpace] {
    o->workingSpaceGiven = workingSpace->count() > 0;
    run(*o);
  });
}

}  // namespace prisme::app
