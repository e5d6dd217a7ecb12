#pragma once
#include <CLI/CLI.hpp>

namespace prisme::app {

// `prisme render SCENE`: renders to a linear EXR and a display PNG.
void addRenderCommand(CLI::App& app);

}  // namespace prisme::app
