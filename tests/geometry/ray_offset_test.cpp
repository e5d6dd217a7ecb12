// Self-intersection avoidance at very different scene scales: rays spawned from real
// Embree hits must neither re-hit their own surface (acne) nor be blocked by it.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "core/frame.h"
#include "core/rng.h"
#include "geometry/embree_scene.h"
#include "geometry/ray_offset.h"
#include "geometry/shapes.h"

namespace prisme {
namespace {

// A room corner: a floor (normal +y) meeting a wall (normal -x) at x = wallX, both of
// size ~scale, optionally rotated so that no coordinate is exactly representable.
struct Corner {
  EmbreeScene scene;
  uint32_t floorId = 0, wallId = 0;
  Mat4 xf{1.0f};
  float scale;

  Corner(float s, bool tilted) : scale(s) {
    if (tilted)
      xf = glm::rotate(Mat4(1.0f), 0.4f, glm::normalize(Vec3(1, 2, 3))) *
           glm::translate(Mat4(1.0f), Vec3(0.13f, 0.07f, -0.21f) * s);
    const float h = 0.37f * s, wallX = 0.61f * s;
    TriangleMesh floor = makeQuad({-s, h, s}, {wallX, h, s}, {wallX, h, -s}, {-s, h, -s});
    TriangleMesh wall =
        makeQuad({wallX, h, s}, {wallX, h + 2 * s, s}, {wallX, h + 2 * s, -s}, {wallX, h, -s});
    transformMesh(floor, xf);
    transformMesh(wall, xf);
    floorId = scene.addMesh(floor);
    wallId = scene.addMesh(wall);
    scene.commit();
  }
  Vec3 toWorld(const Vec3& p) const { return Vec3(xf * Vec4(p, 1.0f)); }
  Vec3 dirToWorld(const Vec3& d) const { return glm::normalize(Mat3(xf) * d); }

  // Hit on the floor at local (x, z), found by tracing a ray from above like a camera.
  SurfaceInteraction floorHit(float x, float z) const {
    Vec3 target = toWorld({x, 0.37f * scale, z});
    Vec3 eye = toWorld({x - 0.3f * scale, 1.2f * scale, z + 0.2f * scale});
    return trace(eye, target, floorId);
  }
  SurfaceInteraction wallHit(float y, float z) const {
    Vec3 target = toWorld({0.61f * scale, y, z});
    Vec3 eye = toWorld({-0.5f * scale, y + 0.1f * scale, z - 0.2f * scale});
    return trace(eye, target, wallId);
  }
  SurfaceInteraction trace(const Vec3& eye, const Vec3& target, uint32_t expected) const {
    Ray r;
    r.origin = eye;
    r.direction = glm::normalize(target - eye);
    Hit hit;
    EXPECT_TRUE(scene.intersect(r, hit));
    EXPECT_EQ(hit.shapeId, expected);
    return scene.interaction(r, hit);
  }
};

class RayOffset : public ::testing::TestWithParam<std::tuple<float, bool>> {};

TEST_P(RayOffset, SpawnedRaysDoNotReHitTheirOwnSurface) {
  auto [scale, tilted] = GetParam();
  Corner room(scale, tilted);
  Rng rng(11, 5);
  int reflectedReHits = 0, transmittedReHits = 0;
  for (int i = 0; i < 2000; ++i) {
    float x = (-0.9f + 1.4f * rng.nextFloat()) * scale, z = (rng.nextFloat() * 1.8f - 0.9f) * scale;
    SurfaceInteraction si = room.floorHit(x, z);
    Frame frame(si.ng);
    // Down to grazing angles, where acne shows first.
    float cosTheta = std::max(1e-3f, rng.nextFloat());
    float sinTheta = std::sqrt(1 - cosTheta * cosTheta), phi = 2 * kPi * rng.nextFloat();
    Vec3 local(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
    Vec3 up = frame.toWorld(local), down = frame.toWorld(local * Vec3(1, 1, -1));
    Hit hit;
    if (room.scene.intersect(spawnRay(si.p, si.ng, si.pError, up), hit) &&
        hit.shapeId == room.floorId)
      ++reflectedReHits;
    if (room.scene.intersect(spawnRay(si.p, si.ng, si.pError, down), hit) &&
        hit.shapeId == room.floorId)
      ++transmittedReHits;
  }
  EXPECT_EQ(reflectedReHits, 0);
  EXPECT_EQ(transmittedReHits, 0);
}

TEST_P(RayOffset, FloorToWallShadowRaysAreNotBlockedAndDoNotLeak) {
  auto [scale, tilted] = GetParam();
  Corner room(scale, tilted);
  const float wallX = 0.61f * scale, h = 0.37f * scale;
  int blocked = 0, leaked = 0;
  for (float gap : {1e-3f, 1e-2f, 0.1f, 0.5f}) {
    for (float z : {-0.5f, 0.0f, 0.3f}) {
      SurfaceInteraction f = room.floorHit(wallX - gap * scale, z * scale);
      SurfaceInteraction w = room.wallHit(h + gap * scale, (z + 0.1f) * scale);
      // Visibility between the two surfaces: nothing else is in the room.
      if (room.scene.occluded(spawnRayTo(f.p, f.ng, f.pError, w.p, w.ng, w.pError))) ++blocked;
      if (room.scene.occluded(spawnRayTo(w.p, w.ng, w.pError, f.p, f.ng, f.pError))) ++blocked;
      // A ray skimming along the floor into the wall must hit the wall, close by: an
      // origin pushed through the wall would miss it (a leak) or hit it from behind.
      Vec3 dir = room.dirToWorld(glm::normalize(Vec3(1.0f, 0.01f, 0.0f)));
      Hit hit;
      bool hitWall = room.scene.intersect(spawnRay(f.p, f.ng, f.pError, dir), hit) &&
                     hit.shapeId == room.wallId;
      if (!hitWall || hit.t > 1.01f * gap * scale ||
          !room.scene.interaction(spawnRay(f.p, f.ng, f.pError, dir), hit).frontFace)
        ++leaked;
    }
  }
  EXPECT_EQ(blocked, 0);
  EXPECT_EQ(leaked, 0);
}

INSTANTIATE_TEST_SUITE_P(RayOffsetAtScale, RayOffset,
                         ::testing::Combine(::testing::Values(1e-6f, 1e-3f, 1.0f, 1e5f),
                                            ::testing::Bool()));

TEST(RayOffsetFunction, MovesAlongTheNormalToTheSideOfWByTheProjectedBound) {
  const Vec3 n(0, 1, 0);
  for (float y : {-1e5f, -3.0f, -1e-3f, 0.0f, 1e-3f, 3.0f, 1e5f}) {
    Vec3 p(1.5f, y, -2.0f);
    const Vec3 err = triangleErrorBound(p, p, p);  // the bound of a point computed from p
    Vec3 above = offsetRayOrigin(p, n, {0.3f, 1, 0}, err);
    Vec3 below = offsetRayOrigin(p, n, {0.3f, -1, 0}, err);
    EXPECT_GT(above.y, y);
    EXPECT_LT(below.y, y);
    EXPECT_EQ(above.x, p.x);                 // no normal component: coordinate untouched
    EXPECT_GE(above.y - y, 0.999f * err.y);  // the bound, to the rounding of the sum
    // Relative to the coordinates the offset stays tiny at every scale.
    EXPECT_LT(above.y - y, 1e-4f * std::max(2.0f, std::abs(y)));
  }
  // The x and z errors count in proportion to the normal's x and z.
  const Vec3 tilted = glm::normalize(Vec3(0.0f, 1.0f, 0.1f));
  const Vec3 err(1.0f, 0.0f, 1.0f);
  const Vec3 o = offsetRayOrigin(Vec3(0.0f), tilted, tilted, err);
  EXPECT_NEAR(glm::dot(o, tilted), tilted.z * 1.0f, 1e-6f);
}

// A hit near the origin of a triangle 2000 units across has the error of coordinates near
// 1000, not near 0: the offset must come from the corners, or spawned rays re-hit it.
TEST(RayOffsetFunction, RaysFromNearTheOriginOfAHugeTiltedTriangleDoNotReHitIt) {
  EmbreeScene scene;
  TriangleMesh plane = makeQuad({-1000, -87.2f, -996.2f}, {-1000, 87.2f, 996.2f},
                                {1000, 87.2f, 996.2f}, {1000, -87.2f, -996.2f});
  scene.addMesh(plane);
  scene.commit();
  Rng rng(3, 9);
  int reHits = 0;
  for (int i = 0; i < 4000; ++i) {
    Vec3 target(rng.nextFloat() * 2.0f - 1.0f, 0.0f, rng.nextFloat() * 2.0f - 1.0f);
    target.y = target.z * 87.2f / 996.2f;
    Ray r;
    r.origin = Vec3(0.0f, 3.0f, -2.0f);
    r.direction = glm::normalize(target - r.origin);
    Hit hit;
    ASSERT_TRUE(scene.intersect(r, hit));
    SurfaceInteraction si = scene.interaction(r, hit);
    Vec3 ng = si.ngFacing(-r.direction);
    Frame frame(ng);
    float cosTheta = std::max(1e-3f, rng.nextFloat());
    float sinTheta = std::sqrt(1 - cosTheta * cosTheta), phi = 2 * kPi * rng.nextFloat();
    Vec3 wi = frame.toWorld(Vec3(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta));
    if (scene.intersect(spawnRay(si.p, ng, si.pError, wi), hit)) ++reHits;
  }
  EXPECT_EQ(reHits, 0);
}

}  // namespace
}  // namespace prisme
