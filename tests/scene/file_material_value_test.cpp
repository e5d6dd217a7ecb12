// The mappings of file materials onto prisme's models at their edges: intermediate glTF
// metallic values are rounded with a warning, out-of-range factors are errors naming the
// material, and MTL's glass without an index and mirror without a colour get their
// documented defaults.
#include "scene/file_material_value.h"

#include <gtest/gtest.h>

namespace prisme {
namespace {

const SourceLocation kWhere{"model.gltf"};

TEST(FileMaterialValue, IntermediateMetallicIsRoundedToTheNearerEndWithAWarning) {
  std::vector<std::string> warnings;
  MeshFileMaterial m;
  m.baseColor = Vec3(0.5f);
  m.metallic = 0.3f;
  EXPECT_EQ(gltfMaterial(m, "a", kWhere, warnings).type, MaterialType::Lambert);
  m.metallic = 0.7f;
  m.roughness = 0.5f;
  MaterialDescription metal = gltfMaterial(m, "b", kWhere, warnings);
  EXPECT_EQ(metal.type, MaterialType::CookTorrance);
  EXPECT_FLOAT_EQ(metal.alphaX, 0.25f);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("metallic 0.3"), std::string::npos) << warnings[0];
  m.metallic = 1.0f;
  gltfMaterial(m, "c", kWhere, warnings);
  EXPECT_EQ(warnings.size(), 2u);  // the ends are exact
}

TEST(FileMaterialValue, OutOfRangeGltfFactorsAreErrorsNamingTheFileAndMaterial) {
  std::vector<std::string> warnings;
  MeshFileMaterial m;
  m.baseColor = Vec3(1.2f, 0.5f, 0.5f);
  try {
    gltfMaterial(m, "model.gltf:hot", kWhere, warnings);
    FAIL() << "no error";
  } catch (const Error& e) {
    std::string s = e.what();
    EXPECT_NE(s.find("model.gltf: error: material 'model.gltf:hot': baseColorFactor"),
              std::string::npos)
        << s;
  }
  m.baseColor = Vec3(0.5f);
  m.roughness = 1.5f;
  EXPECT_THROW(gltfMaterial(m, "r", kWhere, warnings), Error);
}

TEST(FileMaterialValue, MtlGlassWithoutAnIndexIsEta15AndAMirrorWithoutKsIsWhite) {
  std::vector<std::string> warnings;
  ObjMaterial glass;
  glass.illum = 7;  // Ni left at its default 1
  MaterialDescription d = mtlMaterial(glass, "g", kWhere, warnings);
  EXPECT_EQ(d.type, MaterialType::Dielectric);
  EXPECT_EQ(d.eta->eval(550.0), 1.5);
  ASSERT_EQ(warnings.size(), 1u);
  ObjMaterial mirror;
  mirror.illum = 3;
  d = mtlMaterial(mirror, "m", kWhere, warnings);
  EXPECT_EQ(d.type, MaterialType::Mirror);
  EXPECT_EQ(d.reflectance->eval(550.0), 1.0);
  ObjMaterial dull;  // illum 2 with black Ks: no highlight to draw
  dull.illum = 2;
  dull.kd = Vec3(0.5f);
  EXPECT_EQ(mtlMaterial(dull, "d", kWhere, warnings).type, MaterialType::Lambert);
  EXPECT_EQ(warnings.size(), 1u);
}

// Emission and dissolve are read from the file but not rendered: each is said once.
TEST(FileMaterialValue, MtlEmissionAndDissolveAreNamedAsNotRendered) {
  std::vector<std::string> warnings;
  ObjMaterial lamp;
  lamp.kd = Vec3(0.5f);
  lamp.ke = Vec3(5.0f, 5.0f, 4.0f);
  lamp.dissolve = 0.25f;
  EXPECT_EQ(mtlMaterial(lamp, "lamp", kWhere, warnings).type, MaterialType::Lambert);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("material 'lamp': Ke (emission) 5 5 4 is not rendered"),
            std::string::npos)
      << warnings[0];
  EXPECT_NE(warnings[1].find("material 'lamp': d (dissolve) 0.25 is not rendered"),
            std::string::npos)
      << warnings[1];
  ObjMaterial plain;
  plain.kd = Vec3(0.5f);
  warnings.clear();
  mtlMaterial(plain, "plain", kWhere, warnings);
  EXPECT_TRUE(warnings.empty());
}

}  // namespace
}  // namespace prisme
