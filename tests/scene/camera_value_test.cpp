// The camera's lens keys, "aperture_radius" and "focus_distance": defaults to a pinhole,
// what they set, and located errors for values a thin lens cannot have.
#include <gtest/gtest.h>

#include <string>

#include "../support/scene_error.h"
#include "core/error.h"
#include "scene/scene_loader.h"

namespace prisme {
namespace {

std::string errorOf(const std::string& text) {
  return testing::sceneErrorOf(text);
}

// The camera object on line 2 from column 13.
std::string scene(const std::string& camera) {
  return "{\n  \"camera\": " + camera + "\n}";
}

using testing::contains;

TEST(CameraValue, WithoutLensKeysTheCameraIsAPinhole) {
  SceneDescription s = parseScene(scene(R"({"fov": 40})"), "inline.json");
  EXPECT_EQ(s.camera.apertureRadius, 0.0f);
  EXPECT_EQ(s.camera.focusDistance, 0.0f);
}

TEST(CameraValue, ApertureAndFocusDistanceAreRead) {
  SceneDescription s = parseScene(
      scene(R"({"aperture_radius": 0.05, "focus_distance": 3.5, "position": [0, 0, -3]})"),
      "inline.json");
  EXPECT_EQ(s.camera.apertureRadius, 0.05f);
  EXPECT_EQ(s.camera.focusDistance, 3.5f);
}

TEST(CameraValue, ANegativeApertureIsALocatedError) {
  std::string m = errorOf(scene(R"({"aperture_radius": -0.1, "focus_distance": 2})"));
  EXPECT_TRUE(contains(m, "inline.json:2:33: error: aperture_radius -0.1 must be in [0, 1e+12]"))
      << m;
  EXPECT_TRUE(contains(m, "^")) << m;
}

TEST(CameraValue, FocusDistanceMustBePositive) {
  for (const char* bad : {"0", "-2"}) {
    std::string m =
        errorOf(scene(std::string(R"({"aperture_radius": 0.1, "focus_distance": )") + bad + "}"));
    EXPECT_TRUE(contains(
        m, std::string("inline.json:2:56: error: focus_distance ") + bad + " must be positive"))
        << m;
  }
}

TEST(CameraValue, AnApertureWithoutFocusDistanceSaysWhatToGiveAndSuggestsTheLookAtDistance) {
  std::string m =
      errorOf(scene(R"({"position": [0, 0, -4], "look_at": [0, 3, 0], "aperture_radius": 0.1})"));
  EXPECT_TRUE(contains(m, "inline.json:2:79: error: aperture_radius 0.1 needs 'focus_distance'"))
      << m;
  EXPECT_TRUE(contains(m, "look_at is 5 away")) << m;
  // With a direction there is no distance to suggest.
  m = errorOf(scene(R"({"direction": [0, 0, 1], "aperture_radius": 0.1})"));
  EXPECT_TRUE(contains(m, "needs 'focus_distance'")) << m;
  EXPECT_FALSE(contains(m, "look_at is")) << m;
}

TEST(CameraValue, AMistypedLensKeyGetsASuggestion) {
  std::string m = errorOf(scene(R"({"aperture_radus": 0.1, "focus_distance": 2})"));
  EXPECT_TRUE(contains(m, "unknown key 'aperture_radus' in camera")) << m;
  EXPECT_TRUE(contains(m, "did you mean 'aperture_radius'?")) << m;
}

// A focal length so short that the field of view is 180 degrees (as the renderer's float
// holds it), or so long that it is 0, is refused at the focal length like an explicit fov.
TEST(CameraValue, AFocalLengthGivingNoFieldOfViewIsALocatedError) {
  for (const char* f : {"1e-300", "1e-9", "1e300"}) {
    std::string m =
        errorOf(scene(std::string(R"({"focal_length": )") + f + R"(, "film_size": 25})"));
    EXPECT_TRUE(contains(m, "inline.json:2:30: error: focal_length ")) << m;
    EXPECT_TRUE(contains(m, "it must be in (0, 180)")) << m;
  }
  EXPECT_EQ(errorOf(scene(R"({"focal_length": 35, "film_size": 25})")), "no error");
}

// A view along the default up has no right vector: said at the view the scene gave (the
// caret sat on the camera object), or at 'up' when the scene gave that.
TEST(CameraValue, AViewParallelToUpIsLocatedAtTheKeyThatMadeIt) {
  std::string m = errorOf(scene(R"({"direction": [0, 1, 0.0001]})"));
  EXPECT_TRUE(contains(m,
                       "inline.json:2:27: error: the camera looks straight up or down, along "
                       "the default 'up' [0, 1, 0]"))
      << m;
  m = errorOf(scene(R"({"position": [0, 0, 0], "look_at": [0, -5, 0]})"));
  EXPECT_TRUE(contains(m, "inline.json:2:48: error: the camera looks straight up or down")) << m;
  m = errorOf(scene(R"({"direction": [1, 0, 0], "up": [2, 0, 0]})"));
  EXPECT_TRUE(contains(m,
                       "inline.json:2:44: error: the camera 'up' vector must be non-zero and not "
                       "parallel"))
      << m;
}

}  // namespace
}  // namespace prisme
