#pragma once
// Spawning secondary rays without self-intersection, after Wächter & Binder, "A Fast and
// Robust Method for Avoiding Self-Intersection" (Ray Tracing Gems, 2019, ch. 6).
//
// The error of a computed hit point grows with the magnitude of its coordinates, so the
// offset is made in units of the coordinates' own float spacing (ULPs): a fixed number
// of representable steps along the normal, which works the same at any scene scale above
// about 1e-2 (1e5 and 1e8 render as scale 1). Near zero, where ULPs become meaninglessly
// small compared to the error coming from the other terms of the computation, a small fixed
// offset is used instead; in a scene of size 1e-3 or below that offset is large against the
// geometry and contact shadows thin out (measured against scale 1: mean dE2000 0.08 at
// 1e-3, 0.8 at 1e-4, 6 at 1e-5, where they vanish). Model such scenes in larger units.
// Because the origin is already outside the error region, spawned rays use tMin = 0.
#include <bit>
#include <cstdint>

#include "core/math.h"
#include "core/ray.h"

namespace prisme {

namespace ray_offset_detail {
// Constants chosen in the chapter: below |x| = 1/32 use a fixed 1/65536 step; above, 256
// ULPs per unit of normal component (comfortably above the few ULPs of error that
// barycentric interpolation and Embree's watertight test leave).
inline constexpr float kOriginThreshold = 1.0f / 32.0f;
inline constexpr float kFloatScale = 1.0f / 65536.0f;
inline constexpr float kIntScale = 256.0f;

inline float offsetComponent(float p, float n) {
  if (std::abs(p) < kOriginThreshold) return p + kFloatScale * n;
  int32_t ulps = static_cast<int32_t>(kIntScale * n);
  // For negative floats a larger integer means a larger magnitude, so the step is
  // negated to keep moving in the direction of n.
  int32_t bits = std::bit_cast<int32_t>(p) + (p < 0.0f ? -ulps : ulps);
  return std::bit_cast<float>(bits);
}
}  // namespace ray_offset_detail

// Moves p off its surface along ng (unit geometric normal), to the side that w points to.
inline Vec3 offsetRayOrigin(const Vec3& p, const Vec3& ng, const Vec3& w) {
  Vec3 n = glm::dot(ng, w) < 0.0f ? -ng : ng;
  return {ray_offset_detail::offsetComponent(p.x, n.x),
          ray_offset_detail::offsetComponent(p.y, n.y),
          ray_offset_detail::offsetComponent(p.z, n.z)};
}

// Ray leaving surface point p (normal ng) in unit direction dir.
inline Ray spawnRay(const Vec3& p, const Vec3& ng, const Vec3& dir) {
  Ray r;
  r.origin = offsetRayOrigin(p, ng, dir);
  r.direction = dir;
  r.tMin = 0.0f;
  return r;
}

// Shadow ray between two surface points, both offset off their surfaces so that neither
// endpoint's own surface can occlude it. tMax stops just short of the offset target.
inline Ray spawnRayTo(const Vec3& from, const Vec3& ngFrom, const Vec3& to, const Vec3& ngTo) {
  Vec3 o = offsetRayOrigin(from, ngFrom, to - from);
  Vec3 target = offsetRayOrigin(to, ngTo, from - to);
  Vec3 d = target - o;
  float len = glm::length(d);
  Ray r;
  r.origin = o;
  r.direction = len > 0.0f ? d / len : ngFrom;
  r.tMin = 0.0f;
  r.tMax = len * (1.0f - 1e-5f);
  return r;
}

}  // namespace prisme
