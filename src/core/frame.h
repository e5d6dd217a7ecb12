#pragma once
// An orthonormal frame around a normal; BSDFs work in its local coordinates (z = normal).
#include "core/math.h"

namespace prisme {

struct Frame {
  Vec3 s{1, 0, 0}, t{0, 1, 0}, n{0, 0, 1};

  Frame() = default;
  // Duff et al. 2017, "Building an orthonormal basis, revisited": branchless, continuous
  // except at n.z = -1 exactly, and free of the normalisation that makes older forms NaN.
  explicit Frame(const Vec3& normal) : n(normal) {
    float sign = std::copysign(1.0f, n.z);
    float a = -1.0f / (sign + n.z);
    float b = n.x * n.y * a;
    s = Vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
    t = Vec3(b, sign + n.y * n.y * a, -n.y);
  }
  // Frame with a preferred tangent (anisotropic models): s follows `tangent` projected
  // onto the plane of n; falls back to the branchless frame when the tangent is parallel.
  Frame(const Vec3& normal, const Vec3& tangent) : Frame(normal) {
    Vec3 p = tangent - n * glm::dot(n, tangent);
    float len2 = glm::dot(p, p);
    if (len2 > 1e-12f) {
      s = p / std::sqrt(len2);
      t = glm::cross(n, s);
    }
  }

  Vec3 toLocal(const Vec3& v) const { return {glm::dot(v, s), glm::dot(v, t), glm::dot(v, n)}; }
  Vec3 toWorld(const Vec3& v) const { return s * v.x + t * v.y + n * v.z; }
};

}  // namespace prisme
