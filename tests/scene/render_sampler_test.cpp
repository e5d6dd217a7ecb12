// render.sampler: sobol by default, independent on request, an unknown name is a located
// error with a suggestion; the choice reaches the render and changes its numbers.
#include <gtest/gtest.h>

#include "../support/scene_error.h"
#include "core/error.h"
#include "integrators/render.h"
#include "scene/scene_loader.h"

namespace prisme {
namespace {

std::string errorOf(const std::string& text) {
  return testing::sceneErrorOf(text);
}

const char* kScene = R"(
  "camera": {"position": [0, 0, -3], "look_at": [0, 0, 0], "fov": 40, "resolution": [8, 8]},
  "materials": {"grey": {"type": "lambert", "kd": 0.5}},
  "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "grey"}],
  "lights": [{"type": "environment", "radiance": "d65"}])";

TEST(RenderSampler, SobolIsTheDefaultAndIndependentIsSelectable) {
  EXPECT_EQ(parseScene(std::string("{") + kScene + "}", "inline.json").render.sampler,
            SamplerKind::Sobol);
  SceneDescription s = parseScene(
      std::string("{\"render\": {\"sampler\": \"independent\"},") + kScene + "}", "inline.json");
  EXPECT_EQ(s.render.sampler, SamplerKind::Independent);
}

TEST(RenderSampler, AnUnknownNameIsALocatedErrorWithASuggestion) {
  std::string m = errorOf(std::string("{\n  \"render\": {\"sampler\": \"sobel\"},") + kScene + "}");
  EXPECT_NE(m.find("inline.json:2:25: error: unknown sampler 'sobel' (known: sobol, independent)"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("did you mean 'sobol'?"), std::string::npos) << m;
  EXPECT_NE(m.find("^"), std::string::npos) << m;
}

TEST(RenderSampler, TheSceneChoiceReachesTheRenderAndTheOptionOverridesIt) {
  SceneDescription s = parseScene(
      std::string("{\"render\": {\"sampler\": \"independent\", \"spp\": 4},") + kScene + "}",
      "inline.json");
  RenderOptions o;
  o.representation = "rgb";
  RenderResult fromScene = render(s, o);
  EXPECT_EQ(fromScene.sampler, SamplerKind::Independent);
  o.sampler = SamplerKind::Sobol;
  RenderResult overridden = render(s, o);
  EXPECT_EQ(overridden.sampler, SamplerKind::Sobol);
  // Different numbers, so a different image of the same scene.
  double diff = 0.0;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      diff += std::abs(fromScene.film.xyz(x, y).y - overridden.film.xyz(x, y).y);
  EXPECT_GT(diff, 0.0);
}

}  // namespace
}  // namespace prisme
