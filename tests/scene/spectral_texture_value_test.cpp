// Spectral textures in scene files: a spectral EXR parses to a SpectralImage (sorted
// wavelengths, flipped rows, scale applied), and every malformed file is refused at the
// texture value with the file and the offending channel named.
#include <gtest/gtest.h>

#include <limits>

#include "../support/material_scene.h"
#include "../textures/spectral_texture_files.h"
#include "../textures/texture_files.h"
#include "core/error.h"
#include "scene/scene_loader.h"

namespace prisme {
namespace {

using testing::materialErrorOf;
using testing::parseMaterialScene;
using testing::sceneWithMaterial;

const char* const kLambert = R"({"type": "lambert", "kd": {"texture": "s.exr"}})";

// Every fragment must appear in the message.
void expectMessage(const std::string& e, std::initializer_list<const char*> fragments) {
  ASSERT_FALSE(e.empty());
  for (const char* f : fragments) EXPECT_NE(e.find(f), std::string::npos) << f << "\n" << e;
}

TEST(SpectralTextureValue, ReflectiveChannelsParseSortedByWavelengthWithRowsFlippedAndScaled) {
  auto dir = testing::textureTestDir();
  // Channels in any order and unit; "R" and an S0 channel beside them are ignored. 1 x 2,
  // top row first: top (0.2, 0.4, 0.6), bottom (0.8, 0.6, 0.4) at (400, 550, 700) nm.
  testing::writeSpectralExr(dir / "s.exr", 1, 2,
                            {"T.0,7um", "T.400nm", "T.550,000000nm", "R", "S0.500nm"},
                            {{0.6f, 0.2f, 0.4f, 9.0f, 9.0f}, {0.4f, 0.8f, 0.6f, 9.0f, 9.0f}});
  SceneDescription s = parseScene(
      sceneWithMaterial(R"({"type": "lambert", "kd": {"texture": "s.exr", "scale": 0.5}})"),
      (dir / "scene.json").string());
  const MaterialDescription& m = s.materials[0];
  ASSERT_TRUE(m.kdTexture);
  ASSERT_EQ(m.kdTexture->kind, SpectrumTexture::Kind::SpectralImage);
  const SpectralImage& image = *m.kdTexture->spectral;
  ASSERT_EQ(image.wavelengthCount(), 3);
  EXPECT_NEAR(image.wavelengths()[0], 400.0, 1e-9);
  EXPECT_NEAR(image.wavelengths()[1], 550.0, 1e-9);
  EXPECT_NEAR(image.wavelengths()[2], 700.0, 1e-9);
  EXPECT_FLOAT_EQ(image.texel(0, 0)[0], 0.4f);  // bottom row, times 0.5
  EXPECT_FLOAT_EQ(image.texel(0, 0)[2], 0.2f);
  EXPECT_FLOAT_EQ(image.texel(0, 1)[1], 0.2f);  // top row
  // The mean spectrum stands for the texture where one curve is needed.
  EXPECT_NEAR(m.kd->eval(550.0), 0.25, 1e-6);
}

TEST(SpectralTextureValue, AnImageWithEmissiveChannelsOnlyIsRefusedAsNoReflectance) {
  auto dir = testing::textureTestDir();
  testing::writeSpectralExr(dir / "s.exr", 1, 1, {"S0.400nm", "S0.500nm"}, {{0.1f, 0.2f}});
  expectMessage(materialErrorOf(kLambert, dir),
                {"scene.json:3:60", "s.exr", "no reflective channel T.<wavelength>", "'S0.400nm'",
                 "emissive"});
}

TEST(SpectralTextureValue, OneWavelengthIsRefusedNamingTheChannel) {
  auto dir = testing::textureTestDir();
  testing::writeSpectralExr(dir / "s.exr", 1, 1, {"T.500nm", "S0.600nm"}, {{0.1f, 0.2f}});
  expectMessage(materialErrorOf(kLambert, dir),
                {"scene.json:3:60", "s.exr", "one reflective channel, 'T.500nm'", "two"});
}

TEST(SpectralTextureValue, NanAndNegativeSamplesAreRefusedWithChannelAndPixel) {
  auto dir = testing::textureTestDir();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  testing::writeSpectralExr(dir / "s.exr", 2, 1, {"T.400nm", "T.500nm"},
                            {{0.1f, 0.2f}, {0.3f, nan}});
  expectMessage(materialErrorOf(kLambert, dir), {"scene.json:3:60", "s.exr", "channel 'T.500nm'",
                                                 "pixel (1, 0)", "nan", "must be a number"});
  testing::writeSpectralExr(dir / "n.exr", 1, 1, {"T.400nm", "T.500nm"}, {{-0.1f, 0.2f}});
  expectMessage(materialErrorOf(R"({"type": "lambert", "kd": {"texture": "n.exr"}})", dir),
                {"scene.json:3:60", "n.exr", "channel 'T.400nm'", "cannot be negative"});
}

TEST(SpectralTextureValue, ASampleAboveOneIsRefusedAlsoWhenTheScaleTakesItThere) {
  auto dir = testing::textureTestDir();
  testing::writeSpectralExr(dir / "s.exr", 1, 1, {"T.400nm", "T.500nm"}, {{1.25f, 0.2f}});
  expectMessage(materialErrorOf(kLambert, dir),
                {"scene.json:3:60", "s.exr", "channel 'T.400nm'", "is 1.25", "above 1"});
  testing::writeSpectralExr(dir / "k.exr", 1, 1, {"T.400nm", "T.500nm"}, {{0.5f, 0.8f}});
  expectMessage(
      materialErrorOf(R"({"type": "lambert", "kd": {"texture": "k.exr", "scale": 1.5}})", dir),
      {"scene.json:3:60", "channel 'T.500nm'", "1.2 with the scale 1.5", "above 1"});
  EXPECT_EQ(
      materialErrorOf(R"({"type": "lambert", "kd": {"texture": "k.exr", "scale": 1.25}})", dir),
      "");
}

TEST(SpectralTextureValue, UndefinedReflectiveChannelsAndRepeatedWavelengthsAreRefused) {
  auto dir = testing::textureTestDir();
  testing::writeSpectralExr(dir / "s.exr", 1, 1, {"T.400nm", "T.500nm", "T.500nm.600nm"},
                            {{0.1f, 0.2f, 0.3f}});
  expectMessage(materialErrorOf(kLambert, dir),
                {"scene.json:3:60", "'T.500nm.600nm'", "not a reflective channel", "bispectral"});
  testing::writeSpectralExr(dir / "d.exr", 1, 1, {"T.500nm", "T.0,5um"}, {{0.1f, 0.2f}});
  expectMessage(materialErrorOf(R"({"type": "lambert", "kd": {"texture": "d.exr"}})", dir),
                {"'T.0,5um'", "'T.500nm'", "both 500 nm"});
  testing::writeSpectralExr(dir / "ir.exr", 1, 1, {"T.1000nm", "T.2000nm"}, {{0.1f, 0.2f}});
  expectMessage(materialErrorOf(R"({"type": "lambert", "kd": {"texture": "ir.exr"}})", dir),
                {"1000 to 2000 nm", "outside"});
}

TEST(SpectralTextureValue, ColourScaleAndSrgbEncodingAreRefusedAtTheirMembers) {
  auto dir = testing::textureTestDir();
  testing::writeSpectralExr(dir / "s.exr", 1, 1, {"T.400nm", "T.500nm"}, {{0.1f, 0.2f}});
  expectMessage(
      materialErrorOf(R"({"type": "lambert", "kd": {"texture": "s.exr", "scale": [1, 1, 0.5]}})",
                      dir),
      {"scene.json:3:78", "scale must be a number"});
  expectMessage(materialErrorOf(
                    R"({"type": "lambert", "kd": {"texture": "s.exr", "encoding": "srgb"}})", dir),
                {"scene.json:3:81", "linear reflectances"});
}

TEST(SpectralTextureValue, KdPlusKsIsBoundedByTheLargestTexelPerWavelength) {
  auto dir = testing::textureTestDir();
  // Texels (0.7, 0.2) and (0.2, 0.6) at (400, 700) nm: the envelope is (0.7, 0.6), so ks 0.3
  // passes and ks 0.35 fails where kd is 0.7 (at and below 400 nm, the curves being constant
  // beyond their first wavelength).
  testing::writeSpectralExr(dir / "s.exr", 2, 1, {"T.400nm", "T.700nm"},
                            {{0.7f, 0.2f}, {0.2f, 0.6f}});
  EXPECT_EQ(
      materialErrorOf(R"({"type": "phong", "kd": {"texture": "s.exr"}, "ks": 0.3, "n": 10})", dir),
      "");
  expectMessage(
      materialErrorOf(R"({"type": "phong", "kd": {"texture": "s.exr"}, "ks": 0.35, "n": 10})", dir),
      {"kd + ks exceeds 1", "kd 0.7 + ks 0.35"});
}

}  // namespace
}  // namespace prisme
