#pragma once
// Pinhole camera: a ray through (x, y) in raster space, y down.
#include "core/ray.h"
#include "scene/scene_description.h"

namespace prisme {

class Camera {
 public:
  explicit Camera(const CameraDescription& d) : width_(d.width), height_(d.height) {
    origin_ = d.position;
    forward_ = glm::normalize(d.lookAt - d.position);
    right_ = glm::normalize(glm::cross(forward_, d.up));
    up_ = glm::cross(right_, forward_);
    tanHalf_ = std::tan(glm::radians(d.verticalFovDegrees) * 0.5f);
    aspect_ = static_cast<float>(d.width) / static_cast<float>(d.height);
  }

  Ray generateRay(float x, float y) const {
    float sx = (2.0f * x / static_cast<float>(width_) - 1.0f) * tanHalf_ * aspect_;
    float sy = (1.0f - 2.0f * y / static_cast<float>(height_)) * tanHalf_;
    Ray r;
    r.origin = origin_;
    r.direction = glm::normalize(forward_ + sx * right_ + sy * up_);
    return r;
  }

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  Vec3 origin_, forward_, right_, up_;
  float tanHalf_, aspect_;
  int width_, height_;
};

}  // namespace prisme
