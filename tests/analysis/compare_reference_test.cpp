// The reference `prisme compare` measures against must be the CIE quantity: for data
// tabulated at 5 nm (the CIE tables: test colour samples, illuminants, observer) that is
// the CIE 015 summation X = k Σ S(λ) R(λ) x̄(λ) Δλ at the tables' own 5 nm interval, not an
// integral of their linear interpolation (which differs by up to 0.35 dE2000 under F11).
#include <gtest/gtest.h>

#include "analysis/compare.h"
#include "spectral/ciede2000.h"
#include "spectral/colorimetry.h"
#include "spectral/representation_dispatch.h"
#include "spectral/spectrum_library.h"

namespace prisme::analysis {
namespace {

// The CIE 015 computation, written out over the rows of the observer table: every
// tabulated wavelength with its table values, nothing interpolated.
Vec3d cieSummation(const SpectralCurve& reflectance, const SpectralCurve& illuminant) {
  const Observer& obs = cie1931();
  Vec3d sum(0.0);
  double white = 0.0;
  for (size_t i = 0; i < obs.nm.size(); ++i) {
    double e = illuminant.eval(obs.nm[i]);  // a table value: the grids coincide
    sum += reflectance.eval(obs.nm[i]) * e * Vec3d(obs.x[i], obs.y[i], obs.z[i]);
    white += e * obs.y[i];
  }
  return sum / white;
}

// The same colour through a representation, as the renderer computes it for a Lambertian
// surface under the illuminant (one bounce), normalised by the perfect white.
Vec3d throughRepresentation(const std::string& repr, const SpectralCurve& reflectance,
                            const SpectralCurve& illuminant) {
  return withRepresentation(RepresentationSpec::parse(repr), [&](const auto& rep) {
    auto wl = rep.sampleWavelengths(0.5f);
    auto e = rep.project(illuminant, CurveRole::Emission, wl);
    auto r = rep.project(reflectance, CurveRole::Reflectance, wl);
    return rep.toXyz(r * e, wl) / rep.toXyz(e, wl).y;
  });
}

TEST(CompareReference, DefaultReferenceIsTheCieSummationForFiveNanometreData) {
  const std::string reference = CompareOptions{}.reference;
  ASSERT_EQ(RepresentationSpec::parse(reference).kind, RepresentationSpec::Kind::Full)
      << "the reference must be a deterministic representation, got " << reference;
  for (const char* ill : {"d65", "a", "f2", "f11"}) {
    CurvePtr light = namedSpectrum(ill);
    Vec3d white = cieSummation(ConstantCurve(1.0), *light);
    double worst = 0.0, sum = 0.0;
    for (int t = 1; t <= 14; ++t) {
      CurvePtr r = namedSpectrum((t < 10 ? "tcs0" : "tcs") + std::to_string(t));
      double de =
          color::deltaE2000(color::xyzToLab(throughRepresentation(reference, *r, *light), white),
                            color::xyzToLab(cieSummation(*r, *light), white));
      worst = std::max(worst, de);
      sum += de;
    }
    std::cout << reference << " against the CIE 5 nm summation, TCS01-14 under " << ill
              << ": mean dE2000 " << sum / 14 << ", max " << worst << "\n";
    EXPECT_LE(worst, 0.02) << ill;
  }
}

// What the reference would be if it integrated the linearly interpolated tables finely
// (full:1): measurably not the CIE quantity under the fluorescent lamps. Documents why the
// default is what it is; a change of the interpolation would show here.
TEST(CompareReference, OneNanometreIntegrationOfInterpolatedTablesIsNotTheCieQuantity) {
  double worstF11 = 0.0;
  for (const char* ill : {"d65", "a", "f2", "f11"}) {
    CurvePtr light = namedSpectrum(ill);
    Vec3d white = cieSummation(ConstantCurve(1.0), *light);
    double worst = 0.0, sum = 0.0;
    for (int t = 1; t <= 14; ++t) {
      CurvePtr r = namedSpectrum((t < 10 ? "tcs0" : "tcs") + std::to_string(t));
      double de =
          color::deltaE2000(color::xyzToLab(throughRepresentation("full:1", *r, *light), white),
                            color::xyzToLab(cieSummation(*r, *light), white));
      worst = std::max(worst, de);
      sum += de;
    }
    std::cout << "full:1 against the CIE 5 nm summation, TCS01-14 under " << ill << ": mean dE2000 "
              << sum / 14 << ", max " << worst << "\n";
    if (std::string(ill) == "f11") worstF11 = worst;
  }
  EXPECT_GT(worstF11, 0.2);
}

}  // namespace
}  // namespace prisme::analysis
