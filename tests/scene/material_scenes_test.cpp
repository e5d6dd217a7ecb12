// Every scene of the material gallery (scenes/materials/*.json) loads: the renders of
// tools/scene_sheet.sh can only fail for rendering reasons, never for a typo in a scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "scene/scene_loader.h"

namespace prisme {
namespace {

const std::filesystem::path kDir = std::filesystem::path(PRISME_SOURCE_DIR) / "scenes/materials";

std::vector<std::filesystem::path> sceneFiles() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(kDir))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(MaterialScenes, EverySceneLoadsAsARowOfSpheresWithALight) {
  std::vector<std::filesystem::path> files = sceneFiles();
  ASSERT_GE(files.size(), 9u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    SceneDescription s;
    try {
      s = loadScene(file.string());
    } catch (const Error& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    int spheres = 0, emitters = 0;
    for (const ShapeDescription& shape : s.shapes) {
      if (shape.kind == ShapeDescription::Kind::Sphere) ++spheres;
      if (shape.emission) ++emitters;
    }
    EXPECT_GE(spheres, 4);
    EXPECT_GE(emitters + static_cast<int>(s.lights.size()), 1);
    EXPECT_EQ(s.render.representation, "full:5");
    EXPECT_GE(s.render.spp, 64);
    EXPECT_LE(s.camera.width * s.camera.height, 320 * 192);
  }
}

// Between them the scenes show every reflection model the loader knows (the ambient term
// has no scene: it belongs to the local model, see scenes/materials/README.md).
TEST(MaterialScenes, TogetherTheyCoverEveryModel) {
  std::set<MaterialType> seen;
  bool dispersive = false, anisotropic = false, conductorFresnel = false;
  for (const auto& file : sceneFiles()) {
    SceneDescription s = loadScene(file.string());
    for (const MaterialDescription& m : s.materials) {
      seen.insert(m.type);
      dispersive = dispersive || m.dispersive;
      anisotropic = anisotropic || m.alphaX != m.alphaY;
      conductorFresnel = conductorFresnel || (m.type == MaterialType::CookTorrance &&
                                              m.fresnel == MaterialDescription::Fresnel::Conductor);
    }
  }
  for (MaterialType t :
       {MaterialType::Lambert, MaterialType::Phong, MaterialType::PhongClassic,
        MaterialType::BlinnPhong, MaterialType::Dielectric, MaterialType::Conductor,
        MaterialType::CookTorrance, MaterialType::Ward, MaterialType::Mix})
    EXPECT_TRUE(seen.count(t)) << "no scene uses material type " << static_cast<int>(t);
  EXPECT_TRUE(dispersive);
  EXPECT_TRUE(anisotropic);
  EXPECT_TRUE(conductorFresnel);
}

}  // namespace
}  // namespace prisme
