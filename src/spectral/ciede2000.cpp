#include "spectral/ciede2000.h"

#include <cmath>
#include <numbers>

namespace prisme::color {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// 25^7 from eqs. (4) and (17): the chroma at which C^7 / (C^7 + 25^7) is one half.
constexpr double k25Pow7 = 6103515625.0;

double pow7(double x) {
  const double x2 = x * x;
  return x2 * x2 * x2 * x;
}

// Hue angle in [0, 360) degrees. Sharma et al. define an achromatic colour's hue as 0, but
// atan2(0, -0.0) is 180. (dE00 itself cannot tell: with C1'C2' = 0 the hue difference is 0 and
// the mean hue only scales that zero; the guard keeps the intermediates as the paper has them.)
double hueDegrees(double b, double aPrime) {
  if (b == 0.0 && aPrime == 0.0) return 0.0;
  const double h = std::atan2(b, aPrime) * kRadToDeg;
  return h < 0.0 ? h + 360.0 : h;
}

}  // namespace

double deltaE2000(const Vec3d& lab1, const Vec3d& lab2) {
  const double l1 = lab1.x, a1 = lab1.y, b1 = lab1.z;
  const double l2 = lab2.x, a2 = lab2.y, b2 = lab2.z;

  // Sharma et al. eqs. (2)-(7): stretch a* near the neutral axis.
  const double cBar = 0.5 * (std::hypot(a1, b1) + std::hypot(a2, b2));
  const double cBar7 = pow7(cBar);
  const double g = 0.5 * (1.0 - std::sqrt(cBar7 / (cBar7 + k25Pow7)));
  const double a1p = (1.0 + g) * a1;
  const double a2p = (1.0 + g) * a2;
  const double c1p = std::hypot(a1p, b1);
  const double c2p = std::hypot(a2p, b2);
  const double h1p = hueDegrees(b1, a1p);
  const double h2p = hueDegrees(b2, a2p);
  const bool achromatic = c1p * c2p == 0.0;

  // Eqs. (8)-(11): differences, taking the hue difference the short way round the circle.
  const double dLp = l2 - l1;
  const double dCp = c2p - c1p;
  double dhp = 0.0;
  if (!achromatic) {
    dhp = h2p - h1p;
    if (dhp > 180.0) {
      dhp -= 360.0;
    } else if (dhp < -180.0) {
      dhp += 360.0;
    }
  }
  const double dHp = 2.0 * std::sqrt(c1p * c2p) * std::sin(0.5 * dhp * kDegToRad);

  // Eqs. (12)-(14): means, the mean hue again on the short arc (or the plain sum when a colour
  // is achromatic, which only ever multiplies a zero hue difference).
  const double lBarP = 0.5 * (l1 + l2);
  const double cBarP = 0.5 * (c1p + c2p);
  double hBarP = h1p + h2p;
  if (!achromatic) {
    if (std::abs(h1p - h2p) <= 180.0) {
      hBarP *= 0.5;
    } else if (hBarP < 360.0) {
      hBarP = 0.5 * (hBarP + 360.0);
    } else {
      hBarP = 0.5 * (hBarP - 360.0);
    }
  }

  // Eqs. (15)-(22): weighting functions and the blue-region rotation term.
  const double t = 1.0 - 0.17 * std::cos((hBarP - 30.0) * kDegToRad) +
                   0.24 * std::cos(2.0 * hBarP * kDegToRad) +
                   0.32 * std::cos((3.0 * hBarP + 6.0) * kDegToRad) -
                   0.20 * std::cos((4.0 * hBarP - 63.0) * kDegToRad);
  const double dTheta = 30.0 * std::exp(-sqr((hBarP - 275.0) / 25.0));
  const double cBarP7 = pow7(cBarP);
  const double rC = 2.0 * std::sqrt(cBarP7 / (cBarP7 + k25Pow7));
  const double lDev2 = sqr(lBarP - 50.0);
  const double sL = 1.0 + 0.015 * lDev2 / std::sqrt(20.0 + lDev2);
  const double sC = 1.0 + 0.045 * cBarP;
  const double sH = 1.0 + 0.015 * cBarP * t;
  const double rT = -std::sin(2.0 * dTheta * kDegToRad) * rC;

  const double tl = dLp / sL;
  const double tc = dCp / sC;
  const double th = dHp / sH;
  // Clamp before the root: the rotation term can push a zero sum a hair below zero.
  return safeSqrt(tl * tl + tc * tc + th * th + rT * tc * th);
}

double deltaE76(const Vec3d& lab1, const Vec3d& lab2) {
  return glm::length(lab1 - lab2);
}

}  // namespace prisme::color
