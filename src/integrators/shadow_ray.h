#pragma once
// The visibility test between a shading point and a sampled light point, shared by the
// integrators that trace shadow rays (path, whitted).
#include "geometry/embree_scene.h"
#include "geometry/ray_offset.h"
#include "integrators/path_stats.h"
#include "lights/light.h"

namespace prisme {

// `p` the shading point, `ng` its geometric normal on the side the ray leaves from, `pError`
// the bound on p's error.
template <int N>
bool unoccluded(const EmbreeScene& embree, const Vec3& p, const Vec3& ng, const Vec3& pError,
                const LightSample<N>& ls, PathStats& stats) {
  ++stats.shadowRays;
  Ray shadow;
  shadow.origin = offsetRayOrigin(p, ng, ls.wi, pError);
  if (std::isinf(ls.distance)) {
    shadow.direction = ls.wi;
  } else {
    // Aim at the light point lifted off its own surface, and stop just short of it. A point
    // light has no surface: the ray stops only where rounding could reach the point, so an
    // occluder a hair's breadth from the light still hides it.
    const bool onSurface = ls.n != Vec3(0.0f);
    Vec3 target = onSurface ? offsetRayOrigin(ls.p, ls.n, -ls.wi, ls.pError) : ls.p;
    Vec3 d = target - shadow.origin;
    float len = glm::length(d);
    if (!(len > 0.0f)) return true;
    shadow.direction = d / len;
    shadow.tMax = len * (onSurface ? 1.0f - 1e-4f : 1.0f - 1e-6f);
  }
  return !embree.occluded(shadow);
}

}  // namespace prisme
