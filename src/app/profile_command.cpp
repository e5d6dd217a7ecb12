#include "app/profile_command.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

#include "analysis/compare_outputs.h"
#include "analysis/row_profile.h"
#include "app/cli_support.h"
#include "app/output_paths.h"
#include "core/error.h"
#include "image/atomic_file.h"
#include "image/exr_io.h"

namespace prisme::app {
namespace {

struct Options {
  std::string input, output, channel = "Y", title;
  std::optional<int> row;
};

void run(const Options& o) {
  imageKind(o.input, "input", {ImageKind::Exr});
  if (std::filesystem::path(o.output).extension() != ".svg")
    throw Error("prisme: error: -o " + o.output + ": the profile is written as SVG (.svg)");
  checkWritable(o.output);
  ExrImage image = readExr(o.input);
  int row = o.row.value_or(image.height / 2);
  if (row >= image.height)
    throw Error("prisme: error: --row " + std::to_string(row) + ": " + o.input + " has rows 0 to " +
                std::to_string(image.height - 1));
  std::vector<double> profile = analysis::rowProfile(image, row, o.channel);
  // A NaN or an infinity is a defect of the render, never a value to draw through: it is
  // left out and said, and a row of nothing else is refused.
  int nonFinite = 0, first = -1;
  for (size_t x = 0; x < profile.size(); ++x)
    if (!std::isfinite(profile[x]) && nonFinite++ == 0) first = static_cast<int>(x);
  const std::string where =
      std::to_string(nonFinite) + " of its " + std::to_string(profile.size()) + " values in " +
      o.channel + " are NaN or infinite (the first at column " + std::to_string(first) + ")";
  if (nonFinite == static_cast<int>(profile.size()))
    throw Error("prisme: error: row " + std::to_string(row) + " of " + o.input + ": " + where +
                "; there is nothing to plot");
  if (nonFinite > 0)
    std::cerr << "prisme: warning: row " << row << " of " << o.input << ": " << where
              << "; they are left out of the plot\n";
  std::string title =
      o.title.empty() ? std::filesystem::path(o.input).filename().string() : o.title;
  analysis::writeTextFile(
      o.output, analysis::renderSvg(analysis::rowProfilePlot(profile, title, o.channel, row)));
  std::cout << "wrote " << o.output << " (" << o.channel << " along row " << row << ", "
            << profile.size() << " pixels)\n";
}

}  // namespace

void addProfileCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("profile", "One row of an EXR image as an SVG line plot");
  cmd->add_option("image", o->input, "EXR file")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "SVG file to write")->required();
  cmd->add_option("--row", o->row, "row to plot, 0 at the top (default: the middle row)")
      ->check(intRange(0, 1 << 30));
  cmd->add_option("--channel", o->channel,
                  "channel to plot; Y falls back to the luminance of R, G, B")
      ->capture_default_str();
  cmd->add_option("--title", o->title, "plot title (default: the file name)");
  cmd->callback([o] { run(*o); });
}

}  // namespace prisme::app
