#pragma once
// One entry of the "shapes" list of a scene file: a quad, a triangle list, a sphere or an
// OBJ mesh, with its transform, shading mode, material reference and optional emission.
#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

#include "scene/json.h"
#include "scene/scene_description.h"

namespace prisme {

// `index` is the shape's position in "shapes" (for messages); `materials` are the scene's
// materials, which "material" names. The result is in world space. Throws a located Error;
// errors inside an OBJ file keep the OBJ's file:line and name the scene line too.
ShapeDescription parseShape(const json::Value& value, size_t index,
                            const std::vector<MaterialDescription>& materials);

// Material name -> index in the scene's materials, built once per scene so that resolving
// the references of many shapes takes time linear in their number, not quadratic.
using MaterialLookup = std::unordered_map<std::string, int>;
MaterialLookup materialLookup(const std::vector<MaterialDescription>& materials);
ShapeDescription parseShape(const json::Value& value, size_t index,
                            const std::vector<MaterialDescription>& materials,
                            const MaterialLookup& lookup);

// The "emission" object of a shape: {"spectrum": SPECTRUM, "scale": s, "two_sided": b}.
EmissionDescription parseEmission(const json::Value& value);

}  // namespace prisme
