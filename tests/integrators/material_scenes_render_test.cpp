// Every scene of the material gallery renders in every representation, without a single
// NaN or infinite sample (the hard cases: grazing rims, glass, sharp lobes, measured metals).
#include <gtest/gtest.h>

#include <filesystem>

#include "integrators/render.h"
#include "integrators/scene_geometry.h"
#include "scene/scene_loader.h"

namespace prisme {
namespace {

TEST(MaterialGallery, EverySceneRendersInEveryRepresentationWithoutNonFiniteSamples) {
  int scenes = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(PRISME_SOURCE_DIR "/scenes/materials")) {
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
      EXPECT_TRUE(std::isfinite(mean.y) && mean.y > 0.0) << entry.path().filename() << " " << repr;
    }
    ++scenes;
  }
  EXPECT_GE(scenes, 8);
}

}  // namespace
}  // namespace prisme
