// full:STEP pads its spectra to a multiple of four lanes. Every lane must hold a valid
// parameter: a measured metal's index was 0 in the padding lane, which made the Fresnel
// term 0/0 at exactly normal incidence and a NaN sample in scenes/materials/metals.json.
#include <gtest/gtest.h>

#include "materials/material.h"
#include "scene/scene_loader.h"
#include "spectral/bins_representation.h"

namespace prisme {
namespace {

TEST(PaddingLanes, MeasuredConductorAtNormalIncidenceIsFiniteInEveryLane) {
  BinsRepresentation<96> repr(5.0);  // 95 bins in 96 lanes
  ASSERT_EQ(repr.channelCount(), 95);
  for (const char* metal : {"gold", "silver", "copper", "aluminium"}) {
    SceneDescription scene = parseScene(
        std::string(R"({"camera": {}, "materials": {"m": {"type": "conductor", "metal": ")") +
            metal + "\"}}}",
        "<metal>");
    Material<BinsRepresentation<96>> m(repr, scene.materials, 0);
    auto wl = repr.sampleWavelengths(0.5f);
    auto bsdf = m.bsdf(repr, wl, -1);
    auto s = bsdf.sample(Vec3(0.0f, 0.0f, 1.0f), 0.5f, Vec2(0.5f, 0.5f));
    ASSERT_TRUE(s) << metal;
    for (int c = 0; c < 96; ++c) EXPECT_TRUE(std::isfinite(s->weight[c])) << metal << " lane " << c;
  }
}

TEST(PaddingLanes, ProjectedSpectraRepeatTheLastBinAndNeverReachTheImage) {
  BinsRepresentation<96> repr(5.0);
  auto wl = repr.sampleWavelengths(0.5f);
  EXPECT_EQ(wl.nm[95], 830.0f);
  EXPECT_EQ(wl.weight[95], 0.0f);
  PiecewiseLinearCurve ramp({360.0, 830.0}, {1.0, 2.0}, "ramp");
  auto s = repr.project(ramp, CurveRole::Reflectance, wl);
  EXPECT_FLOAT_EQ(s[95], s[94]);
  // The padding lane carries no XYZ weight: a huge value there changes nothing.
  auto t = s;
  t[95] = 1e30f;
  EXPECT_EQ(repr.toXyz(s, wl), repr.toXyz(t, wl));
}

}  // namespace
}  // namespace prisme
