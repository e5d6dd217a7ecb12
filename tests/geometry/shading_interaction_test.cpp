// What a hit on a mesh tells the integrators about its shading: barycentrics that
// reproduce the hit point, the face normal under flat shading, the triangle's exact vertex
// data under Gouraud shading, and interpolated normals that converge to the sphere's as
// its tessellation is refined (Phong shading).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/rng.h"
#include "geometry/embree_scene.h"
#include "geometry/shapes.h"

namespace prisme {
namespace {

Ray makeRay(Vec3 o, Vec3 d) {
  Ray r;
  r.origin = o;
  r.direction = glm::normalize(d);
  return r;
}

// A ray from a random point on a sphere of radius 4 around the origin towards a random
// point inside the unit cube: it mostly hits whatever unit-sized mesh sits there.
Ray randomRay(Rng& rng) {
  auto unit = [&] { return 2.0f * rng.nextFloat() - 1.0f; };
  Vec3 o;
  do o = Vec3(unit(), unit(), unit());
  while (glm::dot(o, o) > 1.0f || glm::dot(o, o) < 1e-4f);
  o = 4.0f * glm::normalize(o);
  return makeRay(o, Vec3(unit(), unit(), unit()) - o);
}

double angle(const Vec3d& a, const Vec3d& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

TEST(ShadingInteraction, BarycentricsReproduceTheRayHitPointForRandomRays) {
  EmbreeScene scene;
  TriangleMesh sphere = makeUvSphere(Vec3(0.1f, -0.2f, 0.05f), 0.9f, 6, 10);
  scene.addMesh(sphere);
  scene.commit();
  Rng rng(7, 1);
  int hits = 0;
  for (int i = 0; i < 5000; ++i) {
    Ray ray = randomRay(rng);
    Hit hit;
    if (!scene.intersect(ray, hit)) continue;
    ++hits;
    SurfaceInteraction si = scene.interaction(ray, hit);
    const glm::uvec3 t = sphere.indices[si.primId];
    const Vec3 b = si.barycentric;
    EXPECT_NEAR(b.x + b.y + b.z, 1.0f, 1e-6f);
    EXPECT_GE(std::min({b.x, b.y, b.z}), -1e-6f);
    // Against the ray itself, which the interaction does not use for meshes.
    Vec3d p = double(b.x) * Vec3d(sphere.positions[t.x]) +
              double(b.y) * Vec3d(sphere.positions[t.y]) +
              double(b.z) * Vec3d(sphere.positions[t.z]);
    Vec3d onRay = Vec3d(ray.origin) + double(hit.t) * Vec3d(ray.direction);
    // float rounding of t and of the barycentrics, relative to the distances involved
    EXPECT_LT(glm::length(p - onRay), 4e-6 * (4.0 + hit.t)) << "ray " << i;
  }
  EXPECT_GT(hits, 1000);
}

TEST(ShadingInteraction, FlatShadingGivesTheFaceNormalAndNoVertexData) {
  EmbreeScene scene;
  TriangleMesh sphere = makeUvSphere(Vec3(0.0f), 1.0f, 5, 8);
  sphere.shading = ShadingMode::Flat;
  scene.addMesh(sphere);
  scene.commit();
  Rng rng(3, 2);
  for (int i = 0; i < 2000; ++i) {
    Ray ray = randomRay(rng);
    Hit hit;
    if (!scene.intersect(ray, hit)) continue;
    SurfaceInteraction si = scene.interaction(ray, hit);
    const glm::uvec3 t = sphere.indices[si.primId];
    Vec3 face = glm::normalize(
        faceCross(sphere.positions[t.x], sphere.positions[t.y], sphere.positions[t.z]));
    EXPECT_LT(glm::length(si.ns - face), 1e-6f);
    EXPECT_EQ(si.ns, si.ng);
    EXPECT_EQ(si.shading, ShadingMode::Flat);
    EXPECT_FALSE(si.vertices.has_value());
  }
}

TEST(ShadingInteraction, GouraudHitsCarryTheTriangleVertexDataExactly) {
  TriangleMesh gouraud = makeUvSphere(Vec3(0.0f), 1.0f, 5, 8);
  gouraud.shading = ShadingMode::Gouraud;
  TriangleMesh phong = gouraud;
  phong.shading = ShadingMode::Phong;
  // The same sphere in two scenes, to compare the two modes on the same hits.
  EmbreeScene gouraudScene, phongScene;
  gouraudScene.addMesh(gouraud);
  gouraudScene.commit();
  phongScene.addMesh(phong);
  phongScene.commit();
  Rng rng(5, 3);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    Ray ray = randomRay(rng);
    Hit hit, phongHit;
    if (!gouraudScene.intersect(ray, hit)) continue;
    ++hits;
    SurfaceInteraction si = gouraudScene.interaction(ray, hit, /*withTangents*/ false);
    EXPECT_EQ(si.shading, ShadingMode::Gouraud);
    ASSERT_TRUE(si.vertices.has_value());
    const glm::uvec3 t = gouraud.indices[si.primId];
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(si.vertices->p[k], gouraud.positions[t[k]]);
      EXPECT_EQ(si.vertices->n[k], gouraud.normals[t[k]]);
    }
    // Per-hit integrators shade Gouraud like Phong: the same normal, no vertex data there.
    ASSERT_TRUE(phongScene.intersect(ray, phongHit));
    SurfaceInteraction ps = phongScene.interaction(ray, phongHit, false);
    EXPECT_EQ(ps.shading, ShadingMode::Phong);
    EXPECT_FALSE(ps.vertices.has_value());
    EXPECT_EQ(ps.primId, si.primId);
    EXPECT_EQ(ps.ns, si.ns);
  }
  EXPECT_GT(hits, 500);
}

TEST(ShadingInteraction, AnalyticSpheresReportPhongWithoutVertexData) {
  EmbreeScene scene;
  scene.addSphere(Vec3(0.0f), 1.0f);
  scene.commit();
  Ray ray = makeRay({0, 0, 5}, {0, 0, -1});
  Hit hit;
  ASSERT_TRUE(scene.intersect(ray, hit));
  SurfaceInteraction si = scene.interaction(ray, hit);
  EXPECT_EQ(si.shading, ShadingMode::Phong);
  EXPECT_FALSE(si.vertices.has_value());
}

// Largest angle between the shading normal of the tessellated unit sphere and the exact
// normal where the same ray meets the true sphere, over rays that hit it well inside the
// silhouette (|x, y| < 0.8), with the shading mode given.
double maxNormalError(int segments, ShadingMode mode) {
  EmbreeScene scene;
  TriangleMesh mesh = makeUvSphere(Vec3(0.0f), 1.0f, segments / 2, segments);
  mesh.shading = mode;
  scene.addMesh(std::move(mesh));
  scene.commit();
  Rng rng(11, 4);
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    double x, y;
    do {
      x = 1.6 * rng.nextDouble() - 0.8;
      y = 1.6 * rng.nextDouble() - 0.8;
    } while (x * x + y * y > 0.64);
    Ray ray = makeRay(Vec3(float(x), float(y), 5.0f), Vec3(0, 0, -1));
    Hit hit;
    if (!scene.intersect(ray, hit)) continue;
    SurfaceInteraction si = scene.interaction(ray, hit, false);
    Vec3d exact(x, y, std::sqrt(1.0 - x * x - y * y));  // the true sphere's hit and normal
    worst = std::max(worst, angle(Vec3d(si.ns), exact));
  }
  return worst;
}

TEST(ShadingInteraction, PhongNormalsOfATessellatedSphereConvergeAsOneOverNSquared) {
  // Measured (radians, 20000 rays): Phong 0.258, 0.053, 0.0122, 0.0032 at N = 8, 16, 32,
  // 64 segments (N^2 times that: 16.5, 13.6, 12.4, 13.1); flat 0.526, 0.274, 0.137, 0.069
  // (N times that: 4.2 to 4.4). The interpolated normal is exact at the facet point, which
  // lies O(1/N^2) inside the sphere, so the ray meets the sphere O(1/N^2) away from it;
  // the face normal is off by up to about half a facet's angle, O(1/N).
  double previous = 0.0;
  for (int n : {8, 16, 32, 64}) {
    double phong = maxNormalError(n, ShadingMode::Phong);
    double flat = maxNormalError(n, ShadingMode::Flat);
    RecordProperty("phong_max_error_" + std::to_string(n), std::to_string(phong));
    RecordProperty("flat_max_error_" + std::to_string(n), std::to_string(flat));
    EXPECT_LT(phong * n * n, 20.0) << n;
    EXPECT_LT(phong, flat / (n >= 32 ? 8.0 : 1.5)) << n;
    if (previous > 0.0) {
      EXPECT_GT(previous / phong, 3.0) << n;  // ~4 per doubling
      EXPECT_LT(previous / phong, 5.5) << n;
    }
    previous = phong;
    EXPECT_GT(flat * n, 3.0) << n;
    EXPECT_LT(flat * n, 5.0) << n;
  }
}

}  // namespace
}  // namespace prisme
