#pragma once
// dp/du and dp/dv of the surfaces prisme intersects, for tangent frames (dpdu) and texture
// footprints (both: SurfaceInteraction::computeUvDifferentials). A degenerate
// parameterisation leaves the partials it cannot give at zero; the caller substitutes a
// fallback tangent for dpdu, and a zero dpdv makes the uv derivatives zero.
#include <cmath>

#include "core/math.h"

namespace prisme {

struct SurfacePartials {
  Vec3 dpdu{0.0f}, dpdv{0.0f};
};

// A triangle with edges dp1 = p1 - p0, dp2 = p2 - p0 and texture-coordinate edges duv1, duv2:
// the solution of dp_i = duv_i.x dpdu + duv_i.y dpdv (pbrt-v4's Triangle). `hasArea`: false
// for a triangle of zero area, which has no plane for uv to change in (dpdv stays zero).
inline SurfacePartials trianglePartials(const Vec3& dp1, const Vec3& dp2, Vec2 duv1, Vec2 duv2,
                                        bool hasArea) {
  SurfacePartials sp;
  float det = duv1.x * duv2.y - duv1.y * duv2.x;
  Vec3 dpdu = (duv2.y * dp1 - duv1.y * dp2) / det;
  if (!(std::abs(det) > 1e-20f) || !isFinite(dpdu) || glm::dot(dpdu, dpdu) == 0.0f) return sp;
  sp.dpdu = dpdu;
  if (!hasArea) return sp;
  sp.dpdv = (duv1.x * dp2 - duv2.x * dp1) / det;
  if (!isFinite(sp.dpdv)) sp.dpdv = Vec3(0.0f);
  return sp;
}

// The sphere of `radius` at unit normal n, parameterised as pbrt-v4's with +Y as the pole:
// u = φ / 2π, v = 1 - θ / π with cos θ = n.y. dp/du = 2π r (-n.z, 0, n.x) and
// dp/dv = -π dp/dθ; both are zero at the poles, where u is undefined. `withDpdv`: false
// leaves dpdv zero (hits that read no texture skip its square root).
inline SurfacePartials spherePartials(const Vec3& n, float radius, bool withDpdv) {
  SurfacePartials sp;
  sp.dpdu = 2.0f * kPi * radius * Vec3(-n.z, 0.0f, n.x);
  if (!(glm::dot(sp.dpdu, sp.dpdu) > 1e-12f * radius * radius)) {
    sp.dpdu = Vec3(0.0f);
    return sp;
  }
  if (!withDpdv) return sp;
  const float sinTheta = std::sqrt(n.x * n.x + n.z * n.z);
  sp.dpdv = kPi * radius * Vec3(-n.x * n.y / sinTheta, sinTheta, -n.z * n.y / sinTheta);
  return sp;
}

}  // namespace prisme
