#include "app/render_command.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "app/cli_support.h"
#include "app/output_paths.h"
#include "core/format.h"
#include "image/render_output.h"
#include "integrators/scene_geometry.h"
#include "scene/scene_loader.h"
#include "spectral/representation_dispatch.h"

namespace prisme::app {
namespace {

struct Options {
  std::string scene;
  std::string output;
  std::string png;
  std::string representation;
  std::optional<int> spp;
  std::optional<uint64_t> seed;
  int threads = 0;
  bool xyz = false, spectral = false, noPng = false, quiet = false;
  std::string workingSpace = "rec709";
  bool workingSpaceGiven = false;
  std::optional<std::string> ocioConfig;
  std::string display, view;
  float exposure = 0.0f;
};

void run(const Options& o) {
  // Every output problem that can be found is found here, before the scene is even loaded.
  RenderPathRequest request{o.scene, o.output, o.png, o.noPng, {}};
  if (o.xyz) request.exrOnlyOptions.push_back("--xyz");
  if (o.spectral) request.exrOnlyOptions.push_back("--spectral");
  if (o.workingSpaceGiven) request.exrOnlyOptions.push_back("--working-space");
  RenderPaths paths = planRenderPaths(request);
  SceneDescription scene = loadScene(o.scene);
  for (const std::string& warning : scene.warnings)
    std::cerr << "prisme: warning: " << warning << "\n";
  RepresentationSpec spec = RepresentationSpec::parse(
      o.representation.empty() ? scene.render.representation : o.representation);
  if (o.spectral && spec.kind != RepresentationSpec::Kind::Full)
    throw Error("prisme: error: --spectral needs a full:STEP representation; " + spec.name() +
                " has no spectral channels (choose one with --repr full:5)");
  OutputOptions out;
  out.workingSpace = o.workingSpace == "acescg" ? WorkingSpace::AcesCg : WorkingSpace::Rec709;
  out.xyzChannels = o.xyz;
  out.spectralChannels = o.spectral;
  out.exposure = o.exposure;
  out.display = o.display;
  out.view = o.view;
  // Check the display set-up before spending time on the render.
  DisplayTransform ocio = DisplayTransform::fromEnvironmentOr(o.ocioConfig);
  if (!paths.png.empty()) {
    std::string display = o.display.empty() ? ocio.defaultDisplay() : o.display;
    ocio.checkDisplayView(display, o.view.empty() ? ocio.defaultView(display) : o.view);
  }

  RenderOptions ro;
  ro.representation = o.representation;
  ro.spp = o.spp;
  ro.seed = o.seed;
  ro.threads = o.threads;
  ro.progress = !o.quiet;
  ro.spectralChannels = o.spectral;
  SceneGeometry geometry(scene);
  RenderResult r = render(scene, geometry, ro);

  std::optional<ExrImage> exr;
  if (!paths.exr.empty()) exr = makeExr(r, scene, out);
  std::optional<DisplayImage> png;
  if (!paths.png.empty())
    png = DisplayImage{makeDisplayImage(r, ocio, out),
                       r.film.width(),
                       r.film.height(),
                       {{"Software", "prisme " PRISME_VERSION}, {"Source", scene.file}}};
  writeRenderFiles(paths.exr, exr ? &*exr : nullptr, paths.png, png ? &*png : nullptr);
  uint64_t samples = static_cast<uint64_t>(r.film.width()) * r.film.height() * r.spp;
  std::cout << "rendered " << scene.file << " (" << r.film.width() << "x" << r.film.height() << ", "
            << r.spp << " spp, " << r.representation << ") in " << formatDuration(r.seconds) << ": "
            << formatRate(samples / r.seconds, "samples") << ", "
            << formatRate(static_cast<double>(r.stats.rays()) / r.seconds, "rays") << "\n";
  std::cout << "wrote "
            << (paths.exr.empty()   ? paths.png
                : paths.png.empty() ? paths.exr
                                    : paths.exr + " and " + paths.png)
            << "\n";
  if (!r.droppedEffects.empty())
    std::cerr << "prisme: warning: " << r.representation << " drops " << r.droppedEffects << "\n";
  if (r.stats.nonFiniteSamples > 0)
    std::cerr << "prisme: warning: " << r.stats.nonFiniteSamples
              << " samples were NaN or infinite and were dropped\n";
  if (!r.meshReport.clean())
    std::cerr << "prisme: note: meshes: " << r.meshReport.summary() << "\n";
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene to EXR (linear) and PNG (display)");
  cmd->add_option("scene", o->scene, "scene JSON file")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output,
                  "NAME.exr: linear EXR and its display PNG; NAME.png: display PNG only "
                  "(default: <scene name>.exr)");
  CLI::Option* png = cmd->add_option(
      "--png", o->png, "display PNG beside the EXR (default: the EXR name with .png)");
  cmd->add_flag("--no-png", o->noPng, "write no display PNG beside the EXR")->excludes(png);
  cmd->add_option("-r,--repr", o->representation,
                  "rgb, meyer, hero:N or full:STEP (default: the scene's)");
  cmd->add_option("--spp", o->spp, "samples per pixel (default: the scene's)")
      ->check(intRange(1, 1 << 24));
  cmd->add_option("--seed", o->seed, "random seed (default: the scene's)");
  cmd->add_option("-t,--threads", o->threads, "worker threads (default: all cores)")
      ->check(intRange(0, 1 << 16));
  cmd->add_flag("--xyz", o->xyz, "add X, Y, Z channels to the EXR");
  cmd->add_flag("--spectral", o->spectral, "add spectral channels S0.<nm> (full:STEP only)");
  CLI::Option* workingSpace =
      cmd->add_option("--working-space", o->workingSpace, "EXR RGB primaries: rec709 or acescg")
          ->check(CLI::IsMember({"rec709", "acescg"}))
          ->capture_default_str();
  cmd->add_option("--ocio-config", o->ocioConfig,
                  "OpenColorIO config (default: $OCIO, else built in)");
  cmd->add_option("--display", o->display, "OCIO display for the PNG");
  cmd->add_option("--view", o->view, "OCIO view for the PNG");
  cmd->add_option("--exposure", o->exposure, "exposure in stops for the PNG");
  cmd->add_flag("-q,--quiet", o->quiet, "no progress bar");
  cmd->callback([o, workingSpace] {
    o->workingSpaceGiven = workingSpace->count() > 0;
    run(*o);
  });
}

}  // namespace prisme::app
