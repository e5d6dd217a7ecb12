// The UV sphere by rings and segments: its counts, its bounds, and an area that converges
// to 4 pi r^2 -- the area an emissive tessellated sphere is sampled and radiates with.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "geometry/shape_sampler.h"
#include "geometry/shapes.h"

namespace prisme {
namespace {

double polygonArea(const TriangleMesh& m) {
  double area = 0.0;
  for (const glm::uvec3& t : m.indices)
    area += 0.5 * glm::length(glm::cross(Vec3d(m.positions[t.y]) - Vec3d(m.positions[t.x]),
                                         Vec3d(m.positions[t.z]) - Vec3d(m.positions[t.x])));
  return area;
}

TEST(UvSphereTessellation, HasTwoTrianglesPerQuadAndOnePerPoleCell) {
  TriangleMesh s = makeUvSphere(Vec3(1, 0, 0), 2.0f, 3, 7);
  EXPECT_EQ(s.indices.size(), 2u * 7u * (3u - 1u));
  EXPECT_EQ(s.shading, ShadingMode::Phong);
  EXPECT_EQ(countDegenerateTriangles(s), 0u);
  for (size_t v = 0; v < s.positions.size(); ++v)
    EXPECT_NEAR(glm::dot(s.normals[v], (s.positions[v] - Vec3(1, 0, 0)) / 2.0f), 1.0f, 1e-6f);
}

TEST(UvSphereTessellation, AreaConvergesToFourPiRSquaredAsOneOverNSquared) {
  const double r = 1.5, exact = 4.0 * 3.14159265358979323846 * r * r;
  double previous = 0.0;
  for (int n : {8, 16, 32, 64, 128}) {
    TriangleMesh s = makeUvSphere(Vec3(0.0f), float(r), n / 2, n);
    double deficit = 1.0 - polygonArea(s) / exact;  // inscribed: always smaller
    RecordProperty("area_deficit_" + std::to_string(n), std::to_string(deficit));
    EXPECT_GT(deficit, 0.0) << n;
    // Measured: 0.124, 0.0318, 0.0080, 0.0020, 0.0005 at N = 8 ... 128 (N^2 times that:
    // 7.9 to 8.2).
    EXPECT_LT(deficit * n * n, 9.0) << n;
    if (previous > 0.0) {
      EXPECT_GT(previous / deficit, 3.5) << n;
      EXPECT_LT(previous / deficit, 4.5) << n;
    }
    previous = deficit;
    // The emitter sampler uses the same polygon area, so radiated power pi L A matches
    // what the triangles intersect.
    ShapeSampler sampler(s);
    EXPECT_NEAR(sampler.area() / polygonArea(s), 1.0, 1e-5) << n;
  }
}

TEST(UvSphereTessellation, RejectsTooFewOrTooManySegmentsAndRings) {
  EXPECT_THROW(makeUvSphere(Vec3(0.0f), 1.0f, 2, 2), Error);
  EXPECT_THROW(makeUvSphere(Vec3(0.0f), 1.0f, 1, 8), Error);
  EXPECT_THROW(makeUvSphere(Vec3(0.0f), 1.0f, 8, kMaxSphereTessellation + 1), Error);
  EXPECT_THROW(makeUvSphere(Vec3(0.0f), 1.0f, kMaxSphereTessellation, kMaxSphereTessellation),
               Error);  // 2^25 triangles
  EXPECT_NO_THROW(makeUvSphere(Vec3(0.0f), 1.0f, kMinSphereRings, kMinSphereSegments));
}

}  // namespace
}  // namespace prisme
