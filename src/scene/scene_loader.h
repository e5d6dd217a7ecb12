#pragma once
// JSON scene files (docs/scene_format.md) to a SceneDescription. Every mistake in the file
// is a prisme::Error located like a compiler diagnostic: "scene.json:14:13: error: ...",
// the line and a caret. Errors inside files the scene references (OBJ meshes, spectrum
// files) keep their own location and add "referenced from scene.json:L:C".
#include <string>

#include "scene/scene_description.h"

namespace prisme {

// Reads and parses `path`; relative paths inside resolve against the file's directory.
SceneDescription loadScene(const std::string& path);

// Parses scene text; `fileName` is used in messages and its directory resolves relative
// paths (a bare name such as "<string>" resolves against the working directory).
SceneDescription parseScene(std::string text, const std::string& fileName);

// True when the curve has power below 360 nm, where the default wavelength range of the
// representations ends (more than a millionth of its 300-830 nm power, so rounding in a
// table that ends at 360 nm does not count).
bool hasUvPower(const SpectralCurve& emission);

}  // namespace prisme
