#pragma once
#include <CLI/CLI.hpp>

namespace prisme::app {

// `prisme profile IN.exr -o OUT.svg [--row N] [--channel C]`: one image row as an SVG
// line plot (the Mach-band strip of scenes/shading shows its steps are flat with it).
void addProfileCommand(CLI::App& app);

}  // namespace prisme::app
