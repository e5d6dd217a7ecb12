#include "geometry/interaction.h"

namespace prisme {
namespace {

// a b - c d with the rounding error of one product recovered (Kahan's algorithm, as pbrt-v4's
// DifferenceOfProducts): the normal equations' determinant cancels badly for thin triangles.
float differenceOfProducts(float a, float b, float c, float d) {
  const float cd = c * d;
  const float err = std::fma(-c, d, cd);
  return std::fma(a, b, -cd) + err;
}

float clampDerivative(float x) {
  constexpr float kLimit = 1e8f;
  return std::isfinite(x) ? std::clamp(x, -kLimit, kLimit) : 0.0f;
}

}  // namespace

void SurfaceInteraction::computeUvDifferentials(const Vec3& dpdx, const Vec3& dpdy) {
  duvdx = duvdy = Vec2(0.0f);
  if (!isFinite(dpdx) || !isFinite(dpdy)) return;
  // The normal equations (A^T A) x = A^T b with A = [dpdu dpdv].
  const float ata00 = glm::dot(dpdu, dpdu), ata01 = glm::dot(dpdu, dpdv),
              ata11 = glm::dot(dpdv, dpdv);
  const float det = differenceOfProducts(ata00, ata11, ata01, ata01);
  // Parallel or zero partials (a degenerate triangle or uv mapping, a sphere's pole) give no
  // plane to solve in: the footprint is unknown and the lookup reads level 0.
  if (!(det > 1e-12f * ata00 * ata11)) return;
  const float invDet = 1.0f / det;
  if (!std::isfinite(invDet)) return;
  const float atb0x = glm::dot(dpdu, dpdx), atb1x = glm::dot(dpdv, dpdx);
  const float atb0y = glm::dot(dpdu, dpdy), atb1y = glm::dot(dpdv, dpdy);
  duvdx = Vec2(clampDerivative(differenceOfProducts(ata11, atb0x, ata01, atb1x) * invDet),
               clampDerivative(differenceOfProducts(ata00, atb1x, ata01, atb0x) * invDet));
  duvdy = Vec2(clampDerivative(differenceOfProducts(ata11, atb0y, ata01, atb1y) * invDet),
               clampDerivative(differenceOfProducts(ata00, atb1y, ata01, atb0y) * invDet));
}

}  // namespace prisme
