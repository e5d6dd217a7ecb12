// Every scene of the material gallery and of the fluorescence scenes renders in every
// representation, without a single NaN or infinite sample (the hard cases: grazing rims,
// glass, sharp lobes, measured metals, measured bispectral matrices).
#include <gtest/gtest.h>

#include <filesystem>

#include "integrators/render.h"
#include "integrators/scene_geometry.h"
#include "scene/scene_loader.h"

namespace prisme {
namespace {

TEST(MaterialGallery, EverySceneRendersInEveryRepresentationWithoutNonFiniteSamples) {
  int scenes = 0;
  for (const char* dir : {"/scenes/materials", "/scenes/fluorescence"})
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(PRISME_SOURCE_DIR) + dir)) {
      if (entry.path().extension() != ".json") continue;
      SceneDescription scene = loadScene(entry.path().string());
      scene.camera.height = scene.camera.height * 40 / scene.camera.width;
      scene.camera.width = 40;
      SceneGeometry geometry(scene);
      for (const char* repr : {"rgb", "meyer", "hero:4", "full:10"}) {
        RenderOptions o;
        o.representation = repr;
        o.spp = 4;
        RenderResult r = render(scene, geometry, o);
        EXPECT_EQ(r.stats.nonFiniteSamples, 0u) << entry.path().filename() << " " << repr;
        Vec3d mean = r.film.meanXyz();
        EXPECT_TRUE(std::isfinite(mean.y)) << entry.path().filename() << " " << repr;
        // rgb and meyer cannot see a black light: its spectrum lies outside the sRGB gamut
        // and is zero at Meyer's four wavelengths. Everywhere else the image has light.
        bool blackLight = entry.path().filename() == "under_blacklight.json";
        bool spectral = std::string(repr) == "hero:4" || std::string(repr) == "full:10";
        if (spectral || !blackLight) {
          EXPECT_GT(mean.y, 0.0) << entry.path().filename() << " " << repr;
        }
      }
      ++scenes;
    }
  EXPECT_GE(scenes, 11);
}

}  // namespace
}  // namespace prisme
