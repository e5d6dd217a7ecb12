#pragma once
// One option among names in a scene file ("distribution": "ggx", "wrap": "clamp", ...): the
// value of the name given, the fallback when the key is absent, and otherwise a located
// error listing the known names with the closest one suggested.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/suggest.h"
#include "scene/json_reader.h"

namespace prisme {

template <class E, size_t K>
E namedChoice(json::ObjectReader& r, const char* key,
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

}  // namespace prisme
