#include "app/convert_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "core/error.h"
#include "image/atomic_file.h"
#include "scene/pbrt/pbrt_import.h"

namespace prisme::app {

std::vector<std::string> runConvert(const ConvertRequest& request) {
  namespace fs = std::filesystem;
  std::error_code ec;
  // Before the name checks: the one mistake that would destroy the user's scene comes first.
  if (fs::exists(request.output, ec) && fs::equivalent(request.input, request.output, ec))
    throw Error("prisme: error: -o '" + request.output +
                "' is the input file; refusing to "
                "overwrite it");
  if (!pbrt::isPbrtPath(request.input))
    throw Error("prisme: error: convert reads pbrt-v4 scenes (NAME.pbrt); '" + request.input +
                "' is not one");
  if (fs::path(request.output).extension() != ".json")
    throw Error("prisme: error: convert writes a JSON scene; -o '" + request.output +
                "' must end in .json");
  checkWritable(request.output);
  pbrt::Conversion c =
      pbrt::convertFile(request.input, request.output, pbrt::ConvertOptions{request.strict});
  // Loaded as render would load it (textures and meshes included) before anything is
  // written: a JSON scene that cannot load is not a conversion.
  pbrt::parseConverted(c, request.output);
  AtomicOutput out(request.output);
  out.write(c.json.data(), c.json.size());
  out.commit();
  std::vector<std::string> messages = c.warnings;
  messages.insert(messages.end(), c.notes.begin(), c.notes.end());
  return messages;
}

void addConvertCommand(CLI::App& app) {
  auto r = std::make_shared<ConvertRequest>();
  CLI::App* cmd =
      app.add_subcommand("convert", "Convert a pbrt-v4 scene (.pbrt) to a prisme JSON scene");
  cmd->add_option("scene", r->input, "pbrt-v4 scene file")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", r->output, "the JSON scene to write")->required();
  cmd->add_flag("--strict", r->strict,
                "refuse the conversion (write nothing) when anything is not supported");
  cmd->callback([r] {
    for (const std::string& m : runConvert(*r)) std::cerr << m << "\n";
  });
}

}  // namespace prisme::app
