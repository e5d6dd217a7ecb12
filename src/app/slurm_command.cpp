#include "app/slurm_command.h"

#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/cli_support.h"
#include "app/output_paths.h"
#include "core/error.h"
#include "integrators/render_plan.h"
#include "integrators/render_shard.h"
#include "scene/pbrt/pbrt_import.h"
#include "scene/scene_loader.h"
#include "spectral/representation_dispatch.h"

namespace prisme::app {
namespace {

namespace fs = std::filesystem;

struct SlurmOptions {
  std::string scene, output, partsDir, prisme;
  int shards = 4;
  std::string shardBy = "tiles";
  std::optional<int> spp;
  std::optional<uint64_t> seed;
  std::string representation, integrator, sampler;
  bool xyz = false, spectral = false;
  int cpusPerTask = 0;
  std::string partition, timeLimit;
};

std::string absolute(const std::string& path) {
  return fs::absolute(path).lexically_normal();
}

// A job name from the output's stem: Slurm shows it in squeue, where only plain characters
// read well.
std::string jobName(const std::string& output) {
  std::string name = fs::path(output).stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  return name;
}

// The two job scripts are saved in the parts directory, so a failed task can be submitted
// again as it was (sbatch --array=I PARTS/shards.sbatch).
std::string script(const SlurmOptions& o) {
  const std::string n = std::to_string(o.shards);
  const std::string name = jobName(o.output);
  const std::string exe =
      shellQuoted(o.prisme.empty() ? fs::canonical("/proc/self/exe").string() : absolute(o.prisme));
  const std::string parts = absolute(o.partsDir.empty() ? o.output + ".parts" : o.partsDir);
  const std::string output = absolute(o.output);
  std::string render = "render " + shellQuoted(absolute(o.scene)) +
                       " --shard \"${SLURM_ARRAY_TASK_ID}/" + n + "\" --shard-by " + o.shardBy +
                       " -q";
  if (o.cpusPerTask > 0) render += " --threads \"${SLURM_CPUS_PER_TASK:-0}\"";
  if (o.spp) render += " --spp " + std::to_string(*o.spp);
  if (o.seed) render += " --seed " + std::to_string(*o.seed);
  if (!o.representation.empty()) render += " --repr " + shellQuoted(o.representation);
  if (!o.integrator.empty()) render += " --integrator " + shellQuoted(o.integrator);
  if (!o.sampler.empty()) render += " --sampler " + o.sampler;
  if (o.xyz) render += " --xyz";
  if (o.spectral) render += " --spectral";
  render += " -o " + shellQuoted(parts) + "/part-\"${SLURM_ARRAY_TASK_ID}\"-of-" + n + ".exr";
  std::string options;
  if (o.cpusPerTask > 0)
    options += "#SBATCH --cpus-per-task=" + std::to_string(o.cpusPerTask) + "\n";
  if (!o.partition.empty()) options += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.timeLimit.empty()) options += "#SBATCH --time=" + o.timeLimit + "\n";
  const std::string shardsFile = shellQuoted(parts + "/shards.sbatch");
  const std::string mergeFile = shellQuoted(parts + "/merge.sbatch");

  std::ostringstream s;
  s << "#!/usr/bin/env bash\n"
    << "# A sharded prisme render on Slurm, written by `prisme slurm-script` (prisme "
    << PRISME_VERSION << ").\n"
    << "# Run it with bash on a submit host (not with sbatch): it saves two job scripts in\n"
    << "# " << parts << "\n"
    << "# and submits them: shards.sbatch, a job array of " << n
    << " tasks, each rendering one part\n"
    << "# (prisme render --shard I/" << n << " --shard-by " << o.shardBy
    << "), and merge.sbatch, a merge job that starts when\n"
    << "# every task has succeeded. A task that failed is rendered again with\n"
    << "#   sbatch --array=I " << shardsFile << "\n"
    << "# and the merge then run with `sbatch " << mergeFile << "` or by hand:\n"
    << "#   prisme merge " << shellQuoted(parts) << "/part-*-of-" << n << ".exr -o "
    << shellQuoted(output) << "\n"
    << "set -euo pipefail\n"
    << "mkdir -p " << shellQuoted(parts) << "\n"
    << "cat > " << shardsFile << " <<'PRISME_SHARDS'\n"
    << "#!/usr/bin/env bash\n"
    << "#SBATCH --job-name=prisme-" << name << "\n"
    << "#SBATCH --array=0-" << o.shards - 1 << "\n"
    << "#SBATCH --output=" << parts << "/shard-%a.log\n"
    << options << "exec " << exe << " " << render << "\n"
    << "PRISME_SHARDS\n"
    << "cat > " << mergeFile << " <<'PRISME_MERGE'\n"
    << "#!/usr/bin/env bash\n"
    << "#SBATCH --job-name=prisme-" << name << "-merge\n"
    << "#SBATCH --output=" << parts << "/merge.log\n"
    << (o.partition.empty() ? "" : "#SBATCH --partition=" + o.partition + "\n") << "exec " << exe
    << " merge " << shellQuoted(parts) << "/part-*-of-" << n << ".exr -o " << shellQuoted(output)
    << "\n"
    << "PRISME_MERGE\n"
    << "shards=$(sbatch --parsable " << shardsFile << ")\n"
    << "shards=${shards%%;*}  # --parsable prints JOBID or JOBID;CLUSTER\n"
    << "merge=$(sbatch --parsable --dependency=afterok:\"${shards}\" " << mergeFile << ")\n"
    << "echo \"prisme: " << n << " shards: job ${shards}; merge: job ${merge%%;*} -> \""
    << shellQuoted(output) << "\n";
  return s.str();
}

// Text that goes on a #SBATCH line: sbatch splits those lines at white space and reads '%'
// in file names as a pattern (%a, %j), and a line break would end the line.
void checkSbatchText(const std::string& option, const std::string& value, bool path,
                     const std::string& hint = "") {
  for (char c : value) {
    const bool bad = std::isspace(static_cast<unsigned char>(c)) ||
                     std::iscntrl(static_cast<unsigned char>(c)) || c == '"' || c == '\'' ||
                     c == '\\' || (path && c == '%');
    if (bad)
      throw Error("prisme: error: " + option + " '" + value + "': a #SBATCH line cannot hold " +
                  (path ? "a path with spaces, quotes, backslashes or '%' (Slurm's file-name "
                          "patterns)"
                        : "spaces, quotes or backslashes") +
                  hint);
  }
}

// A path the script quotes for the shell: quoting keeps spaces and quotes, but a line break
// would end a comment line or, on a line of its own equal to a here-document's delimiter,
// the job script it is in, and what followed would run on the submit host.
void checkScriptPath(const std::string& option, const std::string& value) {
  for (char c : value)
    if (std::iscntrl(static_cast<unsigned char>(c)))
      throw Error("prisme: error: " + option + " '" + value +
                  "': the job scripts cannot hold a path with a line break or another control "
                  "character");
}

void run(const SlurmOptions& o) {
  // Everything that would fail on the cluster fails here, before anything is submitted.
  if (!fs::path(o.output).has_extension() ||
      imageKind(o.output, "-o", {ImageKind::Exr}) != ImageKind::Exr)
    throw Error("prisme: error: -o '" + o.output + "': the merged image is an EXR");
  checkScriptPath("-o", o.output);
  checkScriptPath("the scene", o.scene);
  checkScriptPath("--prisme", o.prisme);
  checkOutputFile(o.output, "-o", {o.scene});
  checkSbatchText(o.partsDir.empty() ? "the parts directory (-o NAME.exr.parts)" : "--parts-dir",
                  absolute(o.partsDir.empty() ? o.output + ".parts" : o.partsDir), true,
                  "; choose a --parts-dir without them");
  checkOutputDirectory(
      absolute(o.partsDir.empty() ? o.output + ".parts" : o.partsDir),
      o.partsDir.empty() ? "the parts directory (-o NAME.exr.parts)" : "--parts-dir");
  checkSbatchText("--partition", o.partition, false);
  checkSbatchText("--time", o.timeLimit, false);
  // Each task renders the scene file itself (a .pbrt is converted on the task); it is read
  // here for its sample count and so that an error shows before anything is submitted.
  std::vector<std::string> imported;
  SceneDescription scene =
      pbrt::isPbrtPath(o.scene) ? pbrt::loadScene(o.scene, imported) : loadScene(o.scene);
  // The representation and integrator the tasks will use, as prisme render decides them.
  const RenderPlan plan = planRender(scene, {o.integrator, o.representation});
  if (o.spectral &&
      RepresentationSpec::parse(plan.representation).kind != RepresentationSpec::Kind::Full)
    throw UsageError("prisme: error: --spectral needs a full:STEP representation; " +
                     plan.representation +
                     " has no spectral channels (choose one with --repr full:5)");
  const int spp = o.spp.value_or(scene.render.spp);
  if (o.shardBy == "samples" && spp < o.shards)
    throw Error("prisme: error: --shards " + std::to_string(o.shards) + " --shard-by samples: " +
                std::to_string(spp) + " samples per pixel cannot be cut into " +
                std::to_string(o.shards) + " non-empty ranges");
  const int tiles = RenderShard::tileCount(scene.camera.width, scene.camera.height);
  if (o.shardBy == "tiles" && tiles < o.shards)
    throw Error("prisme: error: --shards " + std::to_string(o.shards) + ": the " +
                std::to_string(scene.camera.width) + "x" + std::to_string(scene.camera.height) +
                " image has " + std::to_string(tiles) + " tiles of " + std::to_string(kRenderTile) +
                "x" + std::to_string(kRenderTile) + ", so " + std::to_string(o.shards - tiles) +
                " tasks would have nothing to render (use at most " + std::to_string(tiles) +
                " shards, or --shard-by samples)");
  if (!o.prisme.empty() && access(o.prisme.c_str(), X_OK) != 0)
    std::cerr << "prisme: warning: --prisme '" << o.prisme
              << "' is not an executable file on this host; the nodes must have it\n";
  // Slurm's default MaxArraySize (slurm.conf) is 1001: larger arrays are refused by sbatch
  // unless the cluster raised it.
  if (o.shards > 1001)
    std::cerr << "prisme: warning: --shards " << o.shards
              << " exceeds Slurm's default MaxArraySize of 1001; sbatch will refuse the "
                 "array unless the cluster raised it (scontrol show config | grep "
                 "MaxArraySize)\n";
  std::cout << script(o);
}

}  // namespace

void addSlurmCommand(CLI::App& app) {
  auto o = std::make_shared<SlurmOptions>();
  CLI::App* cmd = app.add_subcommand(
      "slurm-script",
      "Print a bash script that renders a scene on a Slurm cluster: a job array of shards "
      "and a dependent merge job");
  cmd->add_option("scene", o->scene, "scene file: prisme JSON, or pbrt-v4 (.pbrt)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "NAME.exr: the merged image")->required();
  cmd->add_option("--shards", o->shards, "number of parts (array tasks)")
      ->check(intRange(1, 65536))
      ->capture_default_str();
  cmd->add_option("--shard-by", o->shardBy, "tiles or samples (see prisme render --help)")
      ->check(CLI::IsMember({"tiles", "samples"}))
      ->capture_default_str();
  cmd->add_option("--parts-dir", o->partsDir,
                  "directory for the parts and logs, on storage every node sees "
                  "(default: NAME.exr.parts)");
  cmd->add_option("--prisme", o->prisme,
                  "the prisme binary the nodes run (default: this one, by absolute path)");
  cmd->add_option("--spp", o->spp, "samples per pixel (default: the scene's)")
      ->check(intRange(1, 1 << 24));
  cmd->add_option("--seed", o->seed, "random seed (default: the scene's)")->check(seedRange());
  cmd->add_option("-r,--repr", o->representation, "representation (default: the scene's)")
      ->check(representationName());
  cmd->add_option("--integrator", o->integrator, integratorHelp())->check(integratorName());
  cmd->add_option("--sampler", o->sampler, "sobol or independent")
      ->check(CLI::IsMember({"sobol", "independent"}));
  cmd->add_flag("--xyz", o->xyz, "X, Y, Z channels in the merged EXR");
  cmd->add_flag("--spectral", o->spectral, "spectral channels (full:STEP)");
  cmd->add_option("--cpus-per-task", o->cpusPerTask,
                  "cores per task (#SBATCH --cpus-per-task; prisme uses that many threads)")
      ->check(intRange(1, 1 << 16));
  cmd->add_option("--partition", o->partition, "Slurm partition (default: the cluster's)");
  cmd->add_option("--time", o->timeLimit, "time limit per task, in Slurm's format (e.g. 2:00:00)");
  cmd->callback([o] { run(*o); });
}

}  // namespace prisme::app
