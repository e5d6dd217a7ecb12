#pragma once
// What a ray hit, in the form the integrators and BSDFs need.
#include <cstdint>
#include <optional>

#include "core/math.h"
#include "geometry/shading_mode.h"
#include "textures/uv_footprint.h"

namespace prisme {

// The corners of the hit triangle in world space: what Gouraud shading evaluates the light
// at before interpolating it with SurfaceInteraction::barycentric.
struct TriangleVertices {
  Vec3 p[3];  // positions
  Vec3 n[3];  // unit vertex normals (analytic, given, or built from the faces)
};

struct SurfaceInteraction {
  Vec3 p{0.0f};  // on the surface (re-projected, not origin + t * dir)
  // A bound on the error of each coordinate of p, from the values it was computed from
  // (geometry/ray_offset.h): what a ray spawned at p is offset by.
  Vec3 pError{0.0f};
  Vec3 ng{0.0f};  // geometric normal, unit, from the winding (sphere: outward); NOT flipped
                  // towards the ray -- frontFace says which side the ray came from
  Vec3 ns{0.0f};  // shading normal: ng for Flat, interpolated vertex normals for Phong and
                  // Gouraud; always in the same hemisphere as ng
  Vec2 uv{0.0f};
  Vec3 dpdu{0.0f};  // surface tangent along u; never zero (falls back to a frame vector)
  // The partial derivative along v; zero where the parameterisation is degenerate (then dpdu
  // is the fallback tangent, and the uv derivatives below are zero).
  Vec3 dpdv{0.0f};
  // The change of uv per pixel, when computeUvDifferentials has been called (trilinear
  // textures); zero otherwise, which reads level 0.
  Vec2 duvdx{0.0f}, duvdy{0.0f};
  float t = 0.0f;
  uint32_t shapeId = 0, primId = 0;
  bool frontFace = true;  // dot(ray direction, ng) < 0
  // Meshes: (b0, b1, b2) of the hit, p = b0 p0 + b1 p1 + b2 p2 for the triangle's corners
  // in index order. Spheres: (1, 0, 0).
  Vec3 barycentric{1.0f, 0.0f, 0.0f};
  // The mesh's mode; analytic spheres report Phong (ns is their exact normal).
  ShadingMode shading = ShadingMode::Phong;
  // Set only for Gouraud meshes, so Flat and Phong hits copy no vertex data.
  std::optional<TriangleVertices> vertices;

  // ng oriented to the side of `w`: the normal to offset a ray leaving in direction w.
  Vec3 ngFacing(const Vec3& w) const { return glm::dot(ng, w) < 0.0f ? -ng : ng; }

  // duv/dx and duv/dy from the change of p per pixel (dpdx, dpdy, in the tangent plane): the
  // least-squares solution of dp = dpdu du + dpdv dv (pbrt-v4's
  // SurfaceInteraction::ComputeDifferentials; Pharr, Jakob, Humphreys, "Physically Based
  // Rendering", 4th ed., section 10.1.1). Clamped to finite values; a degenerate
  // parameterisation or footprint gives 0, never NaN.
  void computeUvDifferentials(const Vec3& dpdx, const Vec3& dpdy);
  // What a texture lookup reads.
  UvFootprint uvFootprint() const { return {uv, duvdx, duvdy}; }
};

}  // namespace prisme
