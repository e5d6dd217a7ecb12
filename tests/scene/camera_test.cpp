// The thin-lens camera's rays: a zero aperture is the pinhole, bit for bit; every ray of a
// raster point meets the pinhole ray on the plane of focus; the origins fill the lens disk.
// Its pixel footprints (approximateDpDxy): the pinhole formula on a facing plane, 1/cos
// growth on a tilted one, the samples-per-pixel scale.
#include "scene/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/rng.h"

namespace prisme {
namespace {

CameraDescription tilted() {
  CameraDescription d;
  d.position = Vec3(1.0f, 2.0f, -3.0f);
  d.lookAt = Vec3(0.5f, 1.0f, 2.0f);
  d.up = Vec3(0.1f, 1.0f, 0.0f);
  d.verticalFovDegrees = 35.0f;
  d.width = 64;
  d.height = 48;
  return d;
}

bool sameBits(const Vec3& a, const Vec3& b) {
  return std::memcmp(&a, &b, sizeof(Vec3)) == 0;
}

TEST(Camera, ZeroApertureGivesThePinholeRayBitForBit) {
  CameraDescription d = tilted();
  d.focusDistance = 4.0f;  // no effect without an aperture
  Camera c(d);
  Rng rng(3, 1);
  for (int i = 0; i < 10000; ++i) {
    float x = 64.0f * rng.nextFloat(), y = 48.0f * rng.nextFloat();
    Ray a = c.generateRay(x, y), b = c.generateRay(x, y, Vec2(rng.nextFloat(), rng.nextFloat()));
    ASSERT_TRUE(sameBits(a.origin, b.origin));
    ASSERT_TRUE(sameBits(a.direction, b.direction));
  }
}

TEST(Camera, LensRaysOfOneRasterPointMeetThePinholeRayOnThePlaneOfFocus) {
  CameraDescription d = tilted();
  d.apertureRadius = 0.25f;
  d.focusDistance = 7.0f;
  Camera lens(d), pinhole(tilted());
  const Vec3 forward = glm::normalize(d.lookAt - d.position);
  Rng rng(4, 2);
  for (int i = 0; i < 2000; ++i) {
    float x = 64.0f * rng.nextFloat(), y = 48.0f * rng.nextFloat();
    Ray p = pinhole.generateRay(x, y);
    Vec3 target = p.origin + p.direction * (d.focusDistance / glm::dot(p.direction, forward));
    for (int k = 0; k < 8; ++k) {
      Ray r = lens.generateRay(x, y, Vec2(rng.nextFloat(), rng.nextFloat()));
      ASSERT_NEAR(glm::length(r.direction), 1.0f, 1e-6f);
      // Where the ray crosses the plane of focus (distance 7 along the view axis).
      float t = (d.focusDistance - glm::dot(r.origin - d.position, forward)) /
                glm::dot(r.direction, forward);
      Vec3 hit = r.origin + t * r.direction;
      ASSERT_LT(glm::length(hit - target), 2e-5f * d.focusDistance) << x << "," << y;
    }
  }
}

TEST(Camera, LensOriginsFillTheApertureDiskInThePlaneFacingTheView) {
  CameraDescription d = tilted();
  d.apertureRadius = 0.5f;
  d.focusDistance = 3.0f;
  Camera c(d);
  const Vec3 forward = glm::normalize(d.lookAt - d.position);
  Rng rng(8, 5);
  double farthest = 0.0, sumR2 = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    Ray r = c.generateRay(32.0f, 24.0f, Vec2(rng.nextFloat(), rng.nextFloat()));
    Vec3 offset = r.origin - d.position;
    ASSERT_NEAR(glm::dot(offset, forward), 0.0f, 1e-5f);
    ASSERT_LE(glm::length(offset), 0.5f * (1.0f + 1e-5f));
    farthest = std::max(farthest, static_cast<double>(glm::length(offset)));
    sumR2 += glm::dot(offset, offset);
  }
  EXPECT_GT(farthest, 0.499);
  // Uniform over the disk: E[r^2] = R^2 / 2 = 0.125 (standard error about 2e-4).
  EXPECT_NEAR(sumR2 / n, 0.125, 1.5e-3);
}

// One pixel's width on the image plane at distance 1: 2 tan(fov/2) / height.
float pixelWidth(const CameraDescription& d) {
  return 2.0f * std::tan(glm::radians(d.verticalFovDegrees) * 0.5f) / static_cast<float>(d.height);
}

TEST(CameraFootprint, PlaneFacingTheCameraAtTheCentreHasThePinholePixelWidth) {
  CameraDescription d = tilted();
  Camera c(d);
  const Vec3 forward = glm::normalize(d.lookAt - d.position);
  for (float distance : {0.5f, 3.0f, 40.0f, 1000.0f}) {
    const Vec3 p = d.position + distance * forward;
    Camera::PositionDifferentials f = c.approximateDpDxy(p, -forward, 1);
    // pixel width on the plane = 2 d tan(fov/2) / height, along x and along y alike.
    const float expected = distance * pixelWidth(d);
    EXPECT_NEAR(glm::length(f.dpdx), expected, 1e-5f * expected) << distance;
    EXPECT_NEAR(glm::length(f.dpdy), expected, 1e-5f * expected) << distance;
    // Both lie in the plane and are perpendicular to each other.
    EXPECT_NEAR(glm::dot(f.dpdx, forward), 0.0f, 1e-5f * expected);
    EXPECT_NEAR(glm::dot(f.dpdy, forward), 0.0f, 1e-5f * expected);
    EXPECT_NEAR(glm::dot(f.dpdx, f.dpdy), 0.0f, 1e-5f * expected * expected);
  }
}

TEST(CameraFootprint, PlanePerpendicularToAnyRayHasDistanceTimesThePixelWidth) {
  // The smallest differential is turned to each ray (pbrt-v4): off-axis and even behind the
  // camera (an indirect ray's hit), a plane facing the ray at distance L gets L times it.
  CameraDescription d = tilted();
  Camera c(d);
  Rng rng(11, 3);
  for (int i = 0; i < 1000; ++i) {
    Vec3 dir = glm::normalize(Vec3(2.0f * rng.nextFloat() - 1.0f, 2.0f * rng.nextFloat() - 1.0f,
                                   2.0f * rng.nextFloat() - 1.0f));
    const float distance = 0.1f + 20.0f * rng.nextFloat();
    Camera::PositionDifferentials f = c.approximateDpDxy(d.position + distance * dir, -dir, 1);
    const float expected = distance * pixelWidth(d);
    ASSERT_NEAR(glm::length(f.dpdx), expected, 1e-4f * expected) << i;
    ASSERT_NEAR(glm::length(f.dpdy), expected, 1e-4f * expected) << i;
  }
}

TEST(CameraFootprint, TiltedPlaneStretchesTheFootprintByOneOverCosine) {
  CameraDescription d = tilted();
  Camera c(d);
  const Vec3 forward = glm::normalize(d.lookAt - d.position);
  const Vec3 right = glm::normalize(glm::cross(forward, d.up));
  const float distance = 5.0f, s = pixelWidth(d);
  for (float degrees : {0.0f, 30.0f, 60.0f, 80.0f}) {
    const float a = glm::radians(degrees);
    // Turned about the camera's up axis: x stretches, y does not.
    const Vec3 n = std::sin(a) * right - std::cos(a) * forward;
    Camera::PositionDifferentials f = c.approximateDpDxy(d.position + distance * forward, n, 1);
    // The neighbouring ray, at angle atan(s) from the view axis, meets the plane at
    // d s / (cos a - s sin a) from p: d s / cos a to first order in s.
    const float exact = distance * s / (std::cos(a) - s * std::sin(a));
    EXPECT_NEAR(glm::length(f.dpdx), exact, 1e-4f * exact) << degrees;
    EXPECT_NEAR(glm::length(f.dpdx) * std::cos(a) / (distance * s), 1.0f,
                2.0f * s * std::tan(a) + 1e-4f)
        << degrees;
    EXPECT_NEAR(glm::length(f.dpdy), distance * s, 1e-4f * distance * s) << degrees;
  }
}

TEST(CameraFootprint, SamplesPerPixelScaleItByMaxOfOneEighthAndInverseSquareRoot) {
  CameraDescription d = tilted();
  Camera c(d);
  const Vec3 forward = glm::normalize(d.lookAt - d.position), p = d.position + 2.0f * forward;
  const float one = glm::length(c.approximateDpDxy(p, -forward, 1).dpdx);
  const std::pair<int, float> cases[] = {{1, 1.0f},        {4, 0.5f},    {16, 0.25f},
                                         {50, 0.1414214f}, {64, 0.125f}, {4096, 0.125f}};
  for (auto [spp, scale] : cases) {
    Camera::PositionDifferentials f = c.approximateDpDxy(p, -forward, spp);
    EXPECT_NEAR(glm::length(f.dpdx) / one, scale, 1e-5f) << spp;
    EXPECT_NEAR(glm::length(f.dpdy) / one, scale, 1e-5f) << spp;
  }
}

}  // namespace
}  // namespace prisme
