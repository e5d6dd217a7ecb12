#pragma once
// One material, "m", on a sphere under a uniform environment: the scene the tests of the
// material and texture readers parse. It is taken to live at dir/scene.json, so texture files
// are relative to `dir`; line 3 holds the material (errors in it are at scene.json:3:...).
#include <filesystem>
#include <string>

#include "core/error.h"
#include "scene/scene_loader.h"

namespace prisme::testing {

inline std::string sceneWithMaterial(const std::string& material) {
  return R"({
  "camera": {"position": [0, 0, -4], "look_at": [0, 0, 0], "fov": 40, "resolution": [8, 8]},
  "materials": {"m": )" +
         material + R"(},
  "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}],
  "lights": [{"type": "environment", "radiance": 1}]
})";
}

inline MaterialDescription parseMaterialScene(const std::string& material,
                                              const std::filesystem::path& dir) {
  return parseScene(sceneWithMaterial(material), (dir / "scene.json").string()).materials[0];
}

// The message of the located error the loader throws, or "" when it accepts the scene.
inline std::string materialErrorOf(const std::string& material, const std::filesystem::path& dir) {
  try {
    parseScene(sceneWithMaterial(material), (dir / "scene.json").string());
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace prisme::testing
