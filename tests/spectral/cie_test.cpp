// CIE integrals of tabulated spectra: a table is linear between its knots, so the integral
// of a narrow emission line is its area times the colour matching functions there, wherever
// the line falls relative to the 1 nm grid and however narrow it is.
#include "spectral/cie.h"

#include <gtest/gtest.h>

#include <memory>

#include "spectral/spectral_curve.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

// A triangle of the given area, `width` nm wide at its base, centred on `nm`.
PiecewiseLinearCurve line(double nm, double width, double area) {
  return PiecewiseLinearCurve({nm - width / 2, nm, nm + width / 2}, {0.0, 2.0 * area / width, 0.0},
                              "line");
}

TEST(CieIntegrals, ANarrowEmissionLineKeepsItsAreaOnAndOffTheGrid) {
  const Observer& obs = cie1931();
  for (double nm : {546.0, 546.07, 546.5})
    for (double width : {0.2, 0.02, 0.002}) {
      const Vec3d xyz = spectrumToXyz(line(nm, width, 100.0));
      const Vec3d expected = 100.0 * obs.eval(nm) / obs.yIntegral;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(xyz[c], expected[c], 1e-3 * expected.y) << nm << " nm, " << width << " nm wide";
    }
}

// The same under an illuminant: the reflectance of a narrow band is weighted by the light
// and the observer at the band, not by whichever grid points fall on it.
TEST(CieIntegrals, ANarrowReflectanceBandUnderD65IsWeightedAtTheBand) {
  const CurvePtr d65 = namedSpectrum("d65");
  const Observer& obs = cie1931();
  double white = 0.0;
  for (int nm = static_cast<int>(kLambdaMin); nm < static_cast<int>(kLambdaMax); ++nm)
    white += 0.5 * (d65->eval(nm) * obs.eval(nm).y + d65->eval(nm + 1) * obs.eval(nm + 1).y);
  for (double nm : {500.0, 500.5}) {
    const Vec3d xyz = reflectanceToXyz(line(nm, 0.01, 0.5), *d65);
    EXPECT_NEAR(xyz.y, 0.5 * d65->eval(nm) * obs.eval(nm).y / white, 1e-3 * xyz.y) << nm;
  }
}

// The perfect white reflector under any light has Y = 1 (CIE 015), the knots of the light
// included.
TEST(CieIntegrals, ThePerfectWhiteReflectorHasLuminanceOneUnderSmoothAndSpikyLights) {
  EXPECT_NEAR(reflectanceToXyz(ConstantCurve(1.0), *namedSpectrum("d65")).y, 1.0, 1e-12);
  EXPECT_NEAR(reflectanceToXyz(ConstantCurve(1.0), *namedSpectrum("f11")).y, 1.0, 1e-12);
  EXPECT_NEAR(reflectanceToXyz(ConstantCurve(1.0), line(546.07, 0.02, 10.0)).y, 1.0, 1e-12);
}

}  // namespace
}  // namespace prisme
