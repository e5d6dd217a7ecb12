#pragma once
// What the scene loader says of a scene text: the message of the located error it throws, or
// "no error". Tests of the scene readers assert on these messages (file:line:column, the
// line, a caret, the wording).
#include <string>

#include "core/error.h"
#include "scene/scene_loader.h"

namespace prisme::testing {

inline std::string sceneErrorOf(const std::string& text, const std::string& file = "inline.json") {
  try {
    parseScene(text, file);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

inline bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace prisme::testing
