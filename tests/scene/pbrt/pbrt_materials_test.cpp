// pbrt-v4 materials with float textures: a textured roughness becomes prisme's scalar
// texture, with pbrt-v4's RoughnessToAlpha (sqrt under remaproughness) applied after
// filtering as pbrt-v4 does, and image textures read as pbrt-v4 reads them (first channel,
// sRGB for a .png unless "encoding" says otherwise).
#include <gtest/gtest.h>

#include <cmath>

#include "../../textures/texture_files.h"
#include "pbrt_test_support.h"
#include "scene/scene_loader.h"

namespace prisme::pbrt {
namespace {

using testing::convert;
using testing::Converted;
using testing::kCamera;

std::string world(const std::string& body) {
  return std::string(kCamera) + body;
}

TEST(PbrtMaterials, TexturedConductorRoughnessIsAScalarTextureWithTheSqrtRemap) {
  Converted c = convert(
      world("Texture \"r\" \"float\" \"imagemap\" \"string filename\" \"rough.png\"\n"
            "Texture \"q\" \"float\" \"checkerboard\" \"float tex1\" 0.04 \"float tex2\" 0.25\n"
            "MakeNamedMaterial \"a\" \"string type\" \"conductor\" \"texture roughness\" \"r\"\n"
            "MakeNamedMaterial \"b\" \"string type\" \"conductor\" \"texture roughness\" \"q\" "
            "\"bool remaproughness\" false\n"
            "MakeNamedMaterial \"c\" \"string type\" \"conductor\" \"float uroughness\" 0.09 "
            "\"texture vroughness\" \"q\"\n"));
  EXPECT_TRUE(c.conversion.warnings.empty()) << c.warnings();
  const json::Value& a = c.material("a");
  EXPECT_EQ(a.find("type")->asString(), "cook_torrance");  // a texture counts as rough
  const json::Value& ra = *a.find("roughness");
  ASSERT_TRUE(ra.isObject());
  EXPECT_EQ(ra.find("remap")->asString(), "sqrt");
  EXPECT_EQ(ra.find("channel")->asString(), "r");      // pbrt-v4 reads channel 0
  EXPECT_EQ(ra.find("encoding")->asString(), "srgb");  // pbrt-v4's default for .png
  const json::Value& rb = *c.material("b").find("roughness");
  EXPECT_EQ(rb.find("remap"), nullptr);
  EXPECT_DOUBLE_EQ(rb.find("checkerboard")->items()[1].asNumber(), 0.25);
  const json::Value& rc = *c.material("c").find("roughness");
  ASSERT_TRUE(rc.isArray());
  EXPECT_DOUBLE_EQ(rc[0].asNumber(), 0.3);  // sqrt(0.09)
  EXPECT_EQ(rc[1].find("remap")->asString(), "sqrt");
}

TEST(PbrtMaterials, TexturedDielectricRoughnessIsRoughAndLinearFilesStayLinear) {
  Converted c = convert(world(
      "Texture \"r\" \"float\" \"imagemap\" \"string filename\" \"rough.exr\"\n"
      "MakeNamedMaterial \"g\" \"string type\" \"dielectric\" \"texture roughness\" \"r\"\n"));
  const json::Value& g = c.material("g");
  EXPECT_EQ(g.find("distribution")->asString(), "ggx");
  const json::Value& r = *g.find("roughness");
  EXPECT_EQ(r.find("encoding"), nullptr);  // linear, prisme's default for scalar textures
  EXPECT_EQ(r.find("remap")->asString(), "sqrt");
}

TEST(PbrtMaterials, ImportedRoughnessTextureLoadsAsTheSquareRootOfTheFilteredTexel) {
  auto dir = prisme::testing::textureTestDir();
  // 0.04 and 0.36 stored linearly: alphas 0.2 and 0.6, and sqrt(0.2) between the centres.
  prisme::testing::writeImage(dir / "rough.exr", 2, 1, 1, {0.04f, 0.36f}, StoredAs::Float);
  Conversion conv =
      convertText(world("Texture \"r\" \"float\" \"imagemap\" \"string filename\" \"rough.exr\" "
                        "\"string wrap\" \"clamp\"\n"
                        "Material \"conductor\" \"texture roughness\" \"r\"\n"
                        "Shape \"sphere\" \"float radius\" 1\n"),
                  (dir / "test.pbrt").string(), (dir / "test.json").string());
  SceneDescription s = parseScene(conv.json, (dir / "test.json").string());
  ASSERT_EQ(s.materials.size(), 1u);
  const MaterialDescription& m = s.materials[0];
  ASSERT_TRUE(m.alphaXTexture);
  EXPECT_NEAR(m.alphaXTexture->eval(Vec2(0.25f, 0.5f)), 0.2f, 1e-6f);
  EXPECT_NEAR(m.alphaXTexture->eval(Vec2(0.75f, 0.5f)), 0.6f, 1e-6f);
  EXPECT_NEAR(m.alphaXTexture->eval(Vec2(0.5f, 0.5f)), std::sqrt(0.2f), 1e-6f);
  EXPECT_FLOAT_EQ(m.alphaX, 0.6f);
}

// pbrt-v4 draws the second material with probability amount: with a texture the two swap
// places, so that the texture is prisme's weight (the first material's share) as it stands.
TEST(PbrtMaterials, TexturedMixAmountBecomesTheWeightOfTheSecondMaterial) {
  auto dir = prisme::testing::textureTestDir();
  Conversion conv = convertText(
      world(
          "Texture \"t\" \"float\" \"checkerboard\" \"float tex1\" 0.1 \"float tex2\" 0.7\n"
          "MakeNamedMaterial \"x\" \"string type\" \"diffuse\" \"rgb reflectance\" [0.2 0.2 0.2]\n"
          "MakeNamedMaterial \"y\" \"string type\" \"diffuse\" \"rgb reflectance\" [0.8 0.8 0.8]\n"
          "MakeNamedMaterial \"m\" \"string type\" \"mix\" \"string materials\" [\"x\" \"y\"] "
          "\"texture amount\" \"t\"\n"
          "NamedMaterial \"m\"\n"
          "Shape \"sphere\" \"float radius\" 1\n"),
      (dir / "test.pbrt").string(), (dir / "test.json").string());
  EXPECT_TRUE(conv.warnings.empty());
  SceneDescription s = parseScene(conv.json, (dir / "test.json").string());
  const MaterialDescription* mix = nullptr;
  for (const MaterialDescription& m : s.materials)
    if (m.type == MaterialType::Mix) mix = &m;
  ASSERT_TRUE(mix);
  ASSERT_TRUE(mix->mixWeightTexture);
  EXPECT_FLOAT_EQ(mix->mixWeightTexture->minValue(), 0.1f);
  EXPECT_FLOAT_EQ(mix->mixWeightTexture->maxValue(), 0.7f);
  EXPECT_EQ(s.materials[static_cast<size_t>(mix->mixA)].name, "y");
  EXPECT_EQ(s.materials[static_cast<size_t>(mix->mixB)].name, "x");
}

// pbrt-v4's conductor takes eta and k as (unbounded) spectrum textures: an imagemap becomes
// prisme's index texture.
TEST(PbrtMaterials, ConductorEtaImagemapBecomesAnIndexTexture) {
  auto dir = prisme::testing::textureTestDir();
  prisme::testing::writeImage(dir / "eta.exr", 1, 1, 3, {0.2f, 0.9f, 1.1f}, StoredAs::Float);
  Conversion conv = convertText(
      world("Texture \"e\" \"spectrum\" \"imagemap\" \"string filename\" \"eta.exr\"\n"
            "Material \"conductor\" \"texture eta\" \"e\" \"spectrum k\" [300 3 800 3]\n"
            "Shape \"sphere\" \"float radius\" 1\n"),
      (dir / "test.pbrt").string(), (dir / "test.json").string());
  EXPECT_TRUE(conv.warnings.empty());
  SceneDescription s = parseScene(conv.json, (dir / "test.json").string());
  ASSERT_EQ(s.materials.size(), 1u);
  const MaterialDescription& m = s.materials[0];
  ASSERT_TRUE(m.etaTexture);
  EXPECT_FLOAT_EQ(m.etaTexture->valueScale, 2.2f);
  EXPECT_FALSE(m.kTexture);
  EXPECT_NEAR(m.k->eval(550.0), 3.0, 1e-9);
}

TEST(PbrtMaterials, ConstantMixAmountIsTheSecondMaterialsShare) {
  auto dir = prisme::testing::textureTestDir();
  Conversion conv = convertText(
      world("MakeNamedMaterial \"x\" \"string type\" \"diffuse\"\n"
            "MakeNamedMaterial \"y\" \"string type\" \"diffuse\"\n"
            "MakeNamedMaterial \"m\" \"string type\" \"mix\" \"string materials\" [\"x\" \"y\"] "
            "\"float amount\" 0.25\n"
            "NamedMaterial \"m\"\n"
            "Shape \"sphere\" \"float radius\" 1\n"),
      (dir / "test.pbrt").string(), (dir / "test.json").string());
  SceneDescription s = parseScene(conv.json, (dir / "test.json").string());
  const MaterialDescription* mix = nullptr;
  for (const MaterialDescription& m : s.materials)
    if (m.type == MaterialType::Mix) mix = &m;
  ASSERT_TRUE(mix);
  EXPECT_FALSE(mix->mixWeightTexture);
  EXPECT_FLOAT_EQ(mix->mixWeight, 0.75f);
  EXPECT_EQ(s.materials[static_cast<size_t>(mix->mixA)].name, "x");
}

}  // namespace
}  // namespace prisme::pbrt
