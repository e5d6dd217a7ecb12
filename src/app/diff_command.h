#pragma once
#include <CLI/CLI.hpp>

namespace prisme::app {

// `prisme diff A.exr B.exr`: CIEDE2000 statistics of B against A, optionally a heat map.
void addDiffCommand(CLI::App& app);

}  // namespace prisme::app
