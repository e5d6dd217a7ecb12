// The warps' building blocks: the inline sine and cosine the concentric disk map uses, and
// the map itself, against the library functions and the definition.
#include <gtest/gtest.h>

#include <cmath>

#include "core/warp.h"

namespace prisme {
namespace {

TEST(Warp, QuarterTurnSineAndCosineMatchTheLibraryToTwoUlps) {
  for (int i = -100000; i <= 100000; ++i) {
    float x = static_cast<float>(i) * (kPi / 4.0f) / 100000.0f;
    Vec2 cs = warp::cosSinQuarterTurn(x);
    double c = std::cos(double(x)), s = std::sin(double(x));
    ASSERT_NEAR(cs.x, c, 2.0 * 6e-8) << x;
    ASSERT_NEAR(cs.y, s, 2.0 * 6e-8 * std::max(std::abs(s), 1e-30) + 1e-12) << x;
  }
}

// Shirley-Chiu: each square point maps to radius max(|a|, |b|) at the wedge's angle.
TEST(Warp, ConcentricDiskMapMatchesItsDefinition) {
  for (int i = 0; i <= 200; ++i)
    for (int j = 0; j <= 200; ++j) {
      Vec2 u(i / 200.0f, j / 200.0f);
      double a = 2.0 * u.x - 1.0, b = 2.0 * u.y - 1.0;
      if (a == 0.0 && b == 0.0) continue;
      double r, phi;
      if (a * a > b * b) {
        r = a, phi = M_PI / 4.0 * (b / a);
      } else {
        r = b, phi = M_PI / 2.0 - M_PI / 4.0 * (a / b);
      }
      Vec2 d = warp::squareToUniformDisk(u);
      ASSERT_NEAR(d.x, r * std::cos(phi), 3e-7) << u.x << "," << u.y;
      ASSERT_NEAR(d.y, r * std::sin(phi), 3e-7) << u.x << "," << u.y;
      ASSERT_LE(glm::length(d), 1.0f + 1e-6f);
    }
}

}  // namespace
}  // namespace prisme
