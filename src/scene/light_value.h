#pragma once
// One entry of the "lights" list of a scene file: point, spot, directional or environment.
// Area lights are shapes with an "emission" (scene/shape_value.h).
#include <cstddef>

#include "scene/json.h"
#include "scene/scene_description.h"

namespace prisme {

// `index` is the light's position in "lights", for messages. Throws a located Error.
LightDescription parseLight(const json::Value& value, size_t index);

}  // namespace prisme
