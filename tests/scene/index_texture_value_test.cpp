// Index textures in scene files: a conductor's eta and k as an RGB image (divided by twice its
// largest channel, so that nothing is clamped, and multiplied back on lookup) or a
// checkerboard of two indices, with located errors for the values a Fresnel term cannot take.
#include <gtest/gtest.h>

#include "../support/material_scene.h"
#include "../textures/texture_files.h"
#include "core/error.h"
#include "scene/scene_loader.h"
#include "spectral/hero_representation.h"
#include "spectral/rgb_representation.h"
#include "textures/texture_param.h"

namespace prisme {
namespace {

using testing::materialErrorOf;
using testing::parseMaterialScene;
using testing::sceneWithMaterial;

TEST(IndexTextureValue, CheckerboardOfTwoIndicesSetsTheTextureAndAStandInCurve) {
  auto dir = testing::textureTestDir();
  MaterialDescription m = parseMaterialScene(
      R"({"type": "conductor", "eta": {"checkerboard": [0.2, 1.5], "uv_scale": [4, 4]},
          "k": {"checkerboard": [3.5, 0]}})",
      dir);
  ASSERT_TRUE(m.etaTexture);
  ASSERT_TRUE(m.kTexture);
  EXPECT_EQ(m.etaTexture->kind, SpectrumTexture::Kind::Checkerboard);
  EXPECT_EQ(m.etaTexture->mapping.scale, Vec2(4.0f));
  ASSERT_TRUE(m.eta);
  ASSERT_TRUE(m.k);
  // An index is not a reflectance: squares above 1 are bound unclamped.
  RgbRepresentation repr;
  TextureParam<RgbRepresentation> eta(repr, m.etaTexture, CurveRole::Unbounded);
  auto wl = repr.sampleWavelengths(0.5f);
  EXPECT_NEAR(eta(repr, {0.1f, 0.1f}, wl)[1], 0.2f, 1e-4f);
  EXPECT_NEAR(eta(repr, {0.3f, 0.1f}, wl)[1], 1.5f, 1e-4f);
}

TEST(IndexTextureValue, ImageTexelsAreReadUnclampedAtEveryWavelength) {
  auto dir = testing::textureTestDir();
  // Left: a coloured index above 1 in blue; right: a grey 2.5 (the largest channel).
  testing::writeImage(dir / "eta.exr", 2, 1, 3, {0.2f, 0.4f, 1.2f, 2.5f, 2.5f, 2.5f},
                      StoredAs::Float);
  MaterialDescription m = parseMaterialScene(
      R"({"type": "cook_torrance", "fresnel": "conductor", "eta": {"texture": "eta.exr",
          "wrap": "clamp"}, "k": {"texture": "eta.exr", "scale": 2}})",
      dir);
  ASSERT_TRUE(m.etaTexture);
  EXPECT_FLOAT_EQ(m.etaTexture->valueScale, 5.0f);
  EXPECT_FLOAT_EQ(m.kTexture->valueScale, 10.0f);
  RgbRepresentation rgb;
  TextureParam<RgbRepresentation> eta(rgb, m.etaTexture, CurveRole::Unbounded);
  auto wl = rgb.sampleWavelengths(0.5f);
  auto left = eta(rgb, {0.25f, 0.5f}, wl);
  EXPECT_NEAR(left[0], 0.2f, 1e-6f);
  EXPECT_NEAR(left[2], 1.2f, 1e-6f);
  HeroRepresentation<4> hero;
  TextureParam<HeroRepresentation<4>> heroEta(hero, m.etaTexture, CurveRole::Unbounded);
  TextureParam<HeroRepresentation<4>> heroK(hero, m.kTexture, CurveRole::Unbounded);
  for (float u : {0.1f, 0.6f, 0.93f}) {
    auto hw = hero.sampleWavelengths(u);
    auto grey = heroEta(hero, {0.75f, 0.5f}, hw);
    auto k = heroK(hero, {0.75f, 0.5f}, hw);
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR(grey[j], 2.5f, 1e-5f) << hw.nm[j];
      EXPECT_NEAR(k[j], 5.0f, 1e-5f) << hw.nm[j];
    }
  }
}

TEST(IndexTextureValue, ValuesAFresnelTermCannotTakeAreRefusedWhereTheyAre) {
  auto dir = testing::textureTestDir();
  testing::writeImage(dir / "zero.exr", 2, 1, 3, {0.2f, 0.0f, 1.2f, 1.0f, 1.0f, 1.0f},
                      StoredAs::Float);
  testing::writeImage(dir / "huge.exr", 1, 1, 3, {1e20f, 1e20f, 1e20f}, StoredAs::Float);
  std::string e = materialErrorOf(
      R"({"type": "conductor", "eta": {"texture": "zero.exr"}, "k": {"texture": "zero.exr"}})",
      dir);
  EXPECT_NE(e.find("scene.json:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("eta: texture 'zero.exr' has a zero channel (0) at column 0, row 0 from the "
                   "top; eta must be positive"),
            std::string::npos)
      << e;
  // k may be 0.
  EXPECT_EQ(
      materialErrorOf(R"({"type": "conductor", "eta": 1.5, "k": {"texture": "zero.exr"}})", dir),
      "");
  e = materialErrorOf(R"({"type": "conductor", "eta": {"texture": "huge.exr"}, "k": 1})", dir);
  EXPECT_NE(e.find("out of range: its fourth power does not fit a float"), std::string::npos) << e;
  e = materialErrorOf(R"({"type": "conductor", "eta": {"checkerboard": [1.5, -0.5]}, "k": 1})",
                      dir);
  EXPECT_NE(e.find("eta must be positive; found -0.5"), std::string::npos) << e;
  e = materialErrorOf(R"({"type": "conductor", "eta": {"texture": "nothere.exr"}, "k": 1})", dir);
  EXPECT_NE(e.find("nothere.exr"), std::string::npos) << e;
  // A dielectric's eta stays untextured, and says what is.
  e = materialErrorOf(R"({"type": "dielectric", "eta": {"checkerboard": [1.4, 1.5]}})", dir);
  EXPECT_NE(e.find("eta does not take a texture; textures apply to"), std::string::npos) << e;
  EXPECT_NE(e.find("eta and k (conductor"), std::string::npos) << e;
}

TEST(IndexTextureValue, AnImageStillHeldByAMaterialIsNotReadOrCheckedAgain) {
  auto dir = testing::textureTestDir();
  testing::writeImage(dir / "held.exr", 1, 1, 3, {0.5f, 1.0f, 2.0f}, StoredAs::Float);
  const char* material = R"({"type": "conductor", "eta": {"texture": "held.exr"}, "k": 3})";
  MaterialDescription first = parseMaterialScene(material, dir);
  ASSERT_TRUE(first.etaTexture);
  // Were the file read again, the zero channel now in it would be refused.
  testing::writeImage(dir / "held.exr", 1, 1, 3, {0.0f, 1.0f, 2.0f}, StoredAs::Float);
  MaterialDescription second = parseMaterialScene(material, dir);
  ASSERT_TRUE(second.etaTexture);
  EXPECT_EQ(second.etaTexture->image, first.etaTexture->image);
  EXPECT_FLOAT_EQ(second.etaTexture->valueScale, 4.0f);
  // Released, it is read afresh: the new file's zero is found.
  first = second = MaterialDescription{};
  EXPECT_NE(materialErrorOf(material, dir).find("zero channel"), std::string::npos);
}

}  // namespace
}  // namespace prisme
