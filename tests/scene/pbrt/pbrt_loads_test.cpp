// What the importer writes, the scene loader accepts: every untextured material, light and
// shape kind in one scene goes through parseScene, with its checks of keys and ranges.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "pbrt_test_support.h"
#include "scene/scene_loader.h"

namespace prisme::pbrt {
namespace {

TEST(PbrtLoads, EveryTranslatedMaterialLightAndShapeLoads) {
  Conversion c = convertText(
      std::string(testing::kCamera) +
          "MakeNamedMaterial \"a\" \"string type\" \"diffuse\" \"rgb reflectance\" [0.9 0.2 0.1]\n"
          "MakeNamedMaterial \"b\" \"string type\" \"conductor\" \"float roughness\" 0.1\n"
          "MakeNamedMaterial \"c\" \"string type\" \"conductor\" \"spectrum eta\" \"metal-Ag-eta\" "
          "\"spectrum k\" \"metal-Ag-k\"\n"
          "MakeNamedMaterial \"d\" \"string type\" \"conductor\" \"rgb eta\" [0.2 0.9 1.1] "
          "\"rgb k\" [3.9 2.4 2.2] \"float uroughness\" 0.05 \"float vroughness\" 0.2\n"
          "MakeNamedMaterial \"e\" \"string type\" \"dielectric\" \"float roughness\" 0.05\n"
          "MakeNamedMaterial \"f\" \"string type\" \"coateddiffuse\" \"rgb reflectance\" "
          "[0.8 0.3 0.2]\n"
          "MakeNamedMaterial \"g\" \"string type\" \"mix\" \"string materials\" [\"a\" \"e\"]\n"
          "NamedMaterial \"f\"\nShape \"sphere\"\n"
          "NamedMaterial \"g\"\nScale 1 2 1\nShape \"sphere\"\n"
          "AttributeBegin\nAreaLightSource \"diffuse\" \"blackbody L\" 5500\n"
          "Shape \"bilinearmesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0 1 1 0]\nAttributeEnd\n"
          "LightSource \"spot\" \"point3 from\" [0 5 0] \"point3 to\" [0 0 0] \"float power\" 10\n"
          "LightSource \"distant\" \"spectrum L\" \"stdillum-A\" \"float illuminance\" 3\n"
          "LightSource \"infinite\" \"blackbody L\" 6500\n",
      "test.pbrt", "test.json");
  EXPECT_TRUE(c.warnings.empty()) << c.warnings[0];
  SceneDescription s;
  ASSERT_NO_THROW(s = parseScene(c.json, "test.json")) << c.json;
  EXPECT_EQ(s.materials.size(), 7u);
  ASSERT_EQ(s.shapes.size(), 3u);
  // The stretched sphere is a tessellated ellipsoid twice as tall as wide.
  ASSERT_EQ(s.shapes[1].kind, ShapeDescription::Kind::Mesh);
  float top = 0.0f, side = 0.0f;
  for (const Vec3& p : s.shapes[1].mesh.positions) {
    top = std::max(top, p.y);
    side = std::max(side, p.x);
  }
  EXPECT_NEAR(top, 2.0f, 1e-3f);
  EXPECT_NEAR(side, 1.0f, 1e-2f);
  EXPECT_TRUE(s.shapes[2].emission.has_value());
  EXPECT_EQ(s.lights.size(), 3u);
}

// pbrt's sphere has its pole on z and u = 0 along its x: the loaded sphere keeps both, turned
// with the sphere, and keeps its centre and radius.
TEST(PbrtLoads, ASphereKeepsPbrtsPoleAndTurnsWithItsTransform) {
  struct Case {
    std::string transform;
    Vec3 pole, uZero;
    float radius;
  };
  for (const Case& k : std::vector<Case>{
           {"Translate 1 2 3\n", Vec3(0, 0, 1), Vec3(1, 0, 0), 0.5f},
           {"Translate 1 2 3\nRotate 90 1 0 0\n", Vec3(0, -1, 0), Vec3(1, 0, 0), 0.5f},
           {"Translate 1 2 3\nRotate 90 0 1 0\nScale 2 2 2\n", Vec3(1, 0, 0), Vec3(0, 0, -1),
            1.0f}}) {
    Conversion c = convertText(
        std::string(testing::kCamera) + k.transform + "Shape \"sphere\" \"float radius\" 0.5\n",
        "test.pbrt", "test.json");
    SceneDescription s = parseScene(c.json, "test.json");
    ASSERT_EQ(s.shapes.size(), 1u);
    const ShapeDescription& sphere = s.shapes[0];
    ASSERT_EQ(sphere.kind, ShapeDescription::Kind::Sphere) << c.json;
    EXPECT_NEAR(glm::length(sphere.center - Vec3(1, 2, 3)), 0.0f, 1e-5f) << k.transform;
    EXPECT_NEAR(sphere.radius, k.radius, 1e-5f) << k.transform;
    EXPECT_NEAR(glm::length(sphere.sphereFrame * Vec3(0, 1, 0) - k.pole), 0.0f, 1e-5f)
        << k.transform << c.json;
    EXPECT_NEAR(glm::length(sphere.sphereFrame * Vec3(1, 0, 0) - k.uZero), 0.0f, 1e-5f)
        << k.transform << c.json;
  }
}

// A loader error is moved to the pbrt directive its JSON line came from. A mesh converts to
// one long line: reading the location off it once overflowed the stack (std::regex recursed
// per character), and the message quoted the whole line.
TEST(PbrtLoads, ALoaderErrorInAHugeMeshIsLocatedAtItsDirectiveWithAShortQuote) {
  std::string points, indices;
  const int n = 100000;
  for (int i = 0; i < n; ++i)
    points += std::to_string(i % 100) + " 0 " + std::to_string(i / 100) + " ";
  for (int i = 0; i + 2 < n; ++i)
    indices += std::to_string(i) + " " + std::to_string(i + 1) + " " + std::to_string(i + 2) + " ";
  const std::string path = ::testing::TempDir() + "huge_mesh.pbrt";
  const std::string text = std::string(testing::kCamera) +
                           "Shape \"trianglemesh\" \"integer indices\" [" + indices +
                           "] \"point3 P\" [" + points + "1e39 0 0]\n";
  std::ofstream(path, std::ios::binary) << text;
  Conversion c = convertText(text, path, path + ".json");
  try {
    parseConverted(c, path + ".json");
    ADD_FAILURE() << "a coordinate beyond float's range was accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ":5:1: error: coordinate 1e+39 of 'positions[100000]'", 0), 0u)
        << what.substr(0, 300);
    EXPECT_NE(what.find("(this directive converts to: {\"type\": \"triangles\""), std::string::npos)
        << what.substr(0, 300);
    EXPECT_LT(what.size(), 1000u) << what.substr(0, 300);
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace prisme::pbrt
