#pragma once
// The "materials" object of a scene file: named materials of every reflection model
// (docs/scene_format.md), checked against the parameter domains of the models in
// materials/models/ when loaded, so that a bad value is reported at the value (file:line:col,
// the line and a caret) instead of being discovered as a too-bright or NaN render.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scene/json.h"
#include "scene/scene_description.h"

namespace prisme {

// One material; `name` is its key in "materials". Throws a located Error. A mix names its
// two materials; those names can only be resolved against the whole "materials" object, so
// here mixA and mixB stay -1 (parseMaterials fills them in).
//
// `dispersive` is set for dielectrics only: it tells the integrator that a refracted path
// must keep one wavelength. A wavelength-dependent eta in a reflection-only Fresnel term
// (cook_torrance) splits nothing, and every measured conductor varies with wavelength.
MaterialDescription parseMaterial(const std::string& name, const json::Value& value);

// All of them, in file order: shapes and mixes refer to them by index into this list. Mix
// references are resolved once every material is parsed, so a mix may name a material
// defined after it. An unknown name (the message lists the defined ones) and a mix that
// contains itself, directly or through other mixes, are located errors.
std::vector<MaterialDescription> parseMaterials(const json::Value& materials);

}  // namespace prisme
