// Ray queries against Embree: analytic distances, interactions, occlusion, threads.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "geometry/embree_scene.h"
#include "geometry/shapes.h"

namespace prisme {
namespace {

Ray makeRay(Vec3 o, Vec3 d, float tMax = std::numeric_limits<float>::infinity()) {
  Ray r;
  r.origin = o;
  r.direction = glm::normalize(d);
  r.tMax = tMax;
  return r;
}

TEST(EmbreeScene, RayHitsQuadAtAnalyticDistanceWithNormalAndUv) {
  EmbreeScene scene;
  // Quad in the plane z = -2 spanning [-1, 3] x [-1, 1], facing +z.
  uint32_t id = scene.addMesh(makeQuad({-1, -1, -2}, {3, -1, -2}, {3, 1, -2}, {-1, 1, -2}));
  scene.commit();
  Ray ray = makeRay({1, 0.5f, 3}, {0, 0, -1});
  Hit hit;
  ASSERT_TRUE(scene.intersect(ray, hit));
  EXPECT_EQ(hit.shapeId, id);
  EXPECT_NEAR(hit.t, 5.0f, 1e-5f);
  SurfaceInteraction si = scene.interaction(ray, hit);
  EXPECT_NEAR(si.p.x, 1.0f, 1e-6f);
  EXPECT_NEAR(si.p.y, 0.5f, 1e-6f);
  EXPECT_EQ(si.p.z, -2.0f);
  EXPECT_NEAR(si.ng.z, 1.0f, 1e-6f);
  EXPECT_NEAR(si.ns.z, 1.0f, 1e-6f);
  EXPECT_TRUE(si.frontFace);
  EXPECT_NEAR(si.uv.x, 0.5f, 1e-6f);   // x = 1 is halfway along [-1, 3]
  EXPECT_NEAR(si.uv.y, 0.75f, 1e-6f);  // y = 0.5 is 3/4 along [-1, 1]
  EXPECT_NEAR(glm::dot(glm::normalize(si.dpdu), Vec3(1, 0, 0)), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::length(si.dpdu), 4.0f, 1e-5f);

  // From behind: same winding-based normal, reported as a back face.
  Ray back = makeRay({1, 0.5f, -7}, {0, 0, 1});
  ASSERT_TRUE(scene.intersect(back, hit));
  EXPECT_NEAR(hit.t, 5.0f, 1e-5f);
  SurfaceInteraction sb = scene.interaction(back, hit);
  EXPECT_NEAR(sb.ng.z, 1.0f, 1e-6f);
  EXPECT_FALSE(sb.frontFace);

  EXPECT_FALSE(scene.intersect(makeRay({5, 0, 3}, {0, 0, -1}), hit));
}

TEST(EmbreeScene, RayHitsSphereAtAnalyticDistance) {
  EmbreeScene scene;
  const Vec3 c(0.5f, -1.0f, 4.0f);
  const float r = 1.5f;
  uint32_t id = scene.addSphere(c, r);
  scene.commit();
  Rng rng(7, 1);
  for (int i = 0; i < 200; ++i) {
    // Random rays from a point outside aimed at random points inside the sphere.
    Vec3 o(-3.0f, 2.0f, -1.0f);
    Vec3 target = c + 0.9f * r * (Vec3(rng.nextFloat(), rng.nextFloat(), rng.nextFloat()) - 0.5f);
    Ray ray = makeRay(o, target - o);
    Vec3d oc = Vec3d(o) - Vec3d(c), d = Vec3d(ray.direction);
    double b = glm::dot(oc, d), disc = b * b - (glm::dot(oc, oc) - double(r) * r);
    ASSERT_GT(disc, 0.0);
    double tExpected = -b - std::sqrt(disc);
    Hit hit;
    ASSERT_TRUE(scene.intersect(ray, hit));
    EXPECT_EQ(hit.shapeId, id);
    EXPECT_NEAR(hit.t, tExpected, 1e-4 * tExpected);
    SurfaceInteraction si = scene.interaction(ray, hit);
    EXPECT_NEAR(glm::length(si.p - c), r, 1e-5f);
    EXPECT_NEAR(glm::dot(si.ng, glm::normalize(si.p - c)), 1.0f, 1e-6f);
    EXPECT_TRUE(si.frontFace);
    EXPECT_GE(si.uv.x, 0.0f);
    EXPECT_LE(si.uv.y, 1.0f);
  }
  EXPECT_NE(scene.sphere(id), nullptr);
  EXPECT_EQ(scene.mesh(id), nullptr);
}

// A sphere's uv and tangents are measured in its own frame: turned so that its pole (local
// +y) points along world +z, the point facing +z is its north pole (v = 1) and the point
// facing +x keeps u = 0, where the unturned sphere has its equator.
TEST(EmbreeScene, ARotatedSphereMeasuresItsUvAndTangentsInItsOwnFrame) {
  const Mat3 poleToZ(Vec3(1, 0, 0), Vec3(0, 0, 1), Vec3(0, -1, 0));  // columns: x, y, z images
  for (bool rotated : {false, true}) {
    EmbreeScene scene;
    scene.addSphere({0, 0, 0}, 1.0f, rotated ? poleToZ : Mat3(1.0f));
    scene.commit();
    Hit hit;
    Ray top = makeRay({0, 0, 5}, {0, 0, -1});
    ASSERT_TRUE(scene.intersect(top, hit));
    SurfaceInteraction si = scene.interaction(top, hit, true);
    EXPECT_NEAR(si.uv.y, rotated ? 1.0f : 0.5f, 1e-3f) << rotated;
    Ray side = makeRay({5, 0, 0.01f}, {-1, 0, 0});
    ASSERT_TRUE(scene.intersect(side, hit));
    si = scene.interaction(side, hit, true);
    EXPECT_NEAR(si.uv.y, 0.5f, 1e-2f) << rotated;
    // u grows towards local +z: world +z unturned, world -y turned.
    const Vec3 towardsU = rotated ? Vec3(0, -1, 0) : Vec3(0, 0, 1);
    EXPECT_GT(glm::dot(glm::normalize(si.dpdu), towardsU), 0.99f) << rotated;
    EXPECT_NEAR(glm::dot(si.dpdu, si.ng), 0.0f, 1e-4f) << rotated;
  }
}

// Without uvs, each triangle's own dp/du would turn an anisotropic highlight at the diagonal
// of a flat quad; the tangent is a frame of the normal instead, the same on both triangles.
TEST(EmbreeScene, AMeshWithoutUvsHasOneTangentAcrossItsTriangles) {
  TriangleMesh quad = makeQuad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});
  quad.uvs.clear();
  EmbreeScene scene;
  scene.addMesh(quad);
  scene.commit();
  Hit a, b;
  const Ray ra = makeRay({-0.5f, 0.4f, 5}, {0, 0, -1}), rb = makeRay({0.5f, -0.4f, 5}, {0, 0, -1});
  ASSERT_TRUE(scene.intersect(ra, a));
  ASSERT_TRUE(scene.intersect(rb, b));
  ASSERT_NE(a.primId, b.primId);
  SurfaceInteraction sa = scene.interaction(ra, a, true), sb = scene.interaction(rb, b, true);
  EXPECT_NEAR(glm::length(sa.dpdu - sb.dpdu), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(sa.dpdu, sa.ng), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(sa.dpdu), 1.0f, 1e-6f);
}

// Edges of 6e9 (within the coordinates a scene may use, 1e12): their cross product overflows
// a float, and the quad was shaded as degenerate, its normal facing each ray.
TEST(EmbreeScene, AHugeTriangleKeepsItsNormal) {
  EmbreeScene scene;
  scene.addMesh(makeQuad({-3e9f, 0, -3e9f}, {-3e9f, 0, 3e9f}, {3e9f, 0, 3e9f}, {3e9f, 0, -3e9f}));
  scene.commit();
  Hit hit;
  const Ray slanted = makeRay({1, 10, 2}, glm::normalize(Vec3(0.3f, -1.0f, 0.2f)));
  ASSERT_TRUE(scene.intersect(slanted, hit));
  SurfaceInteraction si = scene.interaction(slanted, hit, false);
  EXPECT_NEAR(std::abs(si.ng.y), 1.0f, 1e-6f) << si.ng.x << " " << si.ng.y << " " << si.ng.z;
}

TEST(EmbreeScene, OccludedRespectsTheRaySegment) {
  EmbreeScene scene;
  scene.addMesh(makeQuad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}));
  scene.addSphere({0, 0, 10}, 1.0f);
  scene.commit();
  EXPECT_TRUE(scene.occluded(makeRay({0, 0, -5}, {0, 0, 1}, 6.0f)));   // crosses the quad
  EXPECT_FALSE(scene.occluded(makeRay({0, 0, -5}, {0, 0, 1}, 4.9f)));  // stops short
  EXPECT_FALSE(scene.occluded(makeRay({0, 0, 1}, {0, 0, 1}, 7.9f)));   // stops before sphere
  EXPECT_TRUE(scene.occluded(makeRay({0, 0, 1}, {0, 0, 1}, 8.1f)));
  EXPECT_FALSE(scene.occluded(makeRay({3, 0, -5}, {0, 0, 1})));  // misses everything
}

TEST(EmbreeScene, PhongShadingNormalsAreInterpolatedAndFlipped) {
  EmbreeScene scene;
  TriangleMesh m = makeTriangleList({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}});
  m.shading = ShadingMode::Phong;
  // Vertex normals that lean away from ng, one even pointing below the surface.
  m.normals = {glm::normalize(Vec3(1, 0, 1)), glm::normalize(Vec3(-1, 0, 1)), Vec3(0, 0, 1)};
  uint32_t id = scene.addMesh(std::move(m));
  scene.commit();
  Hit hit;
  Ray ray = makeRay({0.25f, 0.25f, 1}, {0, 0, -1});
  ASSERT_TRUE(scene.intersect(ray, hit));
  SurfaceInteraction si = scene.interaction(ray, hit);
  const TriangleMesh* stored = scene.mesh(id);
  ASSERT_NE(stored, nullptr);
  Vec3 expected = glm::normalize(0.5f * stored->normals[0] + 0.25f * stored->normals[1] +
                                 0.25f * stored->normals[2]);
  EXPECT_NEAR(glm::dot(si.ns, expected), 1.0f, 1e-5f);
  EXPECT_GT(glm::dot(si.ns, si.ng), 0.0f);
}

TEST(EmbreeScene, BoundsAndErrors) {
  EmbreeScene scene;
  scene.addSphere({1, 2, 3}, 0.5f);
  scene.addMesh(makeQuad({-4, 0, 0}, {0, 0, 0}, {0, 1, 0}, {-4, 1, 0}));
  scene.commit();
  Bounds3 b = scene.bounds();
  EXPECT_LE(b.lower.x, -4.0f);
  EXPECT_GE(b.upper.z, 3.5f);
  EXPECT_THROW(scene.addSphere({0, 0, 0}, -1.0f), Error);
  TriangleMesh bad = makeQuad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  bad.indices[0].z = 17;
  EXPECT_THROW(scene.addMesh(bad), Error);
}

TEST(EmbreeScene, ConcurrentQueriesAgreeWithSerialOnes) {
  EmbreeScene scene;
  scene.addMesh(makeUvSphere({0, 0, 0}, 1.0f, 20000));
  scene.addSphere({2.5f, 0, 0}, 1.0f);
  scene.commit();
  const int kRays = 4000;
  std::vector<Ray> rays(kRays);
  std::vector<float> serial(kRays, -1.0f);
  Rng rng(3, 9);
  for (int i = 0; i < kRays; ++i) {
    Vec3 target(rng.nextFloat() * 5 - 1.5f, rng.nextFloat() * 2 - 1, rng.nextFloat() * 2 - 1);
    rays[i] = makeRay({0.5f, 0.3f, -6}, target - Vec3(0.5f, 0.3f, -6));
    Hit h;
    if (scene.intersect(rays[i], h)) serial[i] = h.t;
  }
  std::atomic<int> mismatches{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = t; i < kRays; i += 4) {
        Hit h;
        float got = scene.intersect(rays[i], h) ? h.t : -1.0f;
        if (got != serial[i]) ++mismatches;
      }
    });
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(mismatches.load(), 0);
}

}  // namespace
}  // namespace prisme

namespace prisme {
namespace {

TEST(EmbreeScene, NonFiniteRaysAreCountedAndNeverReachEmbree) {
  EmbreeScene scene;
  scene.addMesh(makeQuad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}));
  scene.commit();
  Ray nanRay;
  nanRay.origin = Vec3(0, 0, -1);
  nanRay.direction = Vec3(std::nanf(""), 0, 1);
  Ray infRay;
  infRay.origin = Vec3(INFINITY, 0, -1);
  infRay.direction = Vec3(0, 0, 1);
  Hit hit;
  EXPECT_FALSE(scene.intersect(nanRay, hit));  // Embree would assert on ray.valid()
  EXPECT_TRUE(scene.occluded(infRay));         // no light through an untraceable ray
  EXPECT_EQ(scene.untraceableRays(), 2u);
  Ray good;
  good.origin = Vec3(0, 0, -1);
  good.direction = Vec3(0, 0, 1);
  EXPECT_TRUE(scene.intersect(good, hit));
  EXPECT_NEAR(hit.t, 1.0f, 1e-6f);
  EXPECT_EQ(scene.untraceableRays(), 2u);
}

}  // namespace
}  // namespace prisme

namespace prisme {
namespace {

// A packet query must be a drop-in for the single-ray one: same hit or miss, same
// primitive, and the distance and barycentrics to float rounding, for full and partial
// packets, with untraceable rays in them.
TEST(EmbreeScene, PacketQueriesFindTheHitsOfSingleRayQueries) {
  EmbreeScene scene;
  scene.addMesh(makeUvSphere({0, 0, 0}, 1.0f, 20000));
  scene.addSphere({2.5f, 0, 0}, 1.0f);
  scene.addMesh(makeQuad({-4, -1.2f, -4}, {4, -1.2f, -4}, {4, -1.2f, 4}, {-4, -1.2f, 4}));
  scene.commit();
  Rng rng(5, 11);
  int compared = 0, hitsFound = 0;
  for (int packet = 0; packet < 600; ++packet) {
    const int count = 1 + packet % EmbreeScene::kPacket;
    Ray rays[EmbreeScene::kPacket];
    for (int i = 0; i < count; ++i) {
      // Neighbouring directions, as camera rays of one row are, and some far apart.
      Vec3 target(rng.nextFloat() * 5 - 1.5f, rng.nextFloat() * 3 - 1.5f, rng.nextFloat() * 2 - 1);
      rays[i] = makeRay({0.5f, 0.3f, -6}, target - Vec3(0.5f, 0.3f, -6));
      if (packet % 5 == 0) rays[i].tMax = 5.5f + rng.nextFloat();  // some end before the hit
    }
    Hit hits[EmbreeScene::kPacket];
    bool found[EmbreeScene::kPacket];
    scene.intersectPacket(rays, count, hits, found);
    for (int i = 0; i < count; ++i) {
      Hit single;
      const bool expected = scene.intersect(rays[i], single);
      ASSERT_EQ(found[i], expected) << "packet " << packet << " ray " << i;
      ++compared;
      if (!expected) continue;
      ++hitsFound;
      EXPECT_EQ(hits[i].shapeId, single.shapeId);
      EXPECT_EQ(hits[i].primId, single.primId);
      EXPECT_NEAR(hits[i].t, single.t, 1e-5f * single.t);
      EXPECT_NEAR(hits[i].u, single.u, 1e-4f);
      EXPECT_NEAR(hits[i].v, single.v, 1e-4f);
    }
  }
  EXPECT_EQ(compared, 600 / 8 * 36);
  EXPECT_GT(hitsFound, compared / 3);  // the comparison is not only of misses
  EXPECT_GT(compared - hitsFound, 50);
  EXPECT_EQ(scene.untraceableRays(), 0u);
}

TEST(EmbreeScene, UntraceableRaysInAPacketAreCountedMissesAndSpareTheOthers) {
  EmbreeScene scene;
  scene.addMesh(makeQuad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}));
  scene.commit();
  Ray rays[3];
  rays[0] = makeRay({0, 0, -1}, {0, 0, 1});
  rays[1].origin = Vec3(0, 0, -1);
  rays[1].direction = Vec3(std::nanf(""), 0, 1);
  rays[2] = makeRay({0.5f, 0, -2}, {0, 0, 1});
  Hit hits[3];
  bool found[3] = {false, true, false};
  scene.intersectPacket(rays, 3, hits, found);
  EXPECT_TRUE(found[0]);
  EXPECT_FALSE(found[1]);
  EXPECT_TRUE(found[2]);
  EXPECT_NEAR(hits[0].t, 1.0f, 1e-6f);
  EXPECT_NEAR(hits[2].t, 2.0f, 1e-6f);
  EXPECT_EQ(scene.untraceableRays(), 1u);
}

// Prefetching reads the index triples of a packet's hits: only of lanes that hit a mesh.
// The misses keep Hit's invalid ids and sphere hits have no triangles; reading either would
// be out of bounds (the sanitized suite reports it). The hits' interactions are unchanged.
TEST(EmbreeScene, PrefetchingAPacketsHitsReadsOnlyMeshHitsAndChangesNoInteraction) {
  EmbreeScene scene;
  scene.addMesh(makeUvSphere({0, 0, 0}, 1.0f, 2000));
  scene.addSphere({2.5f, 0, 0}, 1.0f);
  scene.commit();
  Ray rays[EmbreeScene::kPacket];
  for (int i = 0; i < EmbreeScene::kPacket; ++i)
    rays[i] = makeRay({-1.0f + 0.6f * i, 0.1f, -5}, {0, 0, 1});  // mesh, sphere and misses
  Hit hits[EmbreeScene::kPacket];
  bool found[EmbreeScene::kPacket];
  scene.intersectPacket(rays, EmbreeScene::kPacket, hits, found);
  int meshHits = 0, sphereHits = 0, misses = 0;
  for (int i = 0; i < EmbreeScene::kPacket; ++i) {
    if (!found[i])
      ++misses;
    else if (hits[i].shapeId == 0)
      ++meshHits;
    else
      ++sphereHits;
  }
  ASSERT_GT(meshHits, 0);
  ASSERT_GT(sphereHits, 0);
  ASSERT_GT(misses, 0);
  std::vector<SurfaceInteraction> before;
  for (int i = 0; i < EmbreeScene::kPacket; ++i)
    if (found[i]) before.push_back(scene.interaction(rays[i], hits[i]));
  scene.prefetchInteractions(hits, found, EmbreeScene::kPacket);
  for (int i = 0, k = 0; i < EmbreeScene::kPacket; ++i) {
    if (!found[i]) continue;
    SurfaceInteraction after = scene.interaction(rays[i], hits[i]);
    EXPECT_EQ(after.p, before[k].p);
    EXPECT_EQ(after.ns, before[k].ns);
    ++k;
  }
}
}  // namespace
}  // namespace prisme
