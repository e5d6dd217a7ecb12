// dp/du and dp/dv: those of a triangle with an affine uv mapping are that mapping's columns;
// a sphere's match finite differences of its parameterisation and vanish at the poles.
#include "geometry/surface_partials.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"

namespace prisme {
namespace {

TEST(SurfacePartials, TriangleRecoversTheColumnsOfAnAffineUvMapping) {
  // p = o + a u + b v at three uvs: dpdu = a, dpdv = b.
  const Vec3 o(1.0f, 2.0f, 3.0f), a(2.0f, 0.5f, -1.0f), b(-0.5f, 3.0f, 0.25f);
  const Vec2 t0(0.1f, 0.2f), t1(0.9f, 0.3f), t2(0.4f, 1.1f);
  auto at = [&](Vec2 t) { return o + a * t.x + b * t.y; };
  SurfacePartials sp = trianglePartials(at(t1) - at(t0), at(t2) - at(t0), t1 - t0, t2 - t0, true);
  EXPECT_LT(glm::length(sp.dpdu - a), 1e-5f);
  EXPECT_LT(glm::length(sp.dpdv - b), 1e-5f);
  // Without area the tangent stays but dpdv does not.
  SurfacePartials flat =
      trianglePartials(at(t1) - at(t0), at(t2) - at(t0), t1 - t0, t2 - t0, false);
  EXPECT_EQ(flat.dpdu, sp.dpdu);
  EXPECT_EQ(flat.dpdv, Vec3(0.0f));
}

// pbrt-v4's sphere with +Y as the pole: φ = 2π u, θ = π (1 - v).
Vec3 spherePoint(float radius, double u, double v) {
  const double phi = 2.0 * M_PI * u, theta = M_PI * (1.0 - v);
  return Vec3(
      Vec3d(std::cos(phi) * std::sin(theta), std::cos(theta), std::sin(phi) * std::sin(theta)) *
      static_cast<double>(radius));
}

TEST(SurfacePartials, SphereMatchesFiniteDifferencesOfItsParameterisation) {
  const float radius = 2.5f;
  Rng rng(5, 9);
  for (int i = 0; i < 200; ++i) {
    const double u = rng.nextFloat(), v = 0.05 + 0.9 * rng.nextFloat(), h = 1e-4;
    const Vec3 n = glm::normalize(spherePoint(1.0f, u, v));
    SurfacePartials sp = spherePartials(n, radius, true);
    const Vec3 du = (spherePoint(radius, u + h, v) - spherePoint(radius, u - h, v)) /
                    static_cast<float>(2.0 * h);
    const Vec3 dv = (spherePoint(radius, u, v + h) - spherePoint(radius, u, v - h)) /
                    static_cast<float>(2.0 * h);
    ASSERT_LT(glm::length(sp.dpdu - du), 2e-3f * glm::length(du)) << u << ", " << v;
    ASSERT_LT(glm::length(sp.dpdv - dv), 2e-3f * glm::length(dv)) << u << ", " << v;
    EXPECT_EQ(spherePartials(n, radius, false).dpdv, Vec3(0.0f));
  }
}

TEST(SurfacePartials, SpherePolesHaveNoPartials) {
  for (float y : {1.0f, -1.0f}) {
    SurfacePartials sp = spherePartials(Vec3(0.0f, y, 0.0f), 1.0f, true);
    EXPECT_EQ(sp.dpdu, Vec3(0.0f));
    EXPECT_EQ(sp.dpdv, Vec3(0.0f));
  }
}

}  // namespace
}  // namespace prisme
