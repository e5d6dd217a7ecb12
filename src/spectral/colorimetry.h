#pragma once
// CIE colourimetry in double precision: chromaticity, CIELAB, RGB working spaces and
// chromatic adaptation. Every matrix is derived from published primaries and white points
// rather than copied, so a typo in a constant cannot silently skew one direction only.
#include "core/math.h"

namespace prisme::color {

// GLM stores matrices column-major; published colour matrices are written row by row, so
// building from rows keeps the code readable next to the paper it came from.
Mat3d matrixFromRows(const Vec3d& r0, const Vec3d& r1, const Vec3d& r2);

struct Xyy {
  double x, y, Y;
};

// White points as XYZ with Y = 1, CIE 1931 2 degree observer.
// D65, A and D50 are the project's own numbers: the illuminant tables in spectra/ integrated
// against spectra/cie1931_2deg.spd on its 5 nm grid (360..830 nm), so a spectrally rendered
// white surface lands exactly on them.
inline constexpr Vec3d kWhiteD65{0.95047, 1.0, 1.08897};
inline constexpr Vec3d kWhiteA{1.09850, 1.0, 0.35585};
// Same integration for spectra/d50.spd; the ICC PCS white (0.9642, 1, 0.8249) and ASTM
// E308's (0.96422, 1, 0.82521) differ from it in the fourth decimal.
inline constexpr Vec3d kWhiteD50{0.96414, 1.0, 0.82507};
// ACES white (approximately D60): chromaticity x = 0.32168, y = 0.33767, SMPTE ST 2065-1.
inline constexpr Vec3d kWhiteD60Aces{0.32168 / 0.33767, 1.0, (1.0 - 0.32168 - 0.33767) / 0.33767};

// Black (and any XYZ whose sum is not positive) has no chromaticity; it gets the D65
// chromaticity so downstream code never sees NaN.
Xyy xyzToXyy(const Vec3d& xyz);
// y = 0 is the chromaticity of nothing visible; it maps to black instead of infinity.
Vec3d xyyToXyz(const Xyy& xyy);

// CIE 1976 L*a*b* (CIE 015:2004) relative to whiteXyz, with the exact rational constants
// epsilon = 216/24389 and kappa = 24389/27 so both branches meet exactly.
Vec3d xyzToLab(const Vec3d& xyz, const Vec3d& whiteXyz);
Vec3d labToXyz(const Vec3d& lab, const Vec3d& whiteXyz);

// RGB -> XYZ matrix of an additive RGB space from its primaries' and white's chromaticities:
// each column is a primary's XYZ scaled so that RGB (1, 1, 1) reproduces the white with Y = 1.
Mat3d rgbToXyzFromPrimaries(double xr, double yr, double xg, double yg, double xb, double yb,
                            double xw, double yw);

// Linear sRGB (IEC 61966-2-1, Rec.709 primaries, D65). Matches B. Lindbloom's published
// matrices to 1e-7; see colorimetry.cpp for which D65 that requires.
Mat3d linearSrgbToXyz();
Mat3d xyzToLinearSrgb();

// Von Kries adaptation in the Bradford cone space (Lam 1985, as used by ICC v4 and
// Lindbloom): maps XYZ seen under srcWhite to the corresponding colour under dstWhite.
Mat3d bradfordAdaptation(const Vec3d& srcWhite, const Vec3d& dstWhite);

// ACEScg: AP1 primaries with the ACES white (Academy S-2014-004). The renderer's XYZ is
// relative to D65, so these include a Bradford adaptation between kWhiteD65 and
// kWhiteD60Aces: a D65-lit white surface becomes ACEScg (1, 1, 1), which is what artists and
// OCIO configs expect of "neutral" in ACEScg. Bradford because the ACES CTL reference
// transforms (D60_2_D65_CAT) and the OCIO ACES configs use it, so our numbers agree with theirs.
Mat3d xyzD65ToAcescg();
Mat3d acescgToXyzD65();

// sRGB transfer curve (IEC 61966-2-1). Negative inputs stay on the linear segment so the
// pair remains monotone and invertible for out-of-gamut values.
double linearToSrgbEncoded(double linear);
double srgbEncodedToLinear(double encoded);
Vec3d linearToSrgbEncoded(const Vec3d& linear);
Vec3d srgbEncodedToLinear(const Vec3d& encoded);

}  // namespace prisme::color
