#pragma once
// Vector types and constants shared by every module; GLM does the arithmetic.
#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace prisme {

using Vec2 = glm::vec2;
using Vec3 = glm::vec3;
using Vec4 = glm::vec4;
using Mat3 = glm::mat3;
using Mat4 = glm::mat4;
using Vec3d = glm::dvec3;
using Mat3d = glm::dmat3;

inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kInvPi = 0.31830988618379067154f;
inline constexpr float kInv2Pi = 0.15915494309189533577f;
inline constexpr float kInv4Pi = 0.07957747154594766788f;

template <typename T>
constexpr T sqr(T x) {
  return x * x;
}

// sqrt that never turns a tiny negative rounding error into NaN.
inline float safeSqrt(float x) {
  return std::sqrt(std::max(0.0f, x));
}
inline double safeSqrt(double x) {
  return std::sqrt(std::max(0.0, x));
}

inline bool isFinite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
inline bool isFinite(const Vec3d& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

inline float maxComponent(const Vec3& v) {
  return std::max(v.x, std::max(v.y, v.z));
}

}  // namespace prisme
