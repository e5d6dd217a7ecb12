// The "lights" entries of a scene file: the located errors for names the loader does not
// know, with the closest known name suggested.
#include "scene/light_value.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "scene/json.h"

namespace prisme {
namespace {

const char* const kFile = "lights.json";

std::string errorOf(const std::string& light) {
  try {
    auto doc = json::Document::parse(light, kFile);
    parseLight(doc->root(), 0);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// "lights.json:1:C: error: " at the first occurrence of `needle` in the one-line `light`.
std::string at(const std::string& light, const std::string& needle) {
  return std::string(kFile) + ":1:" + std::to_string(light.find(needle) + 1) + ": error: ";
}

void expectErrorAt(const std::string& light, const std::string& needle,
                   const std::string& message) {
  std::string e = errorOf(light);
  EXPECT_NE(e.find(at(light, needle) + message), std::string::npos) << e;
}

TEST(LightValue, UnknownTypeSuggestsTheClosestKnownType) {
  const std::string known = "; known types: point, spot, directional, environment";
  expectErrorAt(R"({"type": "spt", "position": [0, 1, 0], "intensity": 1})", "\"spt\"",
                "unknown light type 'spt'" + known + "; did you mean 'spot'?");
  expectErrorAt(R"({"type": "Point", "position": [0, 1, 0], "intensity": 1})", "\"Point\"",
                "unknown light type 'Point'" + known + "; did you mean 'point'?");
  expectErrorAt(R"({"type": "directonal", "direction": [0, -1, 0], "irradiance": 1})",
                "\"directonal\"",
                "unknown light type 'directonal'" + known + "; did you mean 'directional'?");
  std::string far = errorOf(R"({"type": "area", "position": [0, 1, 0], "intensity": 1})");
  EXPECT_NE(far.find("unknown light type 'area'" + known), std::string::npos) << far;
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
}

TEST(LightValue, UnknownEnvironmentLayoutSuggestsTheClosestKnownLayout) {
  std::string typo = R"({"type": "environment", "map": "sky.exr", "layout": "latlong"})";
  expectErrorAt(typo, "\"latlong\"",
                "unknown environment layout 'latlong'; known: lat_long (2:1 latitude-longitude), "
                "equal_area (pbrt-v4's square octahedral map); did you mean 'lat_long'?");
  std::string capital = R"({"type": "environment", "map": "sky.exr", "layout": "Equal_Area"})";
  EXPECT_NE(errorOf(capital).find("; did you mean 'equal_area'?"), std::string::npos)
      << errorOf(capital);
}

}  // namespace
}  // namespace prisme
