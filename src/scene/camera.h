#pragma once
// Perspective camera: a ray through (x, y) in raster space, y down. A pinhole, or a thin
// lens of radius "aperture_radius" focused at "focus_distance" along the view axis
// (pbrt-v4's PerspectiveCamera model; Pharr, Jakob and Humphreys, "Physically Based
// Rendering", 4th ed., 2023, section 5.2.3): the ray leaves a point of the lens disk
// towards the point the pinhole ray reaches on the plane of focus, so that plane is sharp
// and a point at depth d is spread over an image-plane disk of radius
// aperture_radius * |1/focus_distance - 1/d| (the image plane at distance 1).
//
// approximateDpDxy gives the footprint of a pixel at any surface point for texture filtering
// (pbrt-v4's CameraBase::Approximate_dp_dxy, section 10.1.1 of the same book).
#include <algorithm>
#include <cmath>

#include "core/ray.h"
#include "core/warp.h"
#include "scene/scene_description.h"

namespace prisme {

class Camera {
 public:
  explicit Camera(const CameraDescription& d)
      : lensRadius_(d.apertureRadius),
        focusDistance_(d.focusDistance),
        width_(d.width),
        height_(d.height) {
    origin_ = d.position;
    forward_ = glm::normalize(d.lookAt - d.position);
    right_ = glm::normalize(glm::cross(forward_, d.up));
    up_ = glm::cross(right_, forward_);
    tanHalf_ = std::tan(glm::radians(d.verticalFovDegrees) * 0.5f);
    aspect_ = static_cast<float>(d.width) / static_cast<float>(d.height);
    // The camera's change of direction per pixel, in camera space (x right, y up, z
    // forward): the unit ray one pixel right of (below) the image centre minus the central
    // one. A pixel is 2 tan(fov/2) / height wide on the image plane along either axis, and
    // spans the most angle at the centre; pbrt-v4's FindMinimumDifferentials takes the
    // smallest over the image instead (towards the corners, up to cos² of their angle off
    // axis smaller), so these footprints are that much wider there: they blur, not alias.
    // A thin lens shares the pinhole's differentials, as pbrt-v4's at the lens centre.
    const float pixel = 2.0f * tanHalf_ / static_cast<float>(d.height);
    minDirX_ = glm::normalize(Vec3(pixel, 0.0f, 1.0f)) - Vec3(0.0f, 0.0f, 1.0f);
    minDirY_ = glm::normalize(Vec3(0.0f, -pixel, 1.0f)) - Vec3(0.0f, 0.0f, 1.0f);
  }

  // The pinhole ray.
  Ray generateRay(float x, float y) const {
    Ray r;
    r.origin = origin_;
    r.direction = glm::normalize(imagePlane(x, y));
    return r;
  }

  // uLens in [0, 1)^2 picks the point on the lens (concentric disk map); a pinhole camera
  // ignores it and gives the ray above, bit for bit.
  bool hasLens() const { return lensRadius_ > 0.0f; }  // else a pinhole: no lens sample
  Ray generateRay(float x, float y, Vec2 uLens) const {
    if (!hasLens()) return generateRay(x, y);
    const Vec2 lens = lensRadius_ * warp::squareToUniformDisk(uLens);
    const Vec3 offset = lens.x * right_ + lens.y * up_;
    Ray r;
    r.origin = origin_ + offset;
    // imagePlane's component along the view axis is 1: times the focus distance it reaches
    // the plane of focus.
    r.direction = glm::normalize(focusDistance_ * imagePlane(x, y) - offset);
    return r;
  }

  int width() const { return width_; }
  int height() const { return height_; }

  struct PositionDifferentials {
    Vec3 dpdx{0.0f}, dpdy{0.0f};
  };
  // How far a surface point p with unit normal n moves per pixel along the image's x and y:
  // the camera's smallest direction differentials turned to the ray from the camera through
  // p, intersected with the tangent plane at p, and scaled by max(1/8, 1/sqrt(spp)) since
  // several samples per pixel filter the texture too (pbrt-v4's Approximate_dp_dxy). Used
  // at every vertex of a path, as pbrt-v4 does for indirect rays: it ignores the spreading
  // by curved reflectors and refractors, and defocus. A ray nearly in the tangent plane
  // gives non-finite values, which the uv solve turns into 0.
  PositionDifferentials approximateDpDxy(const Vec3& p, const Vec3& n, int spp) const {
    const Vec3 q = p - origin_;
    const Vec3 pCamera(glm::dot(q, right_), glm::dot(q, up_), glm::dot(q, forward_));
    const Vec3 nCamera(glm::dot(n, right_), glm::dot(n, up_), glm::dot(n, forward_));
    const float distance = glm::length(pCamera);
    PositionDifferentials out;
    if (!(distance > 0.0f)) return out;
    // Rotated so that p lies on the +z axis ("down z"), where the differentials apply.
    const Mat3 downZ = rotateFromTo(pCamera / distance, Vec3(0.0f, 0.0f, 1.0f));
    const Vec3 nDownZ = downZ * nCamera;
    const float planeD = nDownZ.z * distance;  // the tangent plane: dot(nDownZ, x) = planeD
    const auto along = [&](const Vec3& dir) {
      const Vec3 d = Vec3(0.0f, 0.0f, 1.0f) + dir;
      const float t = planeD / glm::dot(nDownZ, d);
      const Vec3 offset = glm::transpose(downZ) * (t * d - Vec3(0.0f, 0.0f, distance));
      return offset.x * right_ + offset.y * up_ + offset.z * forward_;
    };
    const float scale = std::max(0.125f, 1.0f / std::sqrt(static_cast<float>(std::max(spp, 1))));
    out.dpdx = scale * along(minDirX_);
    out.dpdy = scale * along(minDirY_);
    return out;
  }

 private:
  // The point at distance 1 along the view axis that raster (x, y) looks through.
  Vec3 imagePlane(float x, float y) const {
    float sx = (2.0f * x / static_cast<float>(width_) - 1.0f) * tanHalf_ * aspect_;
    float sy = (1.0f - 2.0f * y / static_cast<float>(height_)) * tanHalf_;
    return forward_ + sx * right_ + sy * up_;
  }

  // The rotation taking unit `from` to unit `to`, by two reflections (Möller and Hughes,
  // "Efficiently building a matrix to rotate one vector to another", 1999; pbrt-v4's
  // RotateFromTo): stable for any pair, opposite ones included.
  static Mat3 rotateFromTo(const Vec3& from, const Vec3& to) {
    Vec3 refl;
    if (std::abs(from.x) < 0.72f && std::abs(to.x) < 0.72f)
      refl = Vec3(1.0f, 0.0f, 0.0f);
    else if (std::abs(from.y) < 0.72f && std::abs(to.y) < 0.72f)
      refl = Vec3(0.0f, 1.0f, 0.0f);
    else
      refl = Vec3(0.0f, 0.0f, 1.0f);
    const Vec3 u = refl - from, v = refl - to;
    const float uu = glm::dot(u, u), vv = glm::dot(v, v), uv = glm::dot(u, v);
    Mat3 r(1.0f);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        r[j][i] -= 2.0f / uu * u[i] * u[j] + 2.0f / vv * v[i] * v[j] -
                   4.0f * uv / (uu * vv) * v[i] * u[j];  // glm: r[column][row]
    return r;
  }

  Vec3 origin_, forward_, right_, up_;
  Vec3 minDirX_{0.0f}, minDirY_{0.0f};
  float tanHalf_, aspect_;
  float lensRadius_, focusDistance_;
  int width_, height_;
};

}  // namespace prisme
