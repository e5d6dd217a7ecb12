#pragma once
#include <CLI/CLI.hpp>

namespace prisme::app {

// `prisme montage IN.png... -o OUT.png [--columns N]`: the images in a grid, each captioned
// with its file name (tools/contact_sheet.sh builds the material gallery with it).
void addMontageCommand(CLI::App& app);

}  // namespace prisme::app
