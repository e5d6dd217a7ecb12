#pragma once
// One entry of the "shapes" list of a scene file: a quad, a triangle list, a sphere or an
// OBJ mesh, with its transform, shading mode, material reference and optional emission.
#include <cstddef>
#include <vector>

#include "scene/json.h"
#include "scene/scene_description.h"

namespace prisme {

// `index` is the shape's position in "shapes" (for messages); `materials` are the scene's
// materials, which "material" names. The result is in world space. Throws a located Error;
// errors inside an OBJ file keep the OBJ's file:line and name the scene line too.
ShapeDescription parseShape(const json::Value& value, size_t index,
                            const std::vector<MaterialDescription>& materials);

// The "emission" object of a shape: {"spectrum": SPECTRUM, "scale": s, "two_sided": b}.
EmissionDescription parseEmission(const json::Value& value);

}  // namespace prisme
