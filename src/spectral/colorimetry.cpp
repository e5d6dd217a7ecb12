#include "spectral/colorimetry.h"

#include <cmath>

namespace prisme::color {

namespace {

// CIE 015:2004 CIELAB constants written as exact ratios (Lindbloom's "actual CIE standard"
// note): the decimal 0.008856 / 903.3 leave a small jump where the cube root and the linear
// segment meet.
constexpr double kLabEpsilon = 216.0 / 24389.0;
constexpr double kLabKappa = 24389.0 / 27.0;

double labF(double t) {
  return t > kLabEpsilon ? std::cbrt(t) : (kLabKappa * t + 16.0) / 116.0;
}

double labFInverse(double f) {
  const double f3 = f * f * f;
  return f3 > kLabEpsilon ? f3 : (116.0 * f - 16.0) / kLabKappa;
}

// The D65 that Lindbloom's published sRGB matrices were computed from: XYZ (0.95047, 1,
// 1.08883), the ASTM E308 tabulation. The sRGB standard's rounded chromaticity (0.3127,
// 0.3290) gives matrices differing from the published ones by up to 5e-4, so the published
// numbers can only be reproduced from this white.
constexpr double kSrgbWhiteSum = 0.95047 + 1.0 + 1.08883;
constexpr double kSrgbWhiteX = 0.95047 / kSrgbWhiteSum;
constexpr double kSrgbWhiteY = 1.0 / kSrgbWhiteSum;

// Bradford cone response matrix, Lam (1985), as tabulated by Lindbloom and the ICC v4 spec.
Mat3d bradfordCone() {
  return matrixFromRows(Vec3d(0.8951, 0.2664, -0.1614), Vec3d(-0.7502, 1.7135, 0.0367),
                        Vec3d(0.0389, -0.0685, 1.0296));
}

// sRGB transfer curve breakpoints and coefficients, IEC 61966-2-1:1999.
constexpr double kSrgbLinearBreak = 0.0031308;
constexpr double kSrgbEncodedBreak = 0.04045;
constexpr double kSrgbSlope = 12.92;
constexpr double kSrgbGamma = 2.4;
constexpr double kSrgbOffset = 0.055;

}  // namespace

Mat3d matrixFromRows(const Vec3d& r0, const Vec3d& r1, const Vec3d& r2) {
  return glm::transpose(Mat3d(r0, r1, r2));
}

Xyy xyzToXyy(const Vec3d& xyz) {
  const double sum = xyz.x + xyz.y + xyz.z;
  if (!(sum > 0.0)) {
    const double whiteSum = kWhiteD65.x + kWhiteD65.y + kWhiteD65.z;
    return {kWhiteD65.x / whiteSum, kWhiteD65.y / whiteSum, xyz.y};
  }
  return {xyz.x / sum, xyz.y / sum, xyz.y};
}

Vec3d xyyToXyz(const Xyy& xyy) {
  if (xyy.y == 0.0) return Vec3d(0.0);
  const double scale = xyy.Y / xyy.y;
  return {xyy.x * scale, xyy.Y, (1.0 - xyy.x - xyy.y) * scale};
}

Vec3d xyzToLab(const Vec3d& xyz, const Vec3d& whiteXyz) {
  const double fx = labF(xyz.x / whiteXyz.x);
  const double fy = labF(xyz.y / whiteXyz.y);
  const double fz = labF(xyz.z / whiteXyz.z);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Vec3d labToXyz(const Vec3d& lab, const Vec3d& whiteXyz) {
  const double fy = (lab.x + 16.0) / 116.0;
  const double fx = fy + lab.y / 500.0;
  const double fz = fy - lab.z / 200.0;
  return {labFInverse(fx) * whiteXyz.x, labFInverse(fy) * whiteXyz.y, labFInverse(fz) * whiteXyz.z};
}

Mat3d rgbToXyzFromPrimaries(double xr, double yr, double xg, double yg, double xb, double yb,
                            double xw, double yw) {
  const auto xyzOf = [](double x, double y) { return Vec3d(x / y, 1.0, (1.0 - x - y) / y); };
  const Mat3d primaries(xyzOf(xr, yr), xyzOf(xg, yg), xyzOf(xb, yb));  // columns
  const Vec3d scale = glm::inverse(primaries) * xyzOf(xw, yw);
  return Mat3d(primaries[0] * scale.x, primaries[1] * scale.y, primaries[2] * scale.z);
}

Mat3d linearSrgbToXyz() {
  // Rec. ITU-R BT.709-6 primaries.
  static const Mat3d m =
      rgbToXyzFromPrimaries(0.64, 0.33, 0.30, 0.60, 0.15, 0.06, kSrgbWhiteX, kSrgbWhiteY);
  return m;
}

Mat3d xyzToLinearSrgb() {
  static const Mat3d m = glm::inverse(linearSrgbToXyz());
  return m;
}

Mat3d bradfordAdaptation(const Vec3d& srcWhite, const Vec3d& dstWhite) {
  const Mat3d cone = bradfordCone();
  const Vec3d src = cone * srcWhite;
  const Vec3d dst = cone * dstWhite;
  const Mat3d gain = matrixFromRows(Vec3d(dst.x / src.x, 0.0, 0.0), Vec3d(0.0, dst.y / src.y, 0.0),
                                    Vec3d(0.0, 0.0, dst.z / src.z));
  return glm::inverse(cone) * gain * cone;
}

Mat3d acescgToXyzD65() {
  // AP1 primaries and ACES white, Academy S-2014-004 (ACEScg) section 4.1.
  static const Mat3d m =
      bradfordAdaptation(kWhiteD60Aces, kWhiteD65) *
      rgbToXyzFromPrimaries(0.713, 0.293, 0.165, 0.830, 0.128, 0.044, 0.32168, 0.33767);
  return m;
}

Mat3d xyzD65ToAcescg() {
  // Inverting the whole product keeps the two directions exact inverses of each other.
  static const Mat3d m = glm::inverse(acescgToXyzD65());
  return m;
}

double linearToSrgbEncoded(double linear) {
  if (linear <= kSrgbLinearBreak) return kSrgbSlope * linear;
  return (1.0 + kSrgbOffset) * std::pow(linear, 1.0 / kSrgbGamma) - kSrgbOffset;
}

double srgbEncodedToLinear(double encoded) {
  if (encoded <= kSrgbEncodedBreak) return encoded / kSrgbSlope;
  return std::pow((encoded + kSrgbOffset) / (1.0 + kSrgbOffset), kSrgbGamma);
}

Vec3d linearToSrgbEncoded(const Vec3d& linear) {
  return {linearToSrgbEncoded(linear.x), linearToSrgbEncoded(linear.y),
          linearToSrgbEncoded(linear.z)};
}

Vec3d srgbEncodedToLinear(const Vec3d& encoded) {
  return {srgbEncodedToLinear(encoded.x), srgbEncodedToLinear(encoded.y),
          srgbEncodedToLinear(encoded.z)};
}

}  // namespace prisme::color
