#pragma once
#include <CLI/CLI.hpp>

namespace prisme::app {

// `prisme spectrum NAME`: the colour of a named or file spectrum under an illuminant, as
// seen through a colour representation (default full:5).
void addSpectrumCommand(CLI::App& app);

}  // namespace prisme::app
