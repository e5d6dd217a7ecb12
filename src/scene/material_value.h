#pragma once
// The "materials" object of a scene file: named lambert and phong materials, checked for
// energy conservation when loaded so that a bad value is reported at the value, not
// discovered as a too-bright render.
#include <string>
#include <vector>

#include "scene/json.h"
#include "scene/scene_description.h"

namespace prisme {

// One material; `name` is its key in "materials". Throws a located Error.
MaterialDescription parseMaterial(const std::string& name, const json::Value& value);

// All of them, in file order (shapes refer to them by index into this list).
std::vector<MaterialDescription> parseMaterials(const json::Value& materials);

}  // namespace prisme
