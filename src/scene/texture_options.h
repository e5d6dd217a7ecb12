#pragma once
// The options colour and scalar textures share in a scene file: "uv_scale", "uv_offset",
// "wrap", "filter", "encoding" (README, "Textures"), and a choice among names.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/suggest.h"
#include "scene/json_reader.h"
#include "textures/image_file.h"
#include "textures/texel_taps.h"
#include "textures/texture.h"

namespace prisme {

template <class E, size_t K>
E textureChoice(json::ObjectReader& r, const char* key,
                const std::array<std::pair<const char*, E>, K>& options, E fallback) {
  const json::Value* v = r.optional(key);
  if (!v) return fallback;
  std::string s = r.string(key, "");
  std::string known;
  std::vector<std::string> names;
  for (const auto& [name, value] : options) {
    if (s == name) return value;
    known += (known.empty() ? "" : ", ") + std::string(name);
    names.emplace_back(name);
  }
  const std::string* close = closestMatch(s, names);
  throw v->error("unknown " + std::string(key) + " '" + s + "' for " + r.what() +
                 "; known: " + known + (close ? "; did you mean '" + *close + "'?" : ""));
}

TextureMapping textureMapping(json::ObjectReader& r);
TextureWrap textureWrap(json::ObjectReader& r);
TextureFilter textureFilter(json::ObjectReader& r);
TextureEncoding textureEncoding(json::ObjectReader& r, TextureEncoding fallback);

}  // namespace prisme
