// What a render reports of itself: its time includes the scene's preparation for the
// representation, reported apart so that a sweep of continued renders (prisme compare)
// counts it once, as one render of all the samples would.
#include <gtest/gtest.h>

#include "integrator_test_scenes.h"
#include "integrators/render.h"

namespace prisme {
namespace {

TEST(RenderResult, ThePreparationIsPartOfTheRenderTimeAndReportedApart) {
  MaterialDescription grey;
  grey.name = "grey";
  grey.kd = std::make_shared<ConstantCurve>(0.5);
  SceneDescription s = testing::sphereFurnace(grey, 8);
  s.render.spp = 4;
  for (const char* repr : {"rgb", "hero:4", "full:5"}) {
    RenderOptions o;
    o.representation = repr;
    const RenderResult r = render(s, o);
    EXPECT_GT(r.preparationSeconds, 0.0) << repr;
    EXPECT_LT(r.preparationSeconds, r.seconds) << repr << ": the samples take time too";
  }
}

}  // namespace
}  // namespace prisme
