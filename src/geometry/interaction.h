#pragma once
// What a ray hit, in the form the integrators and BSDFs need.
#include <cstdint>

#include "core/math.h"

namespace prisme {

struct SurfaceInteraction {
  Vec3 p{0.0f};   // on the surface (re-projected, not origin + t * dir)
  Vec3 ng{0.0f};  // geometric normal, unit, from the winding (sphere: outward); NOT flipped
                  // towards the ray -- frontFace says which side the ray came from
  Vec3 ns{0.0f};  // shading normal: ng for Flat, interpolated vertex normals for Phong;
                  // always in the same hemisphere as ng
  Vec2 uv{0.0f};
  Vec3 dpdu{0.0f};  // surface tangent along u; never zero (falls back to a frame vector)
  float t = 0.0f;
  uint32_t shapeId = 0, primId = 0;
  bool frontFace = true;  // dot(ray direction, ng) < 0

  // ng oriented to the side of `w`: the normal to offset a ray leaving in direction w.
  Vec3 ngFacing(const Vec3& w) const { return glm::dot(ng, w) < 0.0f ? -ng : ng; }
};

}  // namespace prisme
