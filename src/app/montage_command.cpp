#include "app/montage_command.h"

#include <filesystem>
#include <iostream>

#include "analysis/contact_sheet.h"
#include "app/cli_support.h"
#include "app/output_paths.h"
#include "image/png_io.h"

namespace prisme::app {
namespace {

struct Options {
  std::vector<std::string> inputs;
  std::string output;
  int columns = 1;
  int size = 1;
};

void run(const Options& o) {
  imageKind(o.output, "-o", {ImageKind::Png});
  checkOutputFile(o.output, "-o", o.inputs);
  std::vector<analysis::SheetCell> cells;
  for (const std::string& path : o.inputs) {
    analysis::SheetCell c;
    c.rgb = readPng8(path, c.width, c.height);
    c.caption = {std::filesystem::path(path).stem().string()};
    cells.push_back(std::move(c));
  }
  // The default target of 1 pixel keeps every image at zoom 1: renders are usually already
  // the size they are meant to be seen at. --size enlarges thumbnails (16x16 test scenes).
  analysis::drawContactSheet(cells, o.columns, o.size)
      .writePng(o.output, {{"Software", "prisme " PRISME_VERSION}});
  std::cout << "wrote " << o.output << " (" << cells.size() << " images)\n";
}

}  // namespace

void addMontageCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("montage", "PNG images in a grid, each captioned with its file name");
  cmd->add_option("images", o->inputs, "PNG files, in order")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "PNG file to write")->required();
  cmd->add_option("--columns", o->columns, "images per row")
      ->check(intRange(1, 64))
      ->capture_default_str();
  cmd->add_option("--size", o->size,
                  "zoom every image by one integer factor (nearest neighbour, at most 8) so "
                  "the largest is about this many pixels; 1 keeps them as they are")
      ->check(intRange(1, 4096))
      ->capture_default_str();
  cmd->callback([o] { run(*o); });
}

}  // namespace prisme::app
