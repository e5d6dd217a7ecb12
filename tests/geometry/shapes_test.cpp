// Procedural quads, triangle lists and UV spheres.
#include <gtest/gtest.h>

#include "core/error.h"
#include "geometry/shapes.h"

namespace prisme {
namespace {

TEST(Shapes, QuadHasTwoFrontFacingTrianglesAndCornerUvs) {
  TriangleMesh q = makeQuad({0, 0, 0}, {2, 0, 0}, {2, 3, 0}, {0, 3, 0});
  ASSERT_EQ(q.indices.size(), 2u);
  float area = 0.0f;
  for (const glm::uvec3& t : q.indices) {
    Vec3 c = faceCross(q.positions[t.x], q.positions[t.y], q.positions[t.z]);
    EXPECT_GT(c.z, 0.0f);
    area += 0.5f * glm::length(c);
  }
  EXPECT_FLOAT_EQ(area, 6.0f);
  EXPECT_EQ(q.uvs[2], Vec2(1, 1));
  EXPECT_EQ(q.shading, ShadingMode::Flat);
}

TEST(Shapes, TriangleListRejectsOutOfRangeIndices) {
  EXPECT_NO_THROW(makeTriangleList({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}));
  EXPECT_THROW(makeTriangleList({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 3}}), Error);
}

TEST(Shapes, UvSphereHasAboutTheRequestedTriangleCountAndOutwardWinding) {
  const Vec3 c(1, 2, 3);
  const float r = 0.5f;
  for (int target : {100, 5000, 1000000}) {
    TriangleMesh s = makeUvSphere(c, r, target);
    double count = static_cast<double>(s.indices.size());
    EXPECT_NEAR(count / target, 1.0, 0.05) << target;
    if (target > 5000) continue;  // the per-triangle checks below are for small meshes
    EXPECT_EQ(countDegenerateTriangles(s), 0u);
    for (const glm::uvec3& t : s.indices) {
      Vec3 a = s.positions[t.x], b = s.positions[t.y], d = s.positions[t.z];
      EXPECT_GT(glm::dot(Vec3(faceCross(a, b, d)), (a + b + d) / 3.0f - c), 0.0f);
    }
    for (size_t v = 0; v < s.positions.size(); ++v) {
      EXPECT_NEAR(glm::length(s.positions[v] - c), r, 1e-6f);
      EXPECT_NEAR(glm::dot(s.normals[v], (s.positions[v] - c) / r), 1.0f, 1e-5f);
    }
  }
}

TEST(Shapes, UvSphereUvsFollowLatitudeAndLongitude) {
  TriangleMesh s = makeUvSphere(Vec3(0.0f), 1.0f, 2000);
  for (size_t v = 0; v < s.positions.size(); ++v) {
    Vec3 n = s.positions[v];
    // pbrt-v4's v = 1 - θ / π about +Y: 0 at the bottom pole, as an image's bottom row.
    EXPECT_NEAR(s.uvs[v].y, 1.0f - std::acos(std::clamp(n.y, -1.0f, 1.0f)) / kPi, 1e-5f);
    if (std::abs(n.y) < 0.999f && s.uvs[v].x > 1e-4f && s.uvs[v].x < 1.0f - 1e-4f) {
      float phi = std::atan2(n.z, n.x);
      if (phi < 0.0f) phi += 2.0f * kPi;
      EXPECT_NEAR(s.uvs[v].x, phi / (2.0f * kPi), 1e-5f);
    }
  }
}

}  // namespace
}  // namespace prisme
