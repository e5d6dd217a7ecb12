#include "app/plan_command.h"

#include <iostream>

#include "app/cli_support.h"
#include "integrators/render_plan.h"
#include "scene/pbrt/pbrt_import.h"
#include "scene/scene_loader.h"

namespace prisme::app {
namespace {

struct Options {
  std::string scene, representation, integrator;
};

void run(const Options& o) {
  std::vector<std::string> imported;
  SceneDescription scene =
      pbrt::isPbrtPath(o.scene) ? pbrt::loadScene(o.scene, imported) : loadScene(o.scene);
  for (const std::string& message : imported) std::cerr << message << "\n";
  // The scene's own warnings as a render prints them: a plan is where a user checks a scene.
  for (const std::string& warning : scene.warnings)
    std::cerr << "prisme: warning: " << warning << "\n";
  RenderPlan plan = planRender(scene, {o.integrator, o.representation});
  for (const std::string& w :
       {gouraudWarning(scene, plan.integrator), darknessWarning(scene, plan.integrator)})
    if (!w.empty()) std::cerr << "prisme: warning: " << w << "\n";
  std::cout << o.scene << "\n" << planReport(plan);
}

}  // namespace

void addPlanCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "What a render of SCENE would simulate and with what, without rendering");
  cmd->add_option("scene", o->scene, "scene file: prisme JSON, or pbrt-v4 (.pbrt)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-r,--repr", o->representation, "representation the render would be given")
      ->check(representationName());
  cmd->add_option("--integrator", o->integrator, "integrator the render would be given")
      ->check(integratorName());
  cmd->callback([o] { run(*o); });
}

}  // namespace prisme::app
