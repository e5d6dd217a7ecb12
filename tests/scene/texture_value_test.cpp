// Texture values in scene files: what they parse to and the located errors for bad ones.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "../support/material_scene.h"
#include "../textures/texture_files.h"
#include "core/error.h"
#include "scene/scene_loader.h"
#include "textures/tile_cache.h"

namespace prisme {
namespace {

using testing::materialErrorOf;
using testing::parseMaterialScene;
using testing::sceneWithMaterial;

TEST(TextureValue, ImageAndCheckerboardParseWithTheirKeys) {
  auto dir = testing::textureTestDir();
  testing::writeImage(dir / "c.png", 2, 1, 3, {255, 0, 0, 0, 0, 255}, StoredAs::Uint8);
  SceneDescription s = parseScene(
      sceneWithMaterial(R"({"type": "lambert", "kd": {"texture": "c.png", "uv_scale": [4, 2],
                 "uv_offset": [0.5, 0], "wrap": "clamp", "filter": "trilinear", "scale": 0.5}})"),
      (dir / "scene.json").string());
  const MaterialDescription& m = s.materials[0];
  ASSERT_TRUE(m.kdTexture);
  EXPECT_EQ(m.kdTexture->wrap, TextureWrap::Clamp);
  EXPECT_EQ(m.kdTexture->filter, TextureFilter::Trilinear);
  EXPECT_EQ(m.kdTexture->mapping.scale, Vec2(4.0f, 2.0f));
  EXPECT_EQ(m.kdTexture->mapping.offset, Vec2(0.5f, 0.0f));
  EXPECT_EQ(m.kdTexture->image->levels(), 2);  // trilinear builds the pyramid
  // Bottom row of the file is row 0; "scale" multiplies the decoded texel.
  EXPECT_FLOAT_EQ(m.kdTexture->image->level(0).rgb[0].x, 0.5f);
  EXPECT_FLOAT_EQ(m.kdTexture->image->level(0).rgb[1].z, 0.5f);
  EXPECT_EQ(m.kaTexture, m.kdTexture);  // ambient follows a textured kd

  SceneDescription c = parseScene(
      sceneWithMaterial(
          R"({"type": "mirror", "reflectance": {"checkerboard": [0.2, [0.1, 0.5, 0.9]]}})"),
      (dir / "scene.json").string());
  ASSERT_TRUE(c.materials[0].reflectanceTexture);
  EXPECT_EQ(c.materials[0].reflectanceTexture->kind, SpectrumTexture::Kind::Checkerboard);
}

// A texture on a mesh without uvs repeats over every triangle's barycentrics: said at the
// shape. With uvs, or on a sphere (which has its own), nothing is said.
TEST(TextureValue, ATextureOnAMeshWithoutUvsIsNamedAtTheShape) {
  const auto warningsOf = [](const std::string& shape) {
    return parseScene(R"({"camera": {}, "materials": {"m": {"type": "lambert",
        "kd": {"checkerboard": [0.2, 0.8]}}},
      "shapes": [)" + shape +
                          "]}",
                      "uv.json")
        .warnings;
  };
  const std::string triangle =
      R"({"type": "triangles", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
          "indices": [[0, 1, 2]], "material": "m")";
  const auto bare = warningsOf(triangle + "}");
  ASSERT_EQ(bare.size(), 1u);
  EXPECT_EQ(bare[0],
            "uv.json:3:18: material 'm' reads a texture, but this mesh has no uvs: every "
            "triangle repeats the texture over its barycentric coordinates");
  EXPECT_TRUE(warningsOf(triangle + R"(, "uvs": [[0, 0], [1, 0], [0, 1]]})").empty());
  EXPECT_TRUE(warningsOf(R"({"type": "sphere", "radius": 1, "material": "m"})").empty());
}

TEST(TextureValue, MissingFileIsNamedAndLocatedAtTheValue) {
  auto dir = testing::textureTestDir();
  std::string e = materialErrorOf(R"({"type": "lambert", "kd": {"texture": "nothere.png"}})", dir);
  EXPECT_NE(e.find("scene.json:3:60"), std::string::npos) << e;
  EXPECT_NE(e.find("nothere.png"), std::string::npos) << e;
  EXPECT_NE(e.find("does not exist"), std::string::npos) << e;
  EXPECT_NE(e.find("resolved to"), std::string::npos) << e;
}

TEST(TextureValue, UnreadableFileIsNamed) {
  auto dir = testing::textureTestDir();
  { std::ofstream(dir / "junk.png") << "not an image"; }
  std::string e = materialErrorOf(R"({"type": "lambert", "kd": {"texture": "junk.png"}})", dir);
  EXPECT_NE(e.find("cannot read texture"), std::string::npos) << e;
  EXPECT_NE(e.find("junk.png"), std::string::npos) << e;
}

TEST(TextureValue, NonFiniteTexelsAreCountedAndRefused) {
  auto dir = testing::textureTestDir();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  testing::writeImage(dir / "bad.exr", 3, 1, 3, {0.5f, 0.5f, 0.5f, nan, 0, 0, 0, inf, 0},
                      StoredAs::Float);
  std::string e = materialErrorOf(R"({"type": "lambert", "kd": {"texture": "bad.exr"}})", dir);
  EXPECT_NE(e.find("has 2 of 3 texels that are not finite"), std::string::npos) << e;
  EXPECT_NE(e.find("scene.json:3:60"), std::string::npos) << e;
}

TEST(TextureValue, ATiledTextureGivesTheResidentOnesLocatedErrors) {
  auto dir = testing::textureTestDir();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  testing::writeImage(dir / "bad.exr", 3, 1, 3, {0.5f, 0.5f, 0.5f, nan, 0, 0, 0, inf, 0},
                      StoredAs::Float);
  { std::ofstream(dir / "junk.png") << "not an image"; }
  const std::string nonFinite =
      materialErrorOf(R"({"type": "lambert", "kd": {"texture": "bad.exr"}})", dir);
  const std::string junk =
      materialErrorOf(R"({"type": "lambert", "kd": {"texture": "junk.png"}})", dir);
  const std::string roughness = materialErrorOf(
      R"({"type": "ward", "kd": 0, "ks": 0.5, "roughness": {"texture": "bad.exr"}})", dir);
  TileCache& cache = TileCache::textures();
  const size_t old = cache.budget();
  cache.setBudget(16);  // every texture tiled
  EXPECT_EQ(materialErrorOf(R"({"type": "lambert", "kd": {"texture": "bad.exr"}})", dir),
            nonFinite);
  EXPECT_EQ(materialErrorOf(R"({"type": "lambert", "kd": {"texture": "junk.png"}})", dir), junk);
  EXPECT_EQ(
      materialErrorOf(
          R"({"type": "ward", "kd": 0, "ks": 0.5, "roughness": {"texture": "bad.exr"}})", dir),
      roughness);
  cache.setBudget(old);
  EXPECT_NE(nonFinite.find("scene.json:3:60: "), std::string::npos) << nonFinite;
  EXPECT_NE(nonFinite.find("has 2 of 3 texels that are not finite"), std::string::npos);
  EXPECT_NE(roughness.find("has 2 of 3 texels that are not finite"), std::string::npos);
}

TEST(TextureValue, TextureOnAParameterThatCannotTakeOneSaysWhichCan) {
  auto dir = testing::textureTestDir();
  std::string e =
      materialErrorOf(R"({"type": "dielectric", "eta": {"checkerboard": [1.5, 1.6]}})", dir);
  EXPECT_NE(e.find("scene.json:3:52"), std::string::npos) << e;
  EXPECT_NE(e.find("eta does not take a texture; textures apply to kd, ks"), std::string::npos)
      << e;
  e = materialErrorOf(R"({"type": "conductor", "metal": "gold", "k": {"checkerboard": [1, 2]}})",
                      dir);
  EXPECT_NE(e.find("give either 'metal' or 'eta' and 'k'"), std::string::npos) << e;
}

TEST(TextureValue, AmbientCoefficientTakesItsOwnTextureAndIsCheckedAsAReflectance) {
  auto dir = testing::textureTestDir();
  MaterialDescription m =
      parseScene(
          sceneWithMaterial(R"({"type": "phong", "kd": {"checkerboard": [0.1, 0.2]}, "ks": 0.2,
                               "ka": {"checkerboard": [0.3, 0.6]}})"),
          (dir / "scene.json").string())
          .materials[0];
  ASSERT_TRUE(m.kaTexture);
  EXPECT_NE(m.kaTexture, m.kdTexture);
  EXPECT_DOUBLE_EQ(m.kaTexture->maxReflectance(), 0.6);
  std::string e = materialErrorOf(
      R"({"type": "phong", "kd": 0.2, "ks": 0.2, "ka": {"checkerboard": [0.3, 1.6]}})", dir);
  EXPECT_NE(e.find("1.6"), std::string::npos) << e;
}

TEST(TextureValue, UnknownKeysAndNamesGetSuggestions) {
  auto dir = testing::textureTestDir();
  testing::writeImage(dir / "c.png", 1, 1, 3, {10, 20, 30}, StoredAs::Uint8);
  std::string e =
      materialErrorOf(R"({"type": "lambert", "kd": {"texture": "c.png", "wrapp": "clamp"}})", dir);
  EXPECT_NE(e.find("did you mean 'wrap'"), std::string::npos) << e;
  e = materialErrorOf(R"({"type": "lambert", "kd": {"texture": "c.png", "wrap": "repaet"}})", dir);
  EXPECT_NE(e.find("did you mean 'repeat'"), std::string::npos) << e;
  e = materialErrorOf(R"({"type": "lambert", "kd": {"texture": "c.png", "filter": "bilinaer"}})",
                      dir);
  EXPECT_NE(e.find("did you mean 'bilinear'"), std::string::npos) << e;
  e = materialErrorOf(
      R"({"type": "lambert", "kd": {"checkerboard": [0.1, 0.2], "uv_scal": [2, 2]}})", dir);
  EXPECT_NE(e.find("did you mean 'uv_scale'"), std::string::npos) << e;
}

TEST(TextureValue, CheckerboardSquaresAreReflectances) {
  auto dir = testing::textureTestDir();
  std::string e =
      materialErrorOf(R"({"type": "lambert", "kd": {"checkerboard": [0.1, 1.5]}})", dir);
  EXPECT_NE(e.find("scene.json:3:71"), std::string::npos) << e;
  e = materialErrorOf(R"({"type": "lambert", "kd": {"checkerboard": [0.1]}})", dir);
  EXPECT_NE(e.find("expected [A, B]"), std::string::npos) << e;
}

TEST(TextureValue, KdPlusKsIsBoundedByTheTexturesLargestValuePerWavelength) {
  auto dir = testing::textureTestDir();
  // Greys 0.3 and 0.7: kd + ks = 0.7 + 0.3 passes, 0.7 + 0.4 does not.
  std::string ok = materialErrorOf(
      R"({"type": "phong", "kd": {"checkerboard": [0.3, 0.7]}, "ks": 0.3, "n": 10})", dir);
  EXPECT_EQ(ok, "");
  std::string e = materialErrorOf(
      R"({"type": "phong", "kd": {"checkerboard": [0.3, 0.7]}, "ks": 0.4, "n": 10})", dir);
  EXPECT_NE(e.find("kd + ks exceeds 1"), std::string::npos) << e;
}

}  // namespace
}  // namespace prisme
