// The Lab white of a comparison: the scene illuminant's white by default, a named one on
// request. CIE 015 white points (2° observer, Y = 1) are the check values.
#include <gtest/gtest.h>

#include "analysis/lab_white.h"
#include "scene/scene_loader.h"
#include "spectral/colorimetry.h"

namespace prisme::analysis {
namespace {

const std::string kScenes = std::string(PRISME_SOURCE_DIR) + "/scenes/";

void expectWhite(const LabWhite& w, double x, double z, double tolerance = 3e-4) {
  EXPECT_NEAR(w.xyz.y, 1.0, 1e-12) << w.name;
  EXPECT_NEAR(w.xyz.x, x, tolerance) << w.name;
  EXPECT_NEAR(w.xyz.z, z, tolerance) << w.name;
}

TEST(LabWhite, SceneWhiteIsTheIlluminantsWhite) {
  LabWhite a = sceneWhite(loadScene(kScenes + "accuracy/tcs_a.json"));
  EXPECT_EQ(a.name, "a");
  EXPECT_EQ(a.source, "the scene's illuminant");
  expectWhite(a, 1.09850, 0.35585);
  expectWhite(sceneWhite(loadScene(kScenes + "accuracy/tcs_d65.json")), 0.95047, 1.08897);
  // F11: x = 0.38052, y = 0.37713 (CIE 015:2004, Table T.8.1). The compiled-in table has
  // four decimals (two significant digits in the violet), hence 1e-3.
  LabWhite f11 = sceneWhite(loadScene(kScenes + "accuracy/tcs_f11.json"));
  EXPECT_EQ(f11.name, "f11");
  expectWhite(f11, 0.38052 / 0.37713, (1.0 - 0.38052 - 0.37713) / 0.37713, 1e-3);
  EXPECT_EQ(sceneWhite(loadScene(kScenes + "cornell_box.json")).name, "cornell_light");
}

TEST(LabWhite, NamedWhitesAndTheSceneOption) {
  expectWhite(namedWhite("a"), 1.09850, 0.35585);
  expectWhite(chooseWhite("d65", nullptr), 0.95047, 1.08897);
  EXPECT_EQ(chooseWhite("scene", nullptr).name, "d65");
  SceneDescription scene = loadScene(kScenes + "accuracy/tcs_a.json");
  EXPECT_EQ(chooseWhite("scene", &scene).name, "a");
  EXPECT_EQ(chooseWhite("f11", &scene).name, "f11");
  EXPECT_THROW(namedWhite("no_such_light"), Error);
}

TEST(LabWhite, AWhiteSurfaceIsNeutralAgainstItsIlluminantsWhiteOnly) {
  // The perfect white under A, as the renderer's XYZ has it.
  Vec3d underA = namedWhite("a").xyz;
  Vec3d own = color::xyzToLab(underA, namedWhite("a").xyz);
  EXPECT_NEAR(own.y, 0.0, 1e-9);
  EXPECT_NEAR(own.z, 0.0, 1e-9);
  Vec3d d65 = color::xyzToLab(underA, color::kWhiteD65);
  EXPECT_GT(d65.z, 20.0);  // yellow in a D65-referred Lab
}

}  // namespace
}  // namespace prisme::analysis
