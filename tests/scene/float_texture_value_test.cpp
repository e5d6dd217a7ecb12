// Scalar textures in scene files: roughness and exponent textures parse with their options,
// images become one channel as documented, and out-of-range texels are refused with the
// same located error as an out-of-range constant.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/material_scene.h"
#include "../textures/texture_files.h"
#include "core/error.h"
#include "scene/float_texture_value.h"
#include "scene/scene_loader.h"
#include "textures/image_file.h"

namespace prisme {
namespace {

using testing::materialErrorOf;
using testing::parseMaterialScene;
using testing::sceneWithMaterial;

TEST(FloatTextureValue, RoughnessCheckerboardSetsBothAxesToOneTexture) {
  auto dir = testing::textureTestDir();
  MaterialDescription m = parseMaterialScene(
      R"({"type": "cook_torrance", "roughness": {"checkerboard": [0.05, 0.4], "uv_scale": [8, 4],
          "uv_offset": [0.5, 0]}})",
      dir);
  ASSERT_TRUE(m.alphaXTexture);
  EXPECT_EQ(m.alphaYTexture, m.alphaXTexture);
  EXPECT_EQ(m.alphaXTexture->kind, FloatTexture::Kind::Checkerboard);
  EXPECT_EQ(m.alphaXTexture->mapping.scale, Vec2(8.0f, 4.0f));
  EXPECT_EQ(m.alphaXTexture->mapping.offset, Vec2(0.5f, 0.0f));
  EXPECT_FLOAT_EQ(m.alphaX, 0.4f);  // the largest value stands for the texture
  EXPECT_FALSE(m.exponentTexture);
}

TEST(FloatTextureValue, AnisotropicPairTakesATextureOnEitherAxis) {
  auto dir = testing::textureTestDir();
  MaterialDescription m = parseMaterialScene(
      R"({"type": "ward", "roughness": [0.2, {"checkerboard": [0.1, 0.3]}]})", dir);
  EXPECT_FALSE(m.alphaXTexture);
  EXPECT_FLOAT_EQ(m.alphaX, 0.2f);
  ASSERT_TRUE(m.alphaYTexture);
  EXPECT_FLOAT_EQ(m.alphaYTexture->b, 0.3f);
  MaterialDescription d = parseMaterialScene(
      R"({"type": "dielectric", "roughness": {"checkerboard": [0, 0.2]}, "distribution": "ggx"})",
      dir);
  EXPECT_TRUE(d.rough);
  ASSERT_TRUE(d.alphaXTexture);
}

TEST(FloatTextureValue, ExponentImageReadsEachTexelTimesScaleLinearByDefault) {
  auto dir = testing::textureTestDir();
  // An 8-bit grey image, top row first: 51 102 / 153 204, i.e. 0.2 0.4 / 0.6 0.8 stored.
  // Linear by default: n = 100 x the stored value, no sRGB decoding.
  testing::writeImage(dir / "n.png", 2, 2, 1, {51, 102, 153, 204}, StoredAs::Uint8);
  MaterialDescription m = parseMaterialScene(
      R"({"type": "phong", "kd": 0.3, "ks": 0.5,
          "n": {"texture": "n.png", "scale": 100, "filter": "nearest"}})",
      dir);
  ASSERT_TRUE(m.exponentTexture);
  const FloatTexture& t = *m.exponentTexture;
  EXPECT_NEAR(t.eval(Vec2(0.25f, 0.75f)), 20.0f, 1e-4f);  // top left
  EXPECT_NEAR(t.eval(Vec2(0.75f, 0.75f)), 40.0f, 1e-4f);
  EXPECT_NEAR(t.eval(Vec2(0.25f, 0.25f)), 60.0f, 1e-4f);  // bottom left
  EXPECT_NEAR(t.eval(Vec2(0.75f, 0.25f)), 80.0f, 1e-4f);
  EXPECT_NEAR(m.exponent, 80.0f, 1e-4f);

  MaterialDescription s = parseMaterialScene(
      R"({"type": "phong", "kd": 0.3, "ks": 0.5,
          "n": {"texture": "n.png", "encoding": "srgb", "filter": "nearest"}})",
      dir);
  EXPECT_NEAR(s.exponentTexture->eval(Vec2(0.25f, 0.75f)), srgbToLinear(0.2f), 1e-6f);
}

TEST(FloatTextureValue, ColourImageIsItsLuminanceOrTheChosenChannel) {
  auto dir = testing::textureTestDir();
  testing::writeImage(dir / "c.exr", 1, 1, 3, {0.1f, 0.5f, 0.9f}, StoredAs::Float);
  auto value = [&](const std::string& extra) {
    return parseMaterialScene(
               R"({"type": "cook_torrance", "roughness": {"texture": "c.exr")" + extra + "}}", dir)
        .alphaXTexture->eval(Vec2(0.5f));
  };
  EXPECT_NEAR(value(""), 0.2126f * 0.1f + 0.7152f * 0.5f + 0.0722f * 0.9f, 1e-6f);
  EXPECT_FLOAT_EQ(value(R"(, "channel": "r")"), 0.1f);
  EXPECT_FLOAT_EQ(value(R"(, "channel": "g")"), 0.5f);
  EXPECT_FLOAT_EQ(value(R"(, "channel": "b")"), 0.9f);
  EXPECT_FLOAT_EQ(value(R"(, "remap": "sqrt", "channel": "b")"), std::sqrt(0.9f));
}

TEST(FloatTextureValue, OutOfRangeCheckerboardSquareIsLocatedAtTheSquare) {
  auto dir = testing::textureTestDir();
  std::string e = materialErrorOf(
      R"({"type": "cook_torrance", "roughness": {"checkerboard": [0.1, 12]}})", dir);
  EXPECT_NE(e.find("scene.json:3:84"), std::string::npos) << e;
  EXPECT_NE(e.find("roughness must be <= 10; found 12 (the checkerboard's larger square)"),
            std::string::npos)
      << e;
  e = materialErrorOf(R"({"type": "ward", "roughness": {"checkerboard": [-0.1, 0.2]}})", dir);
  EXPECT_NE(e.find("scene.json:3:70"), std::string::npos) << e;
  EXPECT_NE(e.find("roughness must be >= 0; found -0.1"), std::string::npos) << e;
  e = materialErrorOf(R"({"type": "phong", "kd": 0.2, "ks": 0.2, "n": {"checkerboard": [10, -1]}})",
                      dir);
  EXPECT_NE(e.find("scene.json:3:89"), std::string::npos) << e;
  EXPECT_NE(e.find("phong exponent n -1 must be >= 0"), std::string::npos) << e;
}

TEST(FloatTextureValue, OutOfRangeTexelIsNamedWithItsPositionAndLocatedAtTheFile) {
  auto dir = testing::textureTestDir();
  // Top row first: the 20 is at column 1 of the top row.
  testing::writeImage(dir / "r.exr", 2, 2, 1, {0.1f, 20.0f, 0.3f, 0.4f}, StoredAs::Float);
  std::string e =
      materialErrorOf(R"({"type": "cook_torrance", "roughness": {"texture": "r.exr"}})", dir);
  EXPECT_NE(e.find("scene.json:3:73"), std::string::npos) << e;
  EXPECT_NE(e.find("roughness must be <= 10; found 20 (the largest texel of 'r.exr', 20 at "
                   "column 1, row 0 from the top)"),
            std::string::npos)
      << e;
  // The same image scaled into range passes: the check sees the scaled texels.
  EXPECT_EQ(
      materialErrorOf(
          R"({"type": "cook_torrance", "roughness": {"texture": "r.exr", "scale": 0.25}})", dir),
      "");
}

TEST(FloatTextureValue, MistakesAreLocated) {
  auto dir = testing::textureTestDir();
  std::string e =
      materialErrorOf(R"({"type": "ward", "roughness": {"checkerboard": [0.1, "x"]}})", dir);
  EXPECT_NE(e.find("takes a finite number"), std::string::npos) << e;
  e = materialErrorOf(
      R"({"type": "ward", "roughness": {"checkerboard": [0.1, 0.2], "remap": "sqr"}})", dir);
  EXPECT_NE(e.find("did you mean 'sqrt'"), std::string::npos) << e;
  e = materialErrorOf(R"({"type": "ward", "roughness": {"texture": "nothere.png"}})", dir);
  EXPECT_NE(e.find("nothere.png"), std::string::npos) << e;
  EXPECT_NE(e.find("does not exist"), std::string::npos) << e;
  e = materialErrorOf(R"({"type": "ward", "roughness": {"texture": "x.png", "channel": "a"}})",
                      dir);
  EXPECT_NE(e.find("unknown channel 'a'"), std::string::npos) << e;
  // Indices of refraction are not texturable: refused as such, saying what is.
  e = materialErrorOf(R"({"type": "dielectric", "eta": {"checkerboard": [1.4, 1.5]}})", dir);
  EXPECT_NE(e.find("eta does not take a texture"), std::string::npos) << e;
  EXPECT_NE(e.find("a mix's weight"), std::string::npos) << e;
}

// A mix of two materials named beside it, with `weight`.
std::string mixScene(const std::string& weight) {
  return R"({
  "camera": {"position": [0, 0, -4], "look_at": [0, 0, 0], "fov": 40, "resolution": [8, 8]},
  "materials": {"a": {"type": "lambert", "kd": 0.2}, "b": {"type": "lambert", "kd": 0.8},
    "m": {"type": "mix", "materials": ["a", "b"], "weight": )" +
         weight + R"(}},
  "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}],
  "lights": [{"type": "environment", "radiance": 1}]
})";
}

TEST(FloatTextureValue, MixWeightTakesAScalarTexture) {
  auto dir = testing::textureTestDir();
  SceneDescription s = parseScene(mixScene(R"({"checkerboard": [0.2, 0.9], "uv_scale": [4, 4]})"),
                                  (dir / "scene.json").string());
  const MaterialDescription& m = s.materials[2];
  ASSERT_EQ(m.type, MaterialType::Mix);
  ASSERT_TRUE(m.mixWeightTexture);
  EXPECT_EQ(m.mixWeightTexture->kind, FloatTexture::Kind::Checkerboard);
  EXPECT_FLOAT_EQ(m.mixWeightTexture->minValue(), 0.2f);
  EXPECT_FLOAT_EQ(m.mixWeightTexture->maxValue(), 0.9f);
  EXPECT_EQ(m.mixWeightTexture->mapping.scale, Vec2(4.0f));
}

TEST(FloatTextureValue, MixWeightTextureOutsideZeroToOneIsRefusedAtTheSquare) {
  auto dir = testing::textureTestDir();
  std::string e;
  try {
    parseScene(mixScene(R"({"checkerboard": [0.2, 1.5]})"), (dir / "scene.json").string());
  } catch (const Error& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("weight must be in [0, 1] (the share of the first material); found 1.5"),
            std::string::npos)
      << e;
  // Line 4, at the second square's number.
  EXPECT_NE(e.find("scene.json:4:84: "), std::string::npos) << e;
}

}  // namespace
}  // namespace prisme
