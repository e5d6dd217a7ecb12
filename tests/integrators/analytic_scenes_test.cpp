// The path tracer against analytic answers: the white furnace and inverse-square light.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/shapes.h"
#include "integrator_test_scenes.h"
#include "integrators/render.h"
#include "integrators/scene_geometry.h"
#include "spectral/representation_dispatch.h"

namespace prisme {
namespace {

SceneDescription furnace(float albedo) {
  MaterialDescription m;
  m.kd = std::make_shared<ConstantCurve>(albedo);
  SceneDescription s = testing::sphereFurnace(m, 32);
  s.render.spp = 32;
  return s;
}

struct Stats {
  double mean = 0, stderror = 0;
  int n = 0;
};

// Y over the pixels whose whole footprint lies on the sphere (inside = true) or off it.
Stats sphereStats(const Film& film, const SceneDescription& s, bool inside) {
  // The sphere subtends asin(r / d) from the camera; in raster units its radius is
  // tan(asin(1/4)) / tan(fov/2) * height/2.
  double rad = std::tan(std::asin(0.25)) / std::tan(glm::radians(20.0)) * s.camera.height / 2.0;
  std::vector<double> v;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) {
      double dx = x + 0.5 - film.width() / 2.0, dy = y + 0.5 - film.height() / 2.0;
      double r = std::sqrt(dx * dx + dy * dy);
      if (inside ? r < rad - 1.5 : r > rad + 1.5) v.push_back(film.xyz(x, y).y);
    }
  Stats st;
  st.n = static_cast<int>(v.size());
  for (double x : v) st.mean += x;
  st.mean /= st.n;
  double var = 0;
  for (double x : v) var += (x - st.mean) * (x - st.mean);
  st.stderror = std::sqrt(var / (st.n - 1) / st.n);
  return st;
}

class WhiteFurnace : public ::testing::TestWithParam<const char*> {};

TEST_P(WhiteFurnace, LambertSphereInUniformLightHasTheAnalyticRadiance) {
  for (float albedo : {0.5f, 1.0f}) {
    SceneDescription s = furnace(albedo);
    RenderOptions o;
    o.representation = GetParam();
    RenderResult r = render(s, o);
    EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
    Stats sphere = sphereStats(r.film, s, true);
    Stats background = sphereStats(r.film, s, false);
    ASSERT_GT(sphere.n, 100);
    // A convex sphere sees only the environment: L = albedo * Le, with Le = 1 (Y = 1).
    // Bound: 5 standard errors of the pixel mean, plus 0.2% for the representation's own
    // projection of a flat spectrum.
    EXPECT_NEAR(sphere.mean, albedo, 5 * sphere.stderror + 2e-3)
        << GetParam() << " albedo " << albedo << " stderr " << sphere.stderror;
    EXPECT_NEAR(background.mean, 1.0, 5 * background.stderror + 2e-3) << GetParam();
  }
}

INSTANTIATE_TEST_SUITE_P(EveryRepresentation, WhiteFurnace,
                         ::testing::Values("rgb", "meyer", "hero:4", "full:5"),
                         testing::representationParamName);

// A lambert quad of albedo kd under one point light, direct light only: the scene of the
// inverse-square tests, each of which places its own camera.
SceneDescription quadUnderPointLight(TriangleMesh quad, double kd, Vec3 light, double intensity) {
  SceneDescription s;
  MaterialDescription m;
  m.kd = std::make_shared<ConstantCurve>(kd);
  s.materials.push_back(m);
  ShapeDescription plane;
  plane.mesh = std::move(quad);
  plane.material = 0;
  s.shapes.push_back(plane);
  LightDescription l;
  l.kind = LightDescription::Kind::Point;
  l.position = light;
  l.spectrum = std::make_shared<ConstantCurve>(intensity);
  s.lights.push_back(l);
  s.render.maxDepth = 1;
  return s;
}

TEST(PointLight, DiffusePlaneMatchesInverseSquareCosineIrradiance) {
  const double kd = 0.5, intensity = 5.0, h = 1.0;
  SceneDescription s = quadUnderPointLight(
      makeQuad(Vec3(-10, 0, -10), Vec3(10, 0, -10), Vec3(10, 0, 10), Vec3(-10, 0, 10)), kd,
      Vec3(0.3f, h, 0.2f), intensity);
  const LightDescription& light = s.lights[0];
  s.camera.position = Vec3(0, 3, 0);
  s.camera.lookAt = Vec3(0, 0, 0);
  s.camera.up = Vec3(0, 0, 1);
  s.camera.verticalFovDegrees = 60.0f;
  s.camera.width = s.camera.height = 24;
  s.render.spp = 256;
  RenderOptions o;
  o.representation = "full:10";
  RenderResult r = render(s, o);
  double worst = 0.0;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 24; ++x) {
      // The pixel's analytic mean: the irradiance varies by ~25% across an edge pixel, so
      // average the exact value over a 16x16 grid of positions inside it.
      double expected = 0.0;
      for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i) {
          double t = std::tan(glm::radians(30.0));
          double sx = (2.0 * (x + (i + 0.5) / 16) / 24 - 1.0) * t;
          double sy = (1.0 - 2.0 * (y + (j + 0.5) / 16) / 24) * t;
          Vec3d forward(0, -1, 0), up0(0, 0, 1);
          Vec3d right = glm::normalize(glm::cross(forward, up0));
          Vec3d up = glm::cross(right, forward);
          Vec3d d = glm::normalize(forward + sx * right + sy * up);
          Vec3d p = Vec3d(0, 3, 0) + d * (3.0 / -d.y);
          Vec3d toLight = Vec3d(light.position) - p;
          double dist2 = glm::dot(toLight, toLight);
          double cosTheta = h / std::sqrt(dist2);
          expected += kd / kPi * intensity * cosTheta / dist2 / 256.0;
        }
      double got = r.film.xyz(x, y).y;
      worst = std::max(worst, std::abs(got - expected) / expected);
    }
  // Only pixel jitter is random: at 256 spp its standard error is below 0.4% per pixel.
  std::cout << "worst relative error over the pixels: " << worst << "\n";
  EXPECT_LT(worst, 0.015);
}

// The same law on a plane 2000 units across, tilted by 5 degrees so that no coordinate is
// exact, seen near the origin. A hit there is interpolated from corners near 1000, whose
// rounding is ~1e-4: an offset sized by the hit point's own coordinates left shadow rays
// re-hitting the plane, and about half the pixels black (shadow acne).
TEST(PointLight, AHugeTiltedPlaneNearTheOriginHasNoShadowAcne) {
  const float tilt = glm::radians(5.0f), c = std::cos(tilt), sn = std::sin(tilt);
  const auto onPlane = [&](float x, float z) { return Vec3(x, z * sn, z * c); };
  const double kd = 0.5, intensity = 10.0;
  SceneDescription s = quadUnderPointLight(makeQuad(onPlane(-1000, -1000), onPlane(-1000, 1000),
                                                    onPlane(1000, 1000), onPlane(1000, -1000)),
                                           kd, Vec3(0.0f, 3.0f, 0.0f), intensity);
  const LightDescription& light = s.lights[0];
  s.camera.position = Vec3(0, 2, -2);
  s.camera.lookAt = Vec3(0, 0, 0);
  s.camera.verticalFovDegrees = 30.0f;
  s.camera.width = s.camera.height = 32;
  s.render.spp = 16;
  RenderOptions o;
  o.representation = "rgb";
  o.integrator = "path";
  RenderResult r = render(s, o);
  const Vec3d n(0.0, c, -sn);  // the plane's unit normal, facing the light
  int dark = 0;
  double worst = 0.0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      // The pixel centre's ray onto the plane (n . p = 0), and the irradiance there.
      const double t = std::tan(glm::radians(15.0));
      const Vec3d eye(0, 2, -2), forward = glm::normalize(Vec3d(0, -2, 2));
      const Vec3d right = glm::normalize(glm::cross(forward, Vec3d(0, 1, 0)));
      const Vec3d up = glm::cross(right, forward);
      const Vec3d d = glm::normalize(forward + (2.0 * (x + 0.5) / 32 - 1.0) * t * right +
                                     (1.0 - 2.0 * (y + 0.5) / 32) * t * up);
      const Vec3d p = eye - d * (glm::dot(n, eye) / glm::dot(n, d));
      const Vec3d toLight = Vec3d(light.position) - p;
      const double dist2 = glm::dot(toLight, toLight);
      const double expected =
          kd / kPi * intensity * glm::dot(n, toLight) / std::sqrt(dist2) / dist2;
      const double got = r.film.xyz(x, y).y;
      dark += got < 0.5 * expected;
      worst = std::max(worst, std::abs(got - expected) / expected);
    }
  EXPECT_EQ(dark, 0);
  // Pixel jitter only: the irradiance changes by a few per cent across a pixel.
  EXPECT_LT(worst, 0.05);
}

// Radiance near float's limit: a point light 1e-9 above a plane gives L = kd/pi I/h^2 =
// 2.5e37. Every representation gives it (hero's weights, up to ~4e3, took a finite channel
// past float's range in its conversion to XYZ, which wrote NaN with a count of 0); at
// 2e-10, where L passes float's range, every sample is dropped and counted.
TEST(PointLight, RadianceNearFloatsLimitIsRightOrDroppedAndCountedInEveryRepresentation) {
  const auto scene = [](float h) {
    SceneDescription s = quadUnderPointLight(
        makeQuad(Vec3(-1, 0, -1), Vec3(1, 0, -1), Vec3(1, 0, 1), Vec3(-1, 0, 1)), 0.8,
        Vec3(0.0f, h, 0.0f), 1e20);
    s.camera.position = Vec3(0, 1, 0);
    s.camera.lookAt = Vec3(0, 0, 0);
    s.camera.up = Vec3(0, 0, 1);
    s.camera.verticalFovDegrees = 1e-9f;
    s.camera.width = s.camera.height = 2;
    s.render.spp = 16;
    return s;
  };
  const double h = double(1e-9f), expected = 0.8 / kPi * 1e20 / (h * h);
  for (const char* repr : {"rgb", "meyer", "hero:4", "hero:1", "full:5"}) {
    RenderOptions o;
    o.representation = repr;
    o.integrator = "local";
    RenderResult r = render(scene(1e-9f), o);
    EXPECT_EQ(r.stats.nonFiniteSamples, 0u) << repr;
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) {
        const double got = r.film.xyz(x, y).y;
        ASSERT_TRUE(std::isfinite(got)) << repr;
        // hero's wavelengths are random: one sample's flat-spectrum estimate is within ~25%.
        EXPECT_NEAR(got / expected, 1.0, 0.25) << repr;
      }
    RenderResult over = render(scene(2e-10f), o);
    EXPECT_EQ(over.stats.nonFiniteSamples, 4u * 16u) << repr;
  }
}

// A plane seen from above under one delta light; returns the mean Y of the centre pixels.
double litPlaneCentre(const LightDescription& light) {
  SceneDescription s;
  s.camera.position = Vec3(0, 3, 0);
  s.camera.lookAt = Vec3(0, 0, 0);
  s.camera.up = Vec3(0, 0, 1);
  s.camera.verticalFovDegrees = 2.0f;  // a small patch around the origin
  s.camera.width = s.camera.height = 8;
  MaterialDescription m;
  m.kd = std::make_shared<ConstantCurve>(0.5);
  s.materials.push_back(m);
  ShapeDescription plane;
  plane.mesh = makeQuad(Vec3(-10, 0, -10), Vec3(10, 0, -10), Vec3(10, 0, 10), Vec3(-10, 0, 10));
  plane.material = 0;
  s.shapes.push_back(plane);
  s.lights.push_back(light);
  s.render.spp = 4;
  s.render.maxDepth = 1;
  RenderOptions o;
  o.representation = "rgb";
  return render(s, o).film.meanXyz().y;
}

TEST(DirectionalLight, DiffusePlaneReceivesIrradianceTimesCosine) {
  LightDescription light;
  light.kind = LightDescription::Kind::Directional;
  light.direction = glm::normalize(Vec3(1, -2, 0));  // cos = 2/sqrt(5) on the plane
  light.spectrum = std::make_shared<ConstantCurve>(3.0);
  EXPECT_NEAR(litPlaneCentre(light), 0.5 / kPi * 3.0 * 2.0 / std::sqrt(5.0), 1e-4);
}

TEST(SpotLight, IsAPointLightInsideItsConeAndDarkOutside) {
  LightDescription light;
  light.kind = LightDescription::Kind::Spot;
  light.position = Vec3(0, 2, 0);
  light.spectrum = std::make_shared<ConstantCurve>(4.0);
  light.cosTotalWidth = std::cos(glm::radians(30.0f));
  light.cosFalloffStart = std::cos(glm::radians(20.0f));
  light.direction = Vec3(0, -1, 0);
  // Straight below: full intensity, E = I / d^2 (the 0.1 m patch varies by < 0.1%).
  EXPECT_NEAR(litPlaneCentre(light), 0.5 / kPi * 4.0 / 4.0, 0.5 / kPi * 1e-3);
  light.direction = glm::normalize(Vec3(1, -1, 0));  // 45 degrees away: outside the cone
  EXPECT_EQ(litPlaneCentre(light), 0.0);
}

TEST(Determinism, SameSeedGivesBitIdenticalImagesWithOneAndTwoThreads) {
  SceneDescription s = furnace(0.7f);
  s.camera.width = 40;
  s.camera.height = 24;
  s.render.spp = 4;
  for (const char* repr : {"rgb", "hero:4"}) {
    RenderOptions o;
    o.representation = repr;
    o.threads = 1;
    RenderResult a = render(s, o);
    o.threads = 2;
    RenderResult b = render(s, o);
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < 40; ++x) ASSERT_EQ(a.film.xyz(x, y), b.film.xyz(x, y)) << repr;
    o.seed = 99;
    RenderResult c = render(s, o);
    EXPECT_NE(a.film.xyz(20, 12), c.film.xyz(20, 12)) << "the seed must matter";
  }
}

}  // namespace
}  // namespace prisme
