// full:STEP against the CIE tables: white points and the test colour samples.
#include <gtest/gtest.h>

#include "spectral/ciede2000.h"
#include "spectral/colorimetry.h"
#include "spectral/representation_dispatch.h"
#include "spectral/spectrum_library.h"

namespace prisme {
namespace {

// Colourimetric XYZ of reflectance x illuminant through a representation, white Y = 1.
template <class R>
Vec3d throughRepresentation(const R& repr, const SpectralCurve& refl, const SpectralCurve& ill) {
  auto wl = repr.sampleWavelengths(0.5f);
  auto e = repr.project(ill, CurveRole::Emission, wl);
  auto r = repr.project(refl, CurveRole::Reflectance, wl);
  return repr.toXyz(r * e, wl) / repr.toXyz(e, wl).y;
}

// The reference: the sum over the 5 nm tables exactly as published, computed here
// independently of the representation code.
Vec3d directTableIntegral(const std::string& reflectance, const std::string& illuminant) {
  const SpectrumTable& cmf = embeddedTable("cie1931_2deg");
  const SpectrumTable& r = embeddedTable(reflectance);
  const SpectrumTable& s = embeddedTable(illuminant);
  // Tables shorter than 360-830 nm (F-series: 380-780) are held at their end values,
  // the documented rule of every spectra/ file.
  auto at = [](const SpectrumTable& t, double nm) {
    if (nm < t.wavelengths.front()) return t.columns[0].front();
    if (nm > t.wavelengths.back()) return t.columns[0].back();
    for (size_t i = 0; i < t.wavelengths.size(); ++i)
      if (std::abs(t.wavelengths[i] - nm) < 1e-9) return t.columns[0][i];
    ADD_FAILURE() << t.file << " has no sample at " << nm;
    return 0.0;
  };
  Vec3d xyz(0.0);
  double white = 0.0;
  for (size_t i = 0; i < cmf.wavelengths.size(); ++i) {
    double nm = cmf.wavelengths[i];
    double e = at(s, nm);
    double rv = at(r, nm);
    xyz += Vec3d(cmf.column("xbar")[i], cmf.column("ybar")[i], cmf.column("zbar")[i]) * (rv * e);
    white += cmf.column("ybar")[i] * e;
  }
  return xyz / white;
}

TEST(FullRepresentation, PerfectWhiteUnderD65IsTheD65WhitePoint) {
  BinsRepresentation<96> full(5.0);
  Vec3d w = throughRepresentation(full, ConstantCurve(1.0), *namedSpectrum("d65"));
  EXPECT_NEAR(w.x, 0.95047, 1e-4);
  EXPECT_NEAR(w.y, 1.0, 1e-4);
  EXPECT_NEAR(w.z, 1.08897, 1e-4);
}

// A Gaussian band narrower than the bins keeps its area wherever its peak falls: its bins
// average it instead of reading it at their centres (a 1 nm band at a bin centre read 5x
// too bright, between centres as nothing). Its XYZ is that of the band integrated finely.
TEST(FullRepresentation, ANarrowGaussianBandKeepsItsAreaWhereverItsPeakFalls) {
  BinsRepresentation<96> full(5.0);
  const auto wl = full.sampleWavelengths(0.5f);
  for (double peak : {550.0, 550.5, 552.5})
    for (double fwhm : {1.0, 0.01}) {
      GaussianCurve band(peak, fwhm);
      const auto s = full.project(band, CurveRole::Emission, wl);
      double area = 0.0;
      for (int i = 0; i < full.channelCount(); ++i) area += s[i] * 5.0;
      const double exact = fwhm * std::sqrt(kPi / (4.0 * std::log(2.0)));  // 1.0645 FWHM
      EXPECT_NEAR(area, exact, 2e-3 * exact) << peak << " nm, FWHM " << fwhm;
      const Vec3d fine = spectrumToXyz(band, cie1931(), 1.0);
      EXPECT_NEAR(spectrumToXyz(band, cie1931(), 5.0).y, fine.y, 2e-3 * fine.y) << peak;
    }
}

TEST(FullRepresentation, PerfectWhiteUnderAIsTheAWhitePoint) {
  BinsRepresentation<96> full(5.0);
  Vec3d w = throughRepresentation(full, ConstantCurve(1.0), *namedSpectrum("a"));
  EXPECT_NEAR(w.x, 1.09850, 1e-4);
  EXPECT_NEAR(w.y, 1.0, 1e-4);
  EXPECT_NEAR(w.z, 0.35585, 1e-4);
}

TEST(FullRepresentation, EveryTestColourSampleMatchesDirectIntegrationWithin0_05dE2000) {
  BinsRepresentation<96> full(5.0);
  for (const char* ill : {"d65", "a", "f2"}) {
    CurvePtr illuminant = namedSpectrum(ill);
    Vec3d white = throughRepresentation(full, ConstantCurve(1.0), *illuminant);
    for (int t = 1; t <= 14; ++t) {
      std::string name = (t < 10 ? "tcs0" : "tcs") + std::to_string(t);
      Vec3d got = throughRepresentation(full, *namedSpectrum(name), *illuminant);
      Vec3d want = directTableIntegral(name, ill);
      double de = color::deltaE2000(color::xyzToLab(got, white), color::xyzToLab(want, white));
      EXPECT_LT(de, 0.05) << name << " under " << ill;
    }
  }
}

TEST(FullRepresentation, CoarseBinsUnderSpikyF11DriftFromTheReference) {
  // Not a tolerance test: it shows the cost of coarse bins is real and measurable, so the
  // accuracy-cost study has something to measure (40 nm bins miss the F11 lines).
  BinsRepresentation<28> coarse(40.0);
  BinsRepresentation<96> fine(5.0);
  CurvePtr f11 = namedSpectrum("f11");
  Vec3d white = throughRepresentation(fine, ConstantCurve(1.0), *f11);
  Vec3d a = throughRepresentation(coarse, *namedSpectrum("tcs09"), *f11);
  Vec3d b = throughRepresentation(fine, *namedSpectrum("tcs09"), *f11);
  EXPECT_GT(color::deltaE2000(color::xyzToLab(a, white), color::xyzToLab(b, white)), 1.0);
}

TEST(FullRepresentation, UvRangeStartsAt300nmAndAddsNothingVisible) {
  BinsRepresentation<128> uv(5.0, kLambdaMinUv);
  BinsRepresentation<96> visible(5.0);
  EXPECT_EQ(uv.channelCount(), 107);
  EXPECT_EQ(visible.channelCount(), 95);
  Vec3d a = throughRepresentation(uv, *namedSpectrum("tcs05"), *namedSpectrum("d65"));
  Vec3d b = throughRepresentation(visible, *namedSpectrum("tcs05"), *namedSpectrum("d65"));
  EXPECT_NEAR(a.x, b.x, 1e-6);
  EXPECT_NEAR(a.z, b.z, 1e-6);
}

// A STEP that does not divide 470 nm still spans 360-830 nm, with samples at most STEP
// apart: an equal-energy white keeps the 5 nm white point (stopping at 760 nm, full:100 made
// it (0.80, 1.07, 1.50) in linear Rec. 709).
TEST(FullRepresentation, AStepThatDoesNotDivideTheRangeStillEndsAt830nm) {
  BinsRepresentation<96> reference(5.0);
  const ConstantCurve flat(1.0);
  const Vec3d xyz5 = reference.toXyz(
      reference.project(flat, CurveRole::Emission, reference.sampleWavelengths(0.5f)),
      reference.sampleWavelengths(0.5f));
  const std::pair<double, const char*> steps[] = {{7.0, "full:7"},
                                                  {7.5, "full:7.5"},
                                                  {20.0, "full:20"},
                                                  {40.0, "full:40"},
                                                  {100.0, "full:100"}};
  for (const auto& [step, name] : steps) {
    BinsRepresentation<96> full(step);
    auto wl = full.sampleWavelengths(0.5f);
    EXPECT_FLOAT_EQ(wl.nm[0], 360.0f) << name;
    EXPECT_FLOAT_EQ(wl.nm[full.channelCount() - 1], 830.0f) << name;
    // The widest spacing that divides 470 nm and is not wider than STEP.
    EXPECT_LE(full.step(), step) << name;
    EXPECT_GT(470.0 / (full.channelCount() - 2), step) << name;
    EXPECT_EQ(full.name(), name);
    // The observer integrated by the trapezoid rule at this spacing: within 1% up to 20 nm,
    // 3% at 40 nm (z-bar, 50 nm wide, is where it errs). At 94 nm no rule holds z-bar.
    if (step > 40.0) continue;
    Vec3d xyz = full.toXyz(full.project(flat, CurveRole::Emission, wl), wl);
    const double tolerance = step <= 20.0 ? 0.01 : 0.03;
    EXPECT_NEAR(xyz.x / xyz5.x, 1.0, tolerance) << name;
    EXPECT_NEAR(xyz.y / xyz5.y, 1.0, tolerance) << name;
    EXPECT_NEAR(xyz.z / xyz5.z, 1.0, tolerance) << name;
  }
}

TEST(FullRepresentation, CarriesAReradiationMatrixWhereRgbAndMeyerRefuse) {
  struct Diagonal : BispectralFunction {
    double eval(double o, double i) const override { return o == i ? 0.5 : 0.0; }
  } diag;
  std::string why;
  auto m = BinsRepresentation<28>(20.0).projectReradiation(diag, why);
  ASSERT_TRUE(m.has_value());
  SampledSpectrum<28> in(2.0f);
  EXPECT_FLOAT_EQ(m->apply(in)[3], 1.0f);
  EXPECT_FALSE(RgbRepresentation{}.projectReradiation(diag, why).has_value());
  EXPECT_NE(why.find("rgb cannot carry fluorescence"), std::string::npos);
  EXPECT_FALSE(MeyerRepresentation{}.projectReradiation(diag, why).has_value());
  EXPECT_NE(why.find("meyer"), std::string::npos);
}

TEST(RepresentationSpec, ParsesTheFourFormsAndRejectsOthersWithAMessage) {
  EXPECT_EQ(RepresentationSpec::parse("rgb").name(), "rgb");
  EXPECT_EQ(RepresentationSpec::parse("meyer").name(), "meyer");
  EXPECT_EQ(RepresentationSpec::parse("hero").heroCount, 4);
  EXPECT_EQ(RepresentationSpec::parse("hero:8").heroCount, 8);
  EXPECT_DOUBLE_EQ(RepresentationSpec::parse("full:10").step, 10.0);
  EXPECT_DOUBLE_EQ(RepresentationSpec::parse("full").step, 5.0);
  for (const char* bad : {"RGB", "hero:0", "hero:2.5", "hero:17", "full:0", "full:x", "spectral",
                          "hero:", "full:", "rgb:", "meyer:4"}) {
    try {
      RepresentationSpec::parse(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

TEST(RepresentationDispatch, InstantiatesTheRightRepresentationForEveryName) {
  for (const char* name :
       {"rgb", "meyer", "hero:1", "hero:3", "hero:16", "full:40", "full:5", "full:1"}) {
    std::string got =
        withRepresentation(RepresentationSpec::parse(name), [](const auto& r) { return r.name(); });
    EXPECT_EQ(got, name);
  }
}

}  // namespace
}  // namespace prisme
