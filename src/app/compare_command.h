#pragma once
#include <CLI/CLI.hpp>

namespace prisme::app {

// `prisme compare SCENE...`: renders every representation and a reference, and writes
// tables, heat maps, a contact sheet and error/time plots (src/analysis/compare.h).
void addCompareCommand(CLI::App& app);

}  // namespace prisme::app
