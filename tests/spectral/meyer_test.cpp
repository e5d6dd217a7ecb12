// Meyer's four-sample representation: the derived weights and their documented error.
#include <gtest/gtest.h>

#include "spectral/cie.h"
#include "spectral/ciede2000.h"
#include "spectral/colorimetry.h"
#include "spectral/meyer_representation.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

class Gaussian final : public SpectralCurve {
 public:
  Gaussian(double mu, double sigma, double base) : mu_(mu), sigma_(sigma), base_(base) {}
  double eval(double nm) const override {
    return base_ + (1.0 - base_) * std::exp(-0.5 * sqr((nm - mu_) / sigma_));
  }
  std::string describe() const override { return "gaussian"; }
  double maxValue() const override { return 1.0; }

 private:
  double mu_, sigma_, base_;
};

TEST(Meyer, FlatSpectrumHasEqualEnergyChromaticity) {
  MeyerRepresentation meyer;
  auto wl = meyer.sampleWavelengths(0.5f);
  color::Xyy xyy =
      color::xyzToXyy(meyer.toXyz(meyer.project(ConstantCurve(0.7), CurveRole::Emission, wl), wl));
  EXPECT_NEAR(xyy.x, 1.0 / 3.0, 1e-3);
  EXPECT_NEAR(xyy.y, 1.0 / 3.0, 1e-3);
  EXPECT_NEAR(xyy.Y, 0.7, 1e-3);
}

TEST(Meyer, DerivedWeightsStayCloseToTheReportedMatrixUpToNormalisation) {
  // The secondary source's matrix is normalised differently (rows sum to ~1.058); compare
  // the chromaticity each column maps to, which normalisation does not change.
  const double reported[3][4] = {{0.1986, -0.0569, 0.4934, 0.4228},
                                 {-0.0034, 0.1856, 0.6770, 0.1998},
                                 {0.9632, 0.0931, 0.0806, -0.0791}};
  const auto& w = meyerWeights().toXyz;
  double rowSumOurs = w[1][0] + w[1][1] + w[1][2] + w[1][3];
  double rowSumTheirs = reported[1][0] + reported[1][1] + reported[1][2] + reported[1][3];
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(w[r][k] / rowSumOurs, reported[r][k] / rowSumTheirs, 0.15)
          << "row " << r << " column " << k;
}

TEST(Meyer, SmoothSpectraReproduceTheirColourWithinTheDocumentedError) {
  // Documented in README: over these Gaussian reflectances under D65 the four samples give
  // mean dE2000 4.3 and max 7.8 against full integration (measured); the bounds catch a
  // regression in the derivation, not noise (it is deterministic).
  MeyerRepresentation meyer;
  auto wl = meyer.sampleWavelengths(0.5f);
  CurvePtr d65 = namedSpectrum("d65");
  auto e = meyer.project(*d65, CurveRole::Emission, wl);
  double whiteY = meyer.toXyz(e, wl).y;
  double sum = 0.0, worst = 0.0;
  int n = 0;
  for (double mu = 420; mu <= 680; mu += 20)
    for (double sigma : {40.0, 80.0}) {
      Gaussian g(mu, sigma, 0.1);
      Vec3d ref = reflectanceToXyz(g, *d65);
      Vec3d got = meyer.toXyz(meyer.project(g, CurveRole::Reflectance, wl) * e, wl) / whiteY;
      double de = color::deltaE2000(color::xyzToLab(got, color::kWhiteD65),
                                    color::xyzToLab(ref, color::kWhiteD65));
      sum += de;
      worst = std::max(worst, de);
      ++n;
    }
  std::cout << "meyer smooth spectra under D65: mean dE2000 " << sum / n << ", max " << worst
            << ", training RMS " << meyerWeights().rmsTrainingError << "\n";
  EXPECT_LE(sum / n, 4.5);
  EXPECT_LE(worst, 8.0);
}

TEST(Meyer, TestColourSamplesUnderD65AndAStayWithinTheDocumentedError) {
  // Documented: mean dE2000 4.0 (D65) and 3.7 (A) over TCS01-14 (measured).
  MeyerRepresentation meyer;
  auto wl = meyer.sampleWavelengths(0.5f);
  for (const char* ill : {"d65", "a"}) {
    CurvePtr light = namedSpectrum(ill);
    auto e = meyer.project(*light, CurveRole::Emission, wl);
    double whiteY = meyer.toXyz(e, wl).y;
    Vec3d white = reflectanceToXyz(ConstantCurve(1.0), *light);
    double sum = 0.0;
    for (int t = 1; t <= 14; ++t) {
      CurvePtr r = namedSpectrum((t < 10 ? "tcs0" : "tcs") + std::to_string(t));
      Vec3d got = meyer.toXyz(meyer.project(*r, CurveRole::Reflectance, wl) * e, wl) / whiteY;
      sum += color::deltaE2000(color::xyzToLab(got, white),
                               color::xyzToLab(reflectanceToXyz(*r, *light), white));
    }
    std::cout << "meyer TCS01-14 under " << ill << ": mean dE2000 " << sum / 14 << "\n";
    EXPECT_LE(sum / 14, 4.2) << ill;
  }
}

}  // namespace
}  // namespace prisme
