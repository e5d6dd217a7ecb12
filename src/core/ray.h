#pragma once
#include <limits>

#include "core/math.h"

namespace prisme {

struct Ray {
  Vec3 origin{0.0f};
  Vec3 direction{0.0f, 0.0f, 1.0f};  // unit length
  float tMin = 0.0f;
  float tMax = std::numeric_limits<float>::infinity();
};

}  // namespace prisme
