#pragma once
// Spawning secondary rays without self-intersection: the origin is moved off the surface by
// a bound on the error of the computed hit point, projected on the normal (Pharr, Jakob,
// Humphreys, "Physically Based Rendering", 4th ed., section 6.8.6).
//
// The error of a coordinate of a hit point is that of the values it was computed from: a
// mesh hit interpolates the triangle's corners, so its error scales with the corners'
// coordinates, not the point's own (a point near the origin of a triangle 1000 units across
// has the error of coordinates near 1000). The bound is kErrorUlps units in the last place of
// those magnitudes, generous against the few ULPs the interpolation leaves, so that it also
// covers the rounding of Embree's watertight test of the next ray against the same triangle.
// Since it scales with the geometry, the offset is the same fraction of the scene at every
// scale: contact shadows and closed rooms render alike from 1e-8 to 1e11 units (a closed
// box, scenes/hard/enclosure.json, scaled). Spawned rays then use tMin = 0.
#include <cmath>
#include <limits>

#include "core/math.h"
#include "core/ray.h"

namespace prisme {

namespace ray_offset_detail {
inline constexpr float kErrorUlps = 256.0f;
inline constexpr float kEpsilon = std::numeric_limits<float>::epsilon();  // 2^-23
}  // namespace ray_offset_detail

// The error bound of a point computed from values whose coordinates are at most `magnitude`
// in absolute value, per coordinate.
inline Vec3 pointErrorBound(const Vec3& magnitude) {
  return magnitude * (ray_offset_detail::kErrorUlps * ray_offset_detail::kEpsilon);
}
// The bound of a point interpolated from a triangle's corners (or of a point on it). Each
// magnitude is at least 2^-16 of the largest: a coordinate the interpolation computes
// exactly (an axis-aligned plane through the origin) has no error, and an offset of zero, or
// one so small that it flushes to zero in Embree's test, would leave the origin on the
// plane, which then blocks the ray.
inline Vec3 triangleErrorBound(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 m = glm::max(glm::abs(a), glm::max(glm::abs(b), glm::abs(c)));
  const float floor = std::max(m.x, std::max(m.y, m.z)) * 0x1p-16f;
  return pointErrorBound(glm::max(m, Vec3(floor)));
}
// The bound of a point on a sphere, centre + radius * n.
inline Vec3 sphereErrorBound(const Vec3& center, float radius) {
  return pointErrorBound(glm::abs(center) + Vec3(std::abs(radius)));
}

// Moves p off its surface along ng (unit geometric normal), to the side that w points to, by
// the error bound pError of p projected on the normal. No rounding step is needed to leave
// the surface: along the normal's largest component c (at least 1/sqrt 3), the move is at
// least kErrorUlps / sqrt 3 > 100 ULPs of p[c], since pError[c] bounds |p[c]| that many
// times over.
inline Vec3 offsetRayOrigin(const Vec3& p, const Vec3& ng, const Vec3& w, const Vec3& pError) {
  const Vec3 n = glm::dot(ng, w) < 0.0f ? -ng : ng;
  return p + glm::dot(glm::abs(n), pError) * n;
}

// Ray leaving surface point p (normal ng, error bound pError) in unit direction dir.
inline Ray spawnRay(const Vec3& p, const Vec3& ng, const Vec3& pError, const Vec3& dir) {
  Ray r;
  r.origin = offsetRayOrigin(p, ng, dir, pError);
  r.direction = dir;
  r.tMin = 0.0f;
  return r;
}

// Shadow ray between two surface points, both offset off their surfaces so that neither
// endpoint's own surface can occlude it. tMax stops just short of the offset target.
inline Ray spawnRayTo(const Vec3& from, const Vec3& ngFrom, const Vec3& errFrom, const Vec3& to,
                      const Vec3& ngTo, const Vec3& errTo) {
  Vec3 o = offsetRayOrigin(from, ngFrom, to - from, errFrom);
  Vec3 target = offsetRayOrigin(to, ngTo, from - to, errTo);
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
