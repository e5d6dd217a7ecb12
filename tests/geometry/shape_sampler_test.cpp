// Emitter sampling: points on the shape, area-proportional triangle choice, cone pdfs.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "core/rng.h"
#include "core/warp.h"
#include "geometry/shape_sampler.h"
#include "geometry/shapes.h"

namespace prisme {
namespace {

// Triangle 0 has area 1 (in z = 0, x < 0), triangle 1 area 3 (in z = 0, x > 10), plus a
// degenerate triangle that must never be chosen.
TriangleMesh twoTriangles() {
  return makeTriangleList({{-2, 0, 0},
                           {0, 0, 0},
                           {0, 1, 0},  // 1/2 * 2 * 1 = 1
                           {10, 0, 0},
                           {13, 0, 0},
                           {13, 2, 0},  // 1/2 * 3 * 2 = 3
                           {20, 0, 0},
                           {21, 0, 0},
                           {22, 0, 0}},  // collinear
                          {{0, 1, 2}, {6, 7, 8}, {3, 4, 5}});
}

bool insideTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  Vec3 n = glm::cross(b - a, c - a);
  float area2 = glm::length(n);
  if (std::abs(glm::dot(p - a, n / area2)) > 1e-5f) return false;
  float w0 = glm::dot(glm::cross(b - p, c - p), n) / (area2 * area2);
  float w1 = glm::dot(glm::cross(c - p, a - p), n) / (area2 * area2);
  return w0 >= -1e-6f && w1 >= -1e-6f && w0 + w1 <= 1.0f + 1e-6f;
}

TEST(ShapeSampler, MeshSamplesLieOnTheirTriangleWithAreaPdf) {
  TriangleMesh mesh = twoTriangles();
  ShapeSampler sampler(mesh);
  EXPECT_NEAR(sampler.area(), 4.0f, 1e-6f);
  EXPECT_NEAR(sampler.pdfArea(), 0.25f, 1e-7f);
  Rng rng(1, 2);
  for (int i = 0; i < 10000; ++i) {
    ShapeSample s = sampler.sample({rng.nextFloat(), rng.nextFloat()}, rng.nextFloat());
    ASSERT_NE(s.primId, 1u) << "degenerate triangle sampled";
    const glm::uvec3& t = mesh.indices[s.primId];
    ASSERT_TRUE(insideTriangle(s.p, mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]))
        << s.p.x << " " << s.p.y << " " << s.p.z;
    EXPECT_NEAR(s.n.z, 1.0f, 1e-6f);
    EXPECT_EQ(s.pdfArea, sampler.pdfArea());
  }
  // The extreme component values still pick a valid triangle.
  EXPECT_EQ(sampler.sample({0.5f, 0.5f}, 0.0f).primId, 0u);
  EXPECT_EQ(sampler.sample({0.5f, 0.5f}, 1.0f).primId, 2u);
}

TEST(ShapeSampler, TrianglesOfArea1And3Get25And75PercentWithin4Sigma) {
  TriangleMesh mesh = twoTriangles();
  ShapeSampler sampler(mesh);
  Rng rng(42, 7);
  const int n = 200000;
  int small = 0, big = 0, bigLeft = 0;
  for (int i = 0; i < n; ++i) {
    ShapeSample s = sampler.sample({rng.nextFloat(), rng.nextFloat()}, rng.nextFloat());
    // Classified by position, independently of the reported primId.
    if (s.p.x < 5.0f) {
      ++small;
    } else {
      ++big;
      bigLeft += s.p.x < 11.5f;
    }
  }
  const double p = 0.25, sigma = std::sqrt(n * p * (1 - p));
  EXPECT_LT(std::abs(small - n * p), 4.0 * sigma) << small << " of " << n;
  // Within the big triangle, x < 11.5 holds 1/4 of its area: the barycentric map must be
  // uniform, not merely land inside the triangle.
  const double sigmaBig = std::sqrt(big * 0.25 * 0.75);
  EXPECT_LT(std::abs(bigLeft - big * 0.25), 4.0 * sigmaBig) << bigLeft << " of " << big;
}

// The Cornell box's light: a rectangle as two triangles (0,1,2), (0,2,3).
TriangleMesh cornellLight() {
  return makeQuad(Vec3(343.0f, 548.8f, 227.0f), Vec3(343.0f, 548.8f, 332.0f),
                  Vec3(213.0f, 548.8f, 332.0f), Vec3(213.0f, 548.8f, 227.0f));
}

TEST(ShapeSampler, ARectangleIsSampledAsOneParallelogramWithoutAComponentNumber) {
  TriangleMesh mesh = cornellLight();
  ShapeSampler sampler(mesh);
  ASSERT_TRUE(sampler.isParallelogram());
  EXPECT_FALSE(sampler.usesComponent());
  EXPECT_NEAR(sampler.area(), 130.0f * 105.0f, 1e-2f);
  Rng rng(11, 3);
  const Vec3 n = glm::normalize(
      glm::cross(mesh.positions[1] - mesh.positions[0], mesh.positions[2] - mesh.positions[0]));
  for (int i = 0; i < 10000; ++i) {
    // The component number is ignored: any value gives the same point.
    Vec2 u(rng.nextFloat(), rng.nextFloat());
    ShapeSample s = sampler.sample(u, rng.nextFloat());
    ShapeSample same = sampler.sample(u, 0.5f);
    ASSERT_EQ(s.p, same.p);
    ASSERT_LT(s.primId, 2u);
    const glm::uvec3& t = mesh.indices[s.primId];
    // Inside the triangle it reports (scaled down, since coordinates near 500 round to
    // 3e-5).
    const float k = 0.01f;
    ASSERT_TRUE(insideTriangle(k * s.p, k * mesh.positions[t.x], k * mesh.positions[t.y],
                               k * mesh.positions[t.z]))
        << s.p.x << " " << s.p.y << " " << s.p.z;
    ASSERT_NEAR(glm::dot(s.n, n), 1.0f, 1e-6f);
    ASSERT_EQ(s.pdfArea, sampler.pdfArea());
  }
}

// The map is affine, so stratified numbers give stratified points: 16 numbers, one per cell
// of a 4x4 grid of the unit square, land one per cell of the light's 4x4 grid (triangle by
// triangle, with a component number, no such grid survives).
TEST(ShapeSampler, AParallelogramKeepsTheStratificationOfItsNumbers) {
  TriangleMesh mesh = cornellLight();
  ShapeSampler sampler(mesh);
  int count[4][4] = {};
  Rng rng(4, 4);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      Vec2 u((i + rng.nextFloat()) / 4.0f, (j + rng.nextFloat()) / 4.0f);
      ShapeSample s = sampler.sample(u, 0.5f);
      // Light coordinates: x from 213 to 343, z from 227 to 332.
      int cx = std::clamp(static_cast<int>((s.p.x - 213.0f) / 130.0f * 4.0f), 0, 3);
      int cz = std::clamp(static_cast<int>((s.p.z - 227.0f) / 105.0f * 4.0f), 0, 3);
      ASSERT_NEAR(s.p.y, 548.8f, 1e-4f);
      ++count[cx][cz];
    }
  for (int x = 0; x < 4; ++x)
    for (int z = 0; z < 4; ++z) EXPECT_EQ(count[x][z], 1) << "cell " << x << "," << z;
}

// Not parallelograms: a trapezoid, and a quad folded along its diagonal. Both keep the
// triangle choice, and their samples stay on their triangles.
TEST(ShapeSampler, QuadsThatAreNotParallelogramsKeepTheTriangleChoice) {
  TriangleMesh trapezoid = makeQuad(Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(3, 1, 0), Vec3(1, 1, 0));
  TriangleMesh folded = makeQuad(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0.5f), Vec3(0, 1, 0));
  for (const TriangleMesh* mesh : {&trapezoid, &folded}) {
    ShapeSampler sampler(*mesh);
    EXPECT_FALSE(sampler.isParallelogram());
    EXPECT_TRUE(sampler.usesComponent());
    Rng rng(8, 1);
    for (int i = 0; i < 2000; ++i) {
      ShapeSample s = sampler.sample({rng.nextFloat(), rng.nextFloat()}, rng.nextFloat());
      const glm::uvec3& t = mesh->indices[s.primId];
      ASSERT_TRUE(
          insideTriangle(s.p, mesh->positions[t.x], mesh->positions[t.y], mesh->positions[t.z]));
    }
  }
  // Two triangles of one rectangle wound opposite ways emit to opposite sides: not one
  // parallelogram either.
  TriangleMesh mixed =
      makeTriangleList({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 3, 2}});
  EXPECT_FALSE(ShapeSampler(mixed).isParallelogram());
}

TEST(ShapeSampler, MeshWithoutAreaIsAnError) {
  TriangleMesh flat = makeTriangleList({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{0, 1, 2}});
  EXPECT_THROW(ShapeSampler{flat}, Error);
}

TEST(ShapeSampler, SphereAreaSamplesLieOnTheSphereAndAverageToTheCentre) {
  const Vec3 c(1, -2, 3);
  ShapeSampler sampler(c, 2.0f);
  EXPECT_NEAR(sampler.area(), 16.0f * kPi, 1e-4f);
  Rng rng(5, 5);
  Vec3d mean(0.0);
  const int n = 50000;
  for (int i = 0; i < n; ++i) {
    ShapeSample s = sampler.sample({rng.nextFloat(), rng.nextFloat()}, rng.nextFloat());
    ASSERT_NEAR(glm::length(s.p - c), 2.0f, 1e-5f);
    ASSERT_NEAR(glm::dot(s.n, (s.p - c) / 2.0f), 1.0f, 1e-5f);
    mean += Vec3d(s.p);
  }
  mean /= double(n);
  // Each coordinate of a uniform sphere point has std r/sqrt(3); 4 sigma of the mean.
  const double tol = 4.0 * 2.0 / std::sqrt(3.0 * n);
  EXPECT_NEAR(mean.x, c.x, tol);
  EXPECT_NEAR(mean.y, c.y, tol);
  EXPECT_NEAR(mean.z, c.z, tol);
}

TEST(ShapeSampler, SphereConeSamplesAreVisibleInsideTheConeWithSolidAnglePdf) {
  const Vec3 c(0, 0, 0);
  const float r = 1.0f;
  ShapeSampler sampler(c, r);
  for (float dist : {1.5f, 10.0f, 3000.0f}) {
    const Vec3 ref(0, dist, 0);
    const double cosMax = std::sqrt(1.0 - double(r) * r / (double(dist) * dist));
    const double solidAngle = 2.0 * 3.14159265358979 * (1.0 - cosMax);
    EXPECT_NEAR(sampler.sphereConePdf(ref), 1.0 / solidAngle, 1e-3 / solidAngle) << dist;
    Rng rng(9, 9);
    double meanCos = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      ConeSample s;
      ASSERT_TRUE(sampler.sampleSphereCone(ref, {rng.nextFloat(), rng.nextFloat()}, s));
      ASSERT_NEAR(glm::length(s.p - c), r, 1e-5f);
      ASSERT_GE(glm::dot(s.n, ref - s.p), -1e-4f * dist) << "point not visible from ref";
      double cosTheta = glm::dot(Vec3d(s.wi), Vec3d(0, -1, 0));
      ASSERT_GE(cosTheta, cosMax - 1e-6);
      ASSERT_NEAR(glm::length(s.p - ref), s.distance, 1e-5f * dist);
      meanCos += cosTheta;
    }
    // Uniform in the cone: cos(theta) is uniform on [cosMax, 1]. (For the distant
    // sphere the cone is narrower than float resolution of wi, so only check near ones.)
    meanCos /= n;
    if (dist > 100.0f) continue;
    const double halfWidth = 0.5 * (1.0 - cosMax);
    EXPECT_NEAR(meanCos, 1.0 - halfWidth, 4.0 * halfWidth / std::sqrt(3.0 * n)) << dist;
  }
  ConeSample s;
  EXPECT_FALSE(sampler.sampleSphereCone({0, 0.5f, 0}, {0.5f, 0.5f}, s));  // inside
  EXPECT_EQ(sampler.sphereConePdf({0, 0.5f, 0}), 0.0f);
}

// A hit on an emitting sphere lies on it only up to rounding: its distance to the centre
// falls on either side of the radius. Just outside, the "cone" would be the hemisphere
// around the outward axis, whose points are the reference point itself; the sampler must
// fall back to area sampling for every such point, and the pdf must agree.
TEST(ShapeSampler, PointsOnTheSphereUseAreaSamplingWhicheverWayTheyRound) {
  ShapeSampler sampler(Vec3(0.0f), 1.0f);
  Rng rng(3, 7);
  for (int i = 0; i < 1000; ++i) {
    Vec3 n = warp::squareToUniformSphere({rng.nextFloat(), rng.nextFloat()});
    for (float scale : {1.0f, 1.0f + 3e-7f, 1.0f + 1e-6f, 1.0f + 1e-3f}) {
      Vec3 p = n * scale;
      ConeSample s;
      ASSERT_FALSE(sampler.sampleSphereCone(p, {0.3f, 0.6f}, s)) << "scale " << scale;
      ASSERT_EQ(sampler.sphereConePdf(p), 0.0f) << "scale " << scale;
    }
  }
  // Clearly outside, the cone is used.
  EXPECT_GT(sampler.sphereConePdf(Vec3(0.0f, 1.1f, 0.0f)), 0.0f);
}

}  // namespace
}  // namespace prisme
