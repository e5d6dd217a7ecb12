// The uv derivatives per pixel (SurfaceInteraction::computeUvDifferentials): the exact
// solution when dpdx and dpdy lie in the tangent plane, analytic values on a quad seen by a
// camera, and zero, never NaN, for degenerate parameterisations and footprints.
#include "geometry/interaction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "geometry/embree_scene.h"
#include "geometry/shapes.h"
#include "geometry/surface_partials.h"
#include "scene/camera.h"

namespace prisme {
namespace {

bool finite(Vec2 v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}

TEST(UvDifferentials, SolveRecoversTheDerivativesOfAShearedParameterisation) {
  SurfaceInteraction si;
  si.dpdu = Vec3(2.0f, 0.0f, 0.0f);
  si.dpdv = Vec3(1.0f, 3.0f, 0.0f);
  const Vec3 normal(0.0f, 0.0f, 1.0f);
  // dp = dpdu du + dpdv dv; a component along the normal is not in the plane and is
  // ignored by the least-squares solve.
  const Vec3 dpdx = 0.1f * si.dpdu + 0.2f * si.dpdv + 0.7f * normal;
  const Vec3 dpdy = -0.03f * si.dpdu + 0.5f * si.dpdv;
  si.computeUvDifferentials(dpdx, dpdy);
  EXPECT_NEAR(si.duvdx.x, 0.1f, 1e-6f);
  EXPECT_NEAR(si.duvdx.y, 0.2f, 1e-6f);
  EXPECT_NEAR(si.duvdy.x, -0.03f, 1e-6f);
  EXPECT_NEAR(si.duvdy.y, 0.5f, 1e-6f);
  UvFootprint f = si.uvFootprint();
  EXPECT_EQ(f.duvdx, si.duvdx);
  EXPECT_EQ(f.duvdy, si.duvdy);
}

TEST(UvDifferentials, QuadFacingTheCameraChangesUvByThePixelWidthOverItsSize) {
  // A 4 x 2 quad (uv 0..1 along each side) at distance 6 in front of a camera: a pixel is
  // w = 6 * 2 tan(20°) / 48 wide on it, so |du/dx| = w / 4, |dv/dy| = w / 2, the others 0.
  EmbreeScene scene;
  scene.addMesh(makeQuad({-2, -1, 6}, {2, -1, 6}, {2, 1, 6}, {-2, 1, 6}));
  scene.commit();
  CameraDescription d;
  d.position = Vec3(0.0f);
  d.lookAt = Vec3(0.0f, 0.0f, 1.0f);
  d.verticalFovDegrees = 40.0f;
  d.width = 64;
  d.height = 48;
  Camera camera(d);
  Ray ray = camera.generateRay(32.0f, 24.0f);
  Hit hit;
  ASSERT_TRUE(scene.intersect(ray, hit));
  SurfaceInteraction si = scene.interaction(ray, hit, true);
  EXPECT_NEAR(glm::length(si.dpdv), 2.0f, 1e-5f);
  Camera::PositionDifferentials dp = camera.approximateDpDxy(si.p, si.ng, 1);
  si.computeUvDifferentials(dp.dpdx, dp.dpdy);
  const float w = 6.0f * 2.0f * std::tan(glm::radians(20.0f)) / 48.0f;
  EXPECT_NEAR(std::abs(si.duvdx.x), w / 4.0f, 1e-5f * w);
  EXPECT_NEAR(si.duvdx.y, 0.0f, 1e-6f * w);
  EXPECT_NEAR(si.duvdy.x, 0.0f, 1e-6f * w);
  EXPECT_NEAR(std::abs(si.duvdy.y), w / 2.0f, 1e-5f * w);
  // A texture of 256 x 256 texels behind uv_scale 2 sees 2 max(w/4 * 512, w/2 * 512) texels.
  EXPECT_NEAR(si.uvFootprint().texels(Vec2(2.0f), 256, 256), 2.0f * (w / 2.0f) * 512.0f,
              1e-4f * w * 512.0f);
}

TEST(UvDifferentials, WithoutTangentsAMeshHitHasNoDpdv) {
  EmbreeScene scene;
  scene.addMesh(makeQuad({-2, -1, 6}, {2, -1, 6}, {2, 1, 6}, {-2, 1, 6}));
  scene.commit();
  Ray ray{Vec3(0.0f), Vec3(0.0f, 0.0f, 1.0f)};
  Hit hit;
  ASSERT_TRUE(scene.intersect(ray, hit));
  EXPECT_EQ(scene.interaction(ray, hit, false).dpdv, Vec3(0.0f));
}

// What meshInteraction does with the partials: a fallback tangent for a zero dpdu.
SurfaceInteraction withPartials(const SurfacePartials& sp) {
  SurfaceInteraction si;
  si.dpdu = sp.dpdu == Vec3(0.0f) ? Vec3(1.0f, 0.0f, 0.0f) : sp.dpdu;
  si.dpdv = sp.dpdv;
  return si;
}

TEST(UvDifferentials, DegenerateTrianglesGiveZeroDerivativesAndNoNaN) {
  const Vec3 dpdx(0.01f, 0.02f, 0.0f), dpdy(-0.02f, 0.01f, 0.003f);
  const Vec2 duv1(1.0f, 0.0f), duv2(0.0f, 1.0f);
  struct Case {
    const char* name;
    Vec3 dp1, dp2;
    Vec2 uv1, uv2;
    bool hasArea;
  };
  const Case cases[] = {
      // Zero area (the face normal is zero): collinear corners, coincident ones.
      {"collinear", Vec3(1, 0, 0), Vec3(2, 0, 0), duv1, duv2, false},
      {"a point", Vec3(0.0f), Vec3(0.0f), duv1, duv2, false},
      // Collinear corners not caught by the face normal: parallel partials.
      {"collinear with area test", Vec3(1, 1, 0), Vec3(2, 2, 0), duv1, duv2, true},
      // A proper triangle whose corners share one uv, or uvs along a line.
      {"one uv", Vec3(1, 0, 0), Vec3(0, 1, 0), Vec2(0.0f), Vec2(0.0f), true},
      {"uvs on a line", Vec3(1, 0, 0), Vec3(0, 1, 0), Vec2(1, 1), Vec2(2, 2), true},
  };
  for (const Case& c : cases) {
    SurfaceInteraction si = withPartials(trianglePartials(c.dp1, c.dp2, c.uv1, c.uv2, c.hasArea));
    EXPECT_TRUE(isFinite(si.dpdu)) << c.name;
    EXPECT_TRUE(isFinite(si.dpdv)) << c.name;
    si.computeUvDifferentials(dpdx, dpdy);
    EXPECT_EQ(si.duvdx, Vec2(0.0f)) << c.name;
    EXPECT_EQ(si.duvdy, Vec2(0.0f)) << c.name;
  }
}

TEST(UvDifferentials, NonFiniteOrGrazingFootprintsGiveZeroNotNaN) {
  SurfaceInteraction si;
  si.dpdu = Vec3(1.0f, 0.0f, 0.0f);
  si.dpdv = Vec3(0.0f, 1.0f, 0.0f);
  const float inf = std::numeric_limits<float>::infinity(),
              nan = std::numeric_limits<float>::quiet_NaN();
  for (Vec3 bad : {Vec3(inf, 0.0f, 0.0f), Vec3(nan, 0.0f, 0.0f), Vec3(0.0f, -inf, 1.0f)}) {
    si.computeUvDifferentials(bad, Vec3(0.0f, 0.1f, 0.0f));
    EXPECT_EQ(si.duvdx, Vec2(0.0f));
    EXPECT_EQ(si.duvdy, Vec2(0.0f));
  }
  // A huge but finite footprint is clamped to 1e8, and stays finite.
  si.computeUvDifferentials(Vec3(3e38f, 0.0f, 0.0f), Vec3(0.0f));
  EXPECT_TRUE(finite(si.duvdx));
  EXPECT_LE(std::abs(si.duvdx.x), 1e8f);
  // A ray in the tangent plane: the camera's approximation is not finite; the solve gives 0.
  CameraDescription d;
  Camera camera(d);
  Camera::PositionDifferentials dp =
      camera.approximateDpDxy(Vec3(0.0f, 0.0f, 5.0f), Vec3(0.0f, 1.0f, 0.0f), 1);
  si.computeUvDifferentials(dp.dpdx, dp.dpdy);
  EXPECT_TRUE(finite(si.duvdx));
  EXPECT_TRUE(finite(si.duvdy));
}

}  // namespace
}  // namespace prisme
