#include "app/render_command.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "image/png_io.h"
#include "image/render_output.h"
#include "integrators/scene_geometry.h"
#include "scene/scene_loader.h"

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
  std::optional<std::string> ocioConfig;
  std::string display, view;
  float exposure = 0.0f;
};

void run(const Options& o) {
  SceneDescription scene = loadScene(o.scene);
  OutputOptions out;
  out.workingSpace = o.workingSpace == "acescg" ? WorkingSpace::AcesCg : WorkingSpace::Rec709;
  out.xyzChannels = o.xyz;
  out.spectralChannels = o.spectral;
  out.exposure = o.exposure;
  out.display = o.display;
  out.view = o.view;
  std::string exrPath =
      o.output.empty() ? std::filesystem::path(o.scene).stem().string() + ".exr" : o.output;
  std::string pngPath =
      o.png.empty() ? std::filesystem::path(exrPath).replace_extension(".png").string() : o.png;
  // Check the display set-up before spending time on the render.
  DisplayTransform ocio = DisplayTransform::fromEnvironmentOr(o.ocioConfig);
  if (!o.noPng) {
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
  if (o.spectral && r.film.spectralChannels() == 0)
    std::cerr << "prisme: note: --spectral needs a full:STEP representation; " << r.representation
              << " writes no spectral channels\n";

  std::vector<uint8_t> pixels;
  if (!o.noPng) pixels = makeDisplayImage(r, ocio, out);
  writeExr(exrPath, makeExr(r, scene, out));
  if (!o.noPng) {
    try {
      writePng8(pngPath, pixels.data(), r.film.width(), r.film.height(),
                {{"Software", "prisme " PRISME_VERSION}, {"Source", scene.file}});
    } catch (...) {
      std::filesystem::remove(exrPath);  // all or nothing
      throw;
    }
  }
  uint64_t samples = static_cast<uint64_t>(r.film.width()) * r.film.height() * r.spp;
  std::cout << "rendered " << scene.file << " (" << r.film.width() << "x" << r.film.height() << ", "
            << r.spp << " spp, " << r.representation << ") in " << r.seconds
            << " s: " << samples / r.seconds << " samples/s, " << r.stats.rays() / r.seconds
            << " rays/s\n";
  std::cout << "wrote " << exrPath << (o.noPng ? "" : " and " + pngPath) << "\n";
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
  cmd->add_option("-o,--output", o->output, "EXR file (default: <scene name>.exr)");
  cmd->add_option("--png", o->png, "PNG file (default: the EXR name with .png)");
  cmd->add_flag("--no-png", o->noPng, "write no PNG");
  cmd->add_option("-r,--repr", o->representation,
                  "rgb, meyer, hero:N or full:STEP (default: the scene's)");
  cmd->add_option("--spp", o->spp, "samples per pixel (default: the scene's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", o->seed, "random seed (default: the scene's)");
  cmd->add_option("-t,--threads", o->threads, "worker threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--xyz", o->xyz, "add X, Y, Z channels to the EXR");
  cmd->add_flag("--spectral", o->spectral, "add spectral channels S0.<nm> (full:STEP only)");
  cmd->add_option("--working-space", o->workingSpace, "EXR RGB primaries: rec709 or acescg")
      ->check(CLI::IsMember({"rec709", "acescg"}))
      ->capture_default_str();
  cmd->add_option("--ocio-config", o->ocioConfig,
                  "OpenColorIO config (default: $OCIO, else built in)");
  cmd->add_option("--display", o->display, "OCIO display for the PNG");
  cmd->add_option("--view", o->view, "OCIO view for the PNG");
  cmd->add_option("--exposure", o->exposure, "exposure in stops for the PNG");
  cmd->add_flag("-q,--quiet", o->quiet, "no progress bar");
  cmd->callback([o] { run(*o); });
}

}  // namespace prisme::app
