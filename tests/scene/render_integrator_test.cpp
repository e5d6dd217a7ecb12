// render.integrator and the scene's ambient intensity: names come from the integrator
// registry, an unknown one is a located error with a suggestion, and "ambient" is a
// SPECTRUM like any other (defaults to none).
#include <gtest/gtest.h>

#include "../support/scene_error.h"
#include "core/error.h"
#include "integrators/integrator_registry.h"
#include "scene/scene_loader.h"

namespace prisme {
namespace {

std::string errorOf(const std::string& text) {
  return testing::sceneErrorOf(text);
}

const char* kCamera = R"("camera": {"position": [0, 0, -5], "fov": 40})";

TEST(RenderIntegrator, EveryRegisteredNameIsAcceptedAndTheDefaultIsPath) {
  EXPECT_EQ(parseScene(std::string("{") + kCamera + "}", "inline.json").render.integrator, "path");
  for (const std::string& name : integratorNames()) {
    std::string text =
        std::string("{\"render\": {\"integrator\": \"") + name + "\"},\n" + kCamera + "}";
    EXPECT_EQ(parseScene(text, "inline.json").render.integrator, name);
  }
  EXPECT_GE(integratorNames().size(), 3u);
}

TEST(RenderIntegrator, AnUnknownNameIsALocatedErrorListingTheKnownOnesWithASuggestion) {
  std::string m =
      errorOf(std::string("{\n  \"render\": {\"integrator\": \"whited\"},\n  ") + kCamera + "\n}");
  EXPECT_NE(m.find("inline.json:2:28: error: unknown integrator 'whited'"), std::string::npos) << m;
  EXPECT_NE(m.find("known: local, whitted, path"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'whitted'?"), std::string::npos) << m;
  EXPECT_NE(m.find("^"), std::string::npos) << m;  // the caret under the value
  EXPECT_EQ(unknownIntegratorMessage("zzzzzz").find("did you mean"), std::string::npos);
}

TEST(SceneAmbient, AmbientIsAnOptionalSpectrumAtTheTopLevel) {
  SceneDescription none = parseScene(std::string("{") + kCamera + "}", "inline.json");
  EXPECT_FALSE(none.ambient);
  SceneDescription grey =
      parseScene(std::string("{\"ambient\": 0.2, ") + kCamera + "}", "inline.json");
  ASSERT_TRUE(grey.ambient);
  EXPECT_DOUBLE_EQ(grey.ambient->eval(550.0), 0.2);
  std::string m = errorOf(std::string("{\"ambient\": -1, ") + kCamera + "}");
  EXPECT_NE(m.find("inline.json:1:13: error"), std::string::npos) << m;
}

}  // namespace
}  // namespace prisme
