#pragma once
// The options colour and scalar textures share in a scene file: "uv_scale", "uv_offset",
// "wrap", "filter", "encoding" (README, "Textures").
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "scene/json_choice.h"
#include "textures/image_file.h"
#include "textures/texel_taps.h"
#include "textures/texture.h"

namespace prisme {

TextureMapping textureMapping(json::ObjectReader& r);
TextureWrap textureWrap(json::ObjectReader& r);
TextureFilter textureFilter(json::ObjectReader& r);
TextureEncoding textureEncoding(json::ObjectReader& r, TextureEncoding fallback);

}  // namespace prisme
