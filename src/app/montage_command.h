#pragma once
#include <CLI/CLI.hpp>

namespace prisme::app {

// `prisme montage IN.png... -o OUT.png [--columns N]`: the images in a grid, each captioned
// with its file name (tools/scene_sheet.sh makes the material and hard-case sheets with it).
void addMontageCommand(CLI::App& app);

}  // namespace prisme::app
