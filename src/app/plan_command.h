#pragma once
#include <CLI/CLI.hpp>

namespace prisme::app {

// `prisme plan SCENE [--repr R] [--integrator I]`: the render plan without rendering: the
// effects found and why, the integrator, representation, wavelength range and depth, the
// estimated relative cost, and what the named choices would drop.
void addPlanCommand(CLI::App& app);

}  // namespace prisme::app
